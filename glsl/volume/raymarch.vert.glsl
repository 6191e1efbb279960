// Full-screen quad for the ray-march and edge passes: the viewport quad's clip-space
// corners pass straight through; each fragment builds its own ray.
// Expects nothing defined; attributes as in context.getViewportQuadVertexArray().

in vec4 position;

void main() {
    gl_Position = position;
}
