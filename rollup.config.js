// Builds dist/: an ES module for bundlers (cesium and fast-png stay imports)
// and a UMD build for pages that load Cesium with a script tag (cesium is the
// global `Cesium`, everything else is bundled, the library is `CesiumTyphoon`).
// Cesium is never bundled: two copies of @cesium/engine in one app break its
// ContextLimits singleton.
import { readFileSync } from "node:fs";
import path from "node:path";
import nodeResolve from "@rollup/plugin-node-resolve";
import typescript from "@rollup/plugin-typescript";
import { rollup } from "rollup";

const pkg = JSON.parse(readFileSync(new URL("./package.json", import.meta.url), "utf8"));

/** Inlines glsl/ sources as string modules, so no shader is fetched at run time. */
function glsl() {
  return {
    name: "glsl",
    transform(code, id) {
      if (!id.endsWith(".glsl")) return null;
      return { code: `export default ${JSON.stringify(code)};`, map: { mappings: "" } };
    },
  };
}

/**
 * `import source from "worker-source:./x"`: bundles lib/…/x.ts (with its
 * dependencies, fast-png included) into a standalone worker script and inlines
 * it as a string, so starting a worker fetches nothing.
 */
function workerSource() {
  const PREFIX = "worker-source:";
  return {
    name: "worker-source",
    resolveId(id, importer) {
      if (!id.startsWith(PREFIX) || !importer) return null;
      return PREFIX + path.resolve(path.dirname(importer), id.slice(PREFIX.length)) + ".ts";
    },
    async load(id) {
      if (!id.startsWith(PREFIX)) return null;
      const input = id.slice(PREFIX.length);
      const bundle = await rollup({ input, plugins: codePlugins() });
      const { output } = await bundle.generate({ format: "iife" });
      await bundle.close();
      return `export default ${JSON.stringify(output[0].code)};`;
    },
  };
}

/** Stamps the package version into lib/version.ts. */
function version() {
  return {
    name: "version",
    renderChunk(code) {
      return { code: code.replace("__VERSION__", pkg.version), map: null };
    },
  };
}

const codePlugins = () => [
  nodeResolve({ browser: true, extensions: [".ts", ".js", ".mjs"] }),
  glsl(),
  typescript({
    tsconfig: "./tsconfig.json",
    include: ["lib/**/*.ts"],
    compilerOptions: { noEmit: false, allowJs: false, checkJs: false, outDir: "dist" },
  }),
];

const plugins = () => [workerSource(), version(), ...codePlugins()];

export default [
  {
    input: "lib/index.ts",
    external: (id) => id === "cesium" || id === "fast-png" || id.startsWith("fast-png/"),
    plugins: plugins(),
    output: { file: "dist/cesium-typhoon.js", format: "es", sourcemap: true },
  },
  {
    input: "lib/index.ts",
    external: ["cesium"],
    plugins: plugins(),
    output: {
      file: "dist/cesium-typhoon.umd.js",
      format: "umd",
      name: "CesiumTyphoon",
      globals: { cesium: "Cesium" },
      sourcemap: true,
    },
  },
];
