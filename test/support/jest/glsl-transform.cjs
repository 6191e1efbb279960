// Jest transform: a .glsl file becomes a module exporting its text, as rollup does for the bundle.
module.exports = {
  process(source) {
    return { code: `export default ${JSON.stringify(source)};` };
  },
};
