// Full-screen quad of the simulation passes: one fragment per particle texel (update, trail).
// Needs nothing defined before it; Cesium's viewport quad vertex array supplies `position`.
in vec4 position;

void main() {
  gl_Position = position;
}
