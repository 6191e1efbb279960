// Draw pass, fragment stage: the colour and opacity the vertex stage worked out, blended over the scene.
// Needs nothing defined before it.
in vec4 v_color;

void main() {
  if (v_color.a <= 0.0) {
    discard;
  }
  out_FragColor = v_color;
}
