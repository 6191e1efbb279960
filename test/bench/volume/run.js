// @ts-check
// npm run bench:volume [-- --quick]: the volume's cost against its error, on the sample typhoon (examples/data),
// in one browser session: every interpolation mode × step × hybrid spacing (s = 2…6) × jitter, and edges, on three
// views (top, oblique, a grazing view through the eyewall). Writes docs/bench/volume.json, one chart per view
// (docs/bench/volume-<view>.svg: RMSE against GPU time, Pareto front dashed) and docs/bench/volume.md.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser } from "../../support/browser.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { paretoFront, scatterChart } from "../shared/chart.js";
import { writeMarkdown } from "../shared/markdown.js";
import { VOLUME_VIEWS } from "../shared/volume-views.js";
import { machineDescription } from "../shared/machine.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const OUT = path.join(ROOT, "docs/bench");
const quick = process.argv.includes("--quick");
const WIDTH = 160;
const HEIGHT = 120;
const TIME = "2017-08-23T00:00:00Z"; // see volume-views.js
const EYEWALL_MPS = 30;
const STEPS = quick ? [0.5, 1] : [0.25, 0.5, 1, 2];
const SPACINGS = quick ? [3] : [2, 3, 4, 5, 6];

/**
 * The configurations: every method × step, without and with jitter; edge enhancement (a screen-space pass whose
 * cost does not depend on the method) on the default method and hardware trilinear at each step.
 */
function configurations() {
  const methods = [
    { interpolation: "nearest" },
    { interpolation: "trilinear" },
    { interpolation: "trilinear-manual" },
    ...SPACINGS.map((s) => ({ interpolation: "hybrid", hybridSpacing: s })),
  ];
  const out = [];
  for (const method of methods) {
    for (const stepVoxels of STEPS) {
      for (const jitter of [false, true]) out.push({ ...method, stepVoxels, jitter, edges: false });
    }
  }
  for (const method of [{ interpolation: "trilinear" }, { interpolation: "hybrid", hybridSpacing: 3 }]) {
    for (const stepVoxels of STEPS) out.push({ ...method, stepVoxels, jitter: false, edges: true });
  }
  return out;
}

/** @param {Record<string, unknown>} c */
const label = (c) =>
  `${c.interpolation}${c.interpolation === "hybrid" ? ` s=${c.hybridSpacing}` : ""} step ${c.stepVoxels}` +
  `${c.jitter ? " jitter" : ""}${c.edges ? " edges" : ""}`;

await ensureSample();
const server = await startTestServer();
const chromium = await launchBrowser();
const started = performance.now();
/** @type {Record<string, any>} */
const views = {};
try {
  for (const view of VOLUME_VIEWS) {
    const result = await runInBenchPage({
      browser: chromium.browser,
      serverUrl: server.url,
      width: WIDTH,
      height: HEIGHT,
      label: "bench:volume",
      pageModule: "/test/bench/volume/page.js",
      exportName: "runVolumeView",
      spec: {
        manifest: `${server.url}/examples/data/tiles/manifest.json`,
        width: WIDTH,
        height: HEIGHT,
        time: TIME,
        camera: view.camera,
        base: { valueRange: [0, 50], maximumSamples: 4096 },
        configs: configurations(),
        repeats: 3,
        eyewallMps: EYEWALL_MPS,
      },
    });
    views[view.name] = { camera: view.camera, ...result };
    console.log(`bench:volume: ${view.name}: ${result.results.length} configurations`);
  }
} finally {
  await chromium.close();
  await server.close();
}

const first = Object.values(views)[0];
const report = {
  date: new Date().toISOString(),
  machine: machineDescription(),
  renderer: first.renderer,
  timer: first.timer,
  resolution: `${WIDTH}×${HEIGHT}`,
  time: TIME,
  reference:
    "trilinear-manual, step 1/32 voxel, maximumSamples 4096, no jitter (edges on for configurations with edges)",
  seconds: (performance.now() - started) / 1000,
  views,
};
mkdirSync(OUT, { recursive: true });
writeFileSync(path.join(OUT, "volume.json"), `${JSON.stringify(report, null, 1)}\n`);

/** @param {any} r */
const cost = (r) => r.gpuMs ?? r.wallMs;
const lines = [
  "# Volume: cost against error",
  "",
  `Measured by \`npm run bench:volume\` on ${report.date.slice(0, 10)}: ${report.machine}, ${report.renderer}, ` +
    `${report.resolution}, timer: ${report.timer}. Cost is the volume's share of the frame (frame with the volume ` +
    "minus the empty frame), median of repeated renders; error is against the reference image " +
    `(${report.reference}). Eyewall: the pixels whose rays meet ${EYEWALL_MPS} m/s or more.`,
  "",
];
for (const [name, view] of Object.entries(views)) {
  const plain = view.results.filter((/** @type {any} */ r) => !r.config.jitter && !r.config.edges);
  /** @type {Record<string, any[]>} */
  const byMethod = {};
  for (const r of view.results.filter((/** @type {any} */ r) => !r.config.edges)) {
    const key = `${r.config.interpolation}${r.config.interpolation === "hybrid" ? ` s=${r.config.hybridSpacing}` : ""}`;
    (byMethod[key] ??= []).push({ x: cost(r), y: r.rmse, label: label(r.config) });
  }
  const svg = scatterChart({
    title: `Volume, ${name} view: RMSE against cost (${report.resolution}, ${report.renderer.slice(0, 40)})`,
    xLabel: `volume cost per frame, ms (${report.timer === "EXT_disjoint_timer_query_webgl2" ? "GPU timer" : "wall"})`,
    yLabel: "RMSE against the reference (0–255)",
    series: Object.entries(byMethod).map(([n, points]) => ({ name: n, points })),
    logY: true,
    pareto: true,
  });
  writeFileSync(path.join(OUT, `volume-${name}.svg`), svg);
  const front = new Set(
    paretoFront(plain.map((/** @type {any} */ r) => ({ x: cost(r), y: r.rmse, label: label(r.config) }))).map(
      (p) => p.label,
    ),
  );
  lines.push(
    `## ${name} view`,
    "",
    `![${name}](volume-${name}.svg)`,
    "",
    `Rays that meet the volume: ${(100 * view.coveredRatio).toFixed(0)} % of the pixels; eyewall ` +
      `${(100 * view.eyewallRatio).toFixed(1)} %. Without jitter and edges (★ on the Pareto front):`,
    "",
    "| configuration | cost ms | RMSE | SSIM | eyewall RMSE | eyewall SSIM | peak error median / 95 % / worst m/s | eyewall peak bias m/s |",
    "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ...plain.map(
      (/** @type {any} */ r) =>
        `| ${label(r.config)}${front.has(label(r.config)) ? " ★" : ""} | ${cost(r).toFixed(2)} | ${r.rmse.toFixed(2)} | ` +
        `${r.ssim.toFixed(4)} | ${r.eyewallRmse.toFixed(2)} | ${r.eyewallSsim.toFixed(4)} | ` +
        `${r.peakMedianMps.toFixed(2)} / ${r.peak95Mps.toFixed(2)} / ${r.peakWorstMps.toFixed(2)} | ` +
        `${r.eyewallPeakBiasMps === null ? "—" : r.eyewallPeakBiasMps.toFixed(2)} |`,
    ),
    "",
    "Peak error: the largest wind speed each ray samples (the whole ray, no early termination), against the " +
      "reference method's, on every fourth pixel of every fourth row, from the CPU twin of the shader (which the " +
      "render tests hold to the GPU); trilinear there is exact trilinear, as the manual mode computes it. Eyewall " +
      `peak bias: the mean signed error over the rays whose reference peak is ${EYEWALL_MPS} m/s or more.`,
    "",
  );
}
await writeMarkdown(path.join(OUT, "volume.md"), lines);
console.log(
  `bench:volume: wrote docs/bench/volume.json, volume.md and ${VOLUME_VIEWS.length} charts in ${report.seconds.toFixed(0)} s`,
);
