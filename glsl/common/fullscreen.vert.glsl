// Full-screen quad of every full-screen pass: the volume's ray march and edges, the particles' update and trail
// passes (one fragment per particle texel) and the fusion step's present pass. The viewport quad's clip-space
// corners pass straight through; each fragment does its own work.
// Expects nothing defined; attributes as in context.getViewportQuadVertexArray() (lib/shaders/fullscreen.ts).

in vec4 position;

void main() {
    gl_Position = position;
}
