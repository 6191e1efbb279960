// @ts-check
// npm run bench:scene-modes [-- --quick]: what the particles and the volume cost per frame in 2D and Columbus view
// against 3D, for the same screen (the sample typhoon from straight above, the same camera place in each mode),
// interleaved blocks of frames. Writes docs/bench/scene-modes.json, scene-modes.svg and scene-modes.md.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser } from "../../support/browser.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { scatterChart } from "../shared/chart.js";
import { writeMarkdown } from "../shared/markdown.js";
import { machineDescription } from "../shared/machine.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const OUT = path.join(ROOT, "docs/bench");
const quick = process.argv.includes("--quick");
const COUNTS = quick ? [4096] : [4096, 16384, 65536];
const CAMERA = { longitude: 114.5, latitude: 19, height: 2_500_000, pitch: -90 };

const started = performance.now();
await ensureSample();
const server = await startTestServer();
const chromium = await launchBrowser();
/** @type {any} */
let result;
try {
  result = await runInBenchPage({
    browser: chromium.browser,
    serverUrl: server.url,
    width: 320,
    height: 240,
    label: "bench:scene-modes",
    pageModule: "/test/bench/scene-modes/page.js",
    exportName: "runSceneModeCosts",
    spec: {
      manifest: `${server.url}/examples/data/tiles/manifest.json`,
      width: 320,
      height: 240,
      time: "2017-08-22T12:00:00Z",
      camera: CAMERA,
      configs: [...COUNTS.map((particleCount) => ({ layer: "particles", particleCount })), { layer: "volume" }],
      blocks: quick ? 2 : 4,
      frames: 5,
    },
  });
} finally {
  await chromium.close();
  await server.close();
}
if (result.glError !== 0) throw new Error(`bench:scene-modes: WebGL error 0x${result.glError.toString(16)}`);
const rows = result.rows;
/** The same layer's cost in 3D. @param {any} row */
const rowIn3D = (row) =>
  rows.find(
    (/** @type {any} */ r) => r.mode === "3D" && r.layer === row.layer && r.particleCount === row.particleCount,
  );
const report = {
  date: new Date().toISOString(),
  machine: machineDescription(),
  timer: result.timer,
  seconds: (performance.now() - started) / 1000,
  camera: CAMERA,
  resolution: "320×240",
  rows: rows.map((/** @type {any} */ r) => ({
    ...r,
    ratioTo3D: r.costMs / rowIn3D(r).costMs,
    pixelRatioTo3D: r.coveredPixels / rowIn3D(r).coveredPixels,
  })),
};
mkdirSync(OUT, { recursive: true });
writeFileSync(path.join(OUT, "scene-modes.json"), `${JSON.stringify(report, null, 1)}\n`);
writeFileSync(
  path.join(OUT, "scene-modes.svg"),
  scatterChart({
    title: "Particles: frame cost per scene mode, the same screen (320×240, trail 8)",
    xLabel: "particles",
    yLabel: "cost per frame over the empty frame, ms",
    series: ["3D", "2D", "columbus"].map((mode) => ({
      name: mode === "columbus" ? "Columbus view" : mode,
      line: true,
      points: rows
        .filter((/** @type {any} */ r) => r.mode === mode && r.layer === "particles")
        .map((/** @type {any} */ r) => ({ x: r.particleCount, y: Math.max(r.costMs, 0.01) })),
    })),
    logX: true,
    logY: true,
  }),
);
await writeMarkdown(path.join(OUT, "scene-modes.md"), [
  "# The layers in each scene mode",
  "",
  `Measured by \`npm run bench:scene-modes\` on ${report.date.slice(0, 10)}: ${report.machine}, timer: ${report.timer}.`,
  `The sample typhoon from straight above (${CAMERA.height / 1000} km over ${CAMERA.longitude}° E, ${CAMERA.latitude}° N) ` +
    "in each mode, 320×240; the particles with trail 8, the volume with its defaults; the modes in interleaved " +
    "blocks; cost is the median frame with the layer minus the median empty frame of the same mode; pixels drawn " +
    "are those the layer covers (not black). Software rendering (SwiftShader): compare the ratios.",
  "",
  "![scene modes](scene-modes.svg)",
  "",
  "| layer | mode | empty frame ms | frame ms | the layer's cost ms | cost / 3D's | pixels drawn | pixels / 3D's |",
  "| --- | --- | --- | --- | --- | --- | --- | --- |",
  ...report.rows.map(
    (/** @type {any} */ r) =>
      `| ${r.layer === "volume" ? "volume (defaults)" : `${r.particleCount} particles`} | ${r.mode} | ` +
      `${r.emptyMs.toFixed(1)} | ${r.frameMs.toFixed(1)} | ${r.costMs.toFixed(1)} | ${r.ratioTo3D.toFixed(2)} | ` +
      `${r.coveredPixels} | ${r.pixelRatioTo3D.toFixed(2)} |`,
  ),
  "",
]);
console.log(`bench:scene-modes: wrote docs/bench/scene-modes.json, .md and .svg in ${report.seconds.toFixed(0)} s`);
