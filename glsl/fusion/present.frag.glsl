// Fusion present pass: blends the particles' premultiplied colour from the shared framebuffer over the scene,
// in frames where no fused volume composites them (no volume, volume hidden, off screen or unfused).
// Expects: u_particleColor (RGBA8, premultiplied, drawing-buffer sized); nothing defined.

uniform sampler2D u_particleColor;

void main() {
    out_FragColor = texelFetch(u_particleColor, ivec2(gl_FragCoord.xy), 0);
}
