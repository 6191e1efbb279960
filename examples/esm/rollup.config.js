// Bundles src/main.js with cesium and cesium-typhoon from node_modules into dist/, then copies what Cesium loads
// at run time (its web workers, textures, third-party wasm and the widgets' CSS) from cesium's prebuilt
// Build/Cesium/ into dist/cesium/. index.html points CESIUM_BASE_URL there.
import { cpSync, mkdirSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";
import commonjs from "@rollup/plugin-commonjs";
import nodeResolve from "@rollup/plugin-node-resolve";

const require = createRequire(import.meta.url);
const cesiumBuild = path.join(path.dirname(require.resolve("cesium/package.json")), "Build/Cesium");

/** Copies Cesium's static assets and the page into dist/ once the bundle is written. */
function cesiumStaticAssets() {
  return {
    name: "cesium-static-assets",
    writeBundle() {
      mkdirSync("dist/cesium", { recursive: true });
      for (const folder of ["Workers", "Assets", "ThirdParty", "Widgets"]) {
        cpSync(path.join(cesiumBuild, folder), path.join("dist/cesium", folder), { recursive: true });
      }
      cpSync("index.html", "dist/index.html");
    },
  };
}

export default {
  input: ["src/main.js"],
  // cesium 1.145.0 installs @cesium/engine 26.6.0, whose index.js no longer exports some names that cesium's
  // Source/Cesium.js re-exports (AttributeCompression, PolygonPipeline, …): without this rollup stops at the first.
  // With it they become undefined exports and a warning; neither this app nor cesium-typhoon uses them.
  shimMissingExports: true,
  output: { dir: "dist", format: "es", entryFileNames: "[name].js", sourcemap: true },
  // Cesium's source has import cycles of its own; they are harmless.
  onwarn(warning, warn) {
    if (warning.code === "CIRCULAR_DEPENDENCY") return;
    warn(warning);
  },
  plugins: [
    // dedupe: one copy of Cesium in the bundle even when cesium-typhoon is linked from elsewhere (npm link),
    // since two copies of @cesium/engine do not share their WebGL state.
    nodeResolve({ browser: true, dedupe: ["cesium", "@cesium/engine", "@cesium/widgets"] }),
    // A few of Cesium's dependencies are CommonJS.
    commonjs(),
    cesiumStaticAssets(),
  ],
};
