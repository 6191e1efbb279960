// Browser side: what a page's WebGL context holds and does, counted by wrapping the context's methods: live objects
// by kind (for leak checks across create/destroy cycles) and draw calls (for what a frame costs in commands).

const KINDS = ["Texture", "Framebuffer", "Buffer", "Program", "Shader", "VertexArray", "Renderbuffer"];

/**
 * Wraps the context's create/delete calls to count live WebGL objects of each of `kinds` (default: all seven).
 * @param {WebGL2RenderingContext} gl @param {string[]} [kinds]
 */
export function countGlObjects(gl, kinds = KINDS) {
  const live = {};
  const created = {};
  for (const kind of kinds) {
    live[kind] = 0;
    created[kind] = 0;
    const create = gl[`create${kind}`].bind(gl);
    const remove = gl[`delete${kind}`].bind(gl);
    gl[`create${kind}`] = (...args) => {
      live[kind]++;
      created[kind]++;
      return create(...args);
    };
    gl[`delete${kind}`] = (object) => {
      if (object) live[kind]--;
      return remove(object);
    };
  }
  return { live: () => ({ ...live }), created: () => ({ ...created }) };
}

/**
 * Wraps the context's draw calls; `draws` counts them (set it to 0 to start a count).
 * @param {WebGL2RenderingContext} gl
 */
export function countDrawCalls(gl) {
  const counts = { draws: 0 };
  for (const name of ["drawArrays", "drawElements", "drawArraysInstanced", "drawElementsInstanced"]) {
    const draw = gl[name].bind(gl);
    gl[name] = (...args) => {
      counts.draws++;
      return draw(...args);
    };
  }
  return counts;
}
