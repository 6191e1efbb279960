/**
 * `import source from "worker-source:./x"`: the module ./x bundled by rollup into a standalone
 * worker script, as a string (rollup.config.js). Under jest, where there are no Web Workers,
 * it is the empty string (test/support/no-worker-source.ts).
 */
declare module "worker-source:*" {
  const source: string;
  export default source;
}
