/** GLSL sources under glsl/ are inlined into the bundle as strings at build time (rollup.config.js). */
declare module "*.glsl" {
  const source: string;
  export default source;
}
