// Builds dist/: an ES module for bundlers (cesium and fast-png stay imports)
// and a UMD build for pages that load Cesium with a script tag (cesium is the
// global `Cesium`, everything else is bundled, the library is `CesiumTyphoon`).
// Cesium is never bundled: two copies of @cesium/engine in one app break its
// ContextLimits singleton.
import { readFileSync } from "node:fs";
import nodeResolve from "@rollup/plugin-node-resolve";
import typescript from "@rollup/plugin-typescript";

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

/** Stamps the package version into lib/version.ts. */
function version() {
  return {
    name: "version",
    renderChunk(code) {
      return { code: code.replace("__VERSION__", pkg.version), map: null };
    },
  };
}

const plugins = () => [
  nodeResolve({ browser: true, extensions: [".ts", ".js", ".mjs"] }),
  version(),
  glsl(),
  typescript({
    tsconfig: "./tsconfig.json",
    include: ["lib/**/*.ts"],
    compilerOptions: { noEmit: false, allowJs: false, checkJs: false, outDir: "dist" },
  }),
];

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
