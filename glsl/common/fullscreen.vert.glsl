// Full-screen quad of the ray-march, edge and fusion-present passes: the viewport quad's clip-space
// corners pass straight through; each fragment does its own work.
// Expects nothing defined; attributes as in context.getViewportQuadVertexArray().

in vec4 position;

void main() {
    gl_Position = position;
}
