// @ts-check
// npm run bench:baseline-volume [-- --quick]: Cesium's VoxelPrimitive against TyphoonVolumePrimitive in one browser
// session, on the sample typhoon and the volume benchmark's views: the same speed field, bounds, camera, transfer
// function and opacity correction, at several steps, each image against the same reference. Writes
// docs/bench/baseline-volume.json, one chart per view (baseline-volume-<view>.svg: error against cost, both
// primitives), baseline-volume.png (the pictures side by side) and baseline-volume.md.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser } from "../../support/browser.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { pictureGrid } from "../shared/picture-grid.js";
import { scatterChart } from "../shared/chart.js";
import { writeMarkdown } from "../shared/markdown.js";
import { VOLUME_VIEWS } from "../shared/volume-views.js";
import { machineDescription } from "../shared/machine.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const OUT = path.join(ROOT, "docs/bench");
const quick = process.argv.includes("--quick");
const WIDTH = 160;
const HEIGHT = 120;
const TIME = "2017-08-23T00:00:00Z"; // a time step of the sample, so neither side blends two steps
const STEPS = quick ? [0.5] : [1, 0.5, 0.25];
const PICTURE_STEP = 0.5;
// 14: as many levels as the data (too coarse near the ground, where the levels are 200 m apart); 56: about as fine
// as the data's finest spacing.
const VOXEL_LEVELS = quick ? [14] : [14, 56];
const VIEWS = quick ? VOLUME_VIEWS.filter((v) => v.name === "oblique") : VOLUME_VIEWS;

const ours = [
  ...STEPS.map((stepVoxels) => ({ interpolation: "trilinear", stepVoxels })),
  ...STEPS.map((stepVoxels) => ({ interpolation: "hybrid", hybridSpacing: 3, stepVoxels })),
];

await ensureSample();
const server = await startTestServer();
const chromium = await launchBrowser();
const started = performance.now();
/** @type {Record<string, any>} */
const views = {};
try {
  for (const view of VIEWS) {
    views[view.name] = await runInBenchPage({
      browser: chromium.browser,
      serverUrl: server.url,
      width: WIDTH,
      height: HEIGHT,
      label: "bench:baseline-volume",
      pageModule: "/test/bench/baseline-volume/page.js",
      exportName: "runVolumeBaseline",
      spec: {
        manifest: `${server.url}/examples/data/tiles/manifest.json`,
        width: WIDTH,
        height: HEIGHT,
        time: TIME,
        camera: view.camera,
        base: { valueRange: [0, 50], maximumSamples: 4096, jitter: false },
        ours,
        voxelLevels: VOXEL_LEVELS,
        voxelSteps: STEPS,
        pictureStep: PICTURE_STEP,
        repeats: 3,
      },
    });
    if (views[view.name].glError !== 0) {
      throw new Error(`bench:baseline-volume: ${view.name}: WebGL error ${views[view.name].glError}`);
    }
    console.log(`bench:baseline-volume: ${view.name} done`);
  }
} finally {
  await chromium.close();
  await server.close();
}

// The figure: a row per view of the reference, ours (hardware trilinear) and the VoxelPrimitive at each level
// count, all at the picture step.
const order = ["reference", "trilinear", ...VOXEL_LEVELS.map((n) => `voxel${n}`)];
const grid = pictureGrid(
  VIEWS.map((view) => order.map((key) => views[view.name].pictures[key])),
  WIDTH,
  HEIGHT,
);
for (const view of VIEWS) delete views[view.name].pictures;
mkdirSync(OUT, { recursive: true });
writeFileSync(path.join(OUT, "baseline-volume.png"), grid);

const first = Object.values(views)[0];
const report = {
  date: new Date().toISOString(),
  machine: machineDescription(),
  renderer: first.renderer,
  timer: first.timer,
  resolution: `${WIDTH}×${HEIGHT}`,
  time: TIME,
  reference: "TyphoonVolumePrimitive, trilinear-manual, step 1/32 voxel, maximumSamples 4096, no jitter",
  seconds: (performance.now() - started) / 1000,
  views: Object.fromEntries(VIEWS.map((v) => [v.name, { camera: v.camera, ...views[v.name] }])),
};
writeFileSync(path.join(OUT, "baseline-volume.json"), `${JSON.stringify(report, null, 1)}\n`);

/** @param {any} r */
const cost = (r) => r.gpuMs ?? r.wallMs;
/** @param {any} r */
const name = (r) =>
  r.config.levels === undefined
    ? `TyphoonVolumePrimitive ${r.config.interpolation}${r.config.hybridSpacing ? ` s=${r.config.hybridSpacing}` : ""}`
    : `VoxelPrimitive, ${r.config.levels} uniform levels`;
/** @param {any} r */
const step = (r) => r.config.stepVoxels ?? r.config.stepSize;

const lines = [
  "# Volume baseline: Cesium's VoxelPrimitive",
  "",
  `Measured by \`npm run bench:baseline-volume\` on ${report.date.slice(0, 10)}: ${report.machine}, ` +
    `${report.renderer}, ${report.resolution}, timer: ${report.timer}, the views of the volume benchmark, ${TIME}. ` +
    "Cost is the primitive's share of the frame (frame with it minus the empty frame), median of repeated renders, " +
    "both primitives in one page. Error is against one reference " +
    `(${report.reference}). Samples per ray: over the whole path, before early termination, mean over the rays ` +
    "that meet the volume (ours from the CPU twin of the shader, the VoxelPrimitive's counted by a custom shader). " +
    "The step is in voxels for both: ours along the ray in texel units, the VoxelPrimitive's `stepSize` a fraction " +
    "of the voxel the ray crosses fastest, with extra samples where it crosses voxel faces.",
  "",
  `Step ${PICTURE_STEP}, a row per view (${VIEWS.map((v) => v.name).join(", ")}), left to right: the reference, ` +
    `TyphoonVolumePrimitive (hardware trilinear), the VoxelPrimitive with ${VOXEL_LEVELS.join(" and ")} uniform levels:`,
  "",
  "![pictures](baseline-volume.png)",
  "",
];
for (const view of VIEWS) {
  const { ours: ourRows, voxels: voxelRows } = views[view.name];
  const rows = [...ourRows, ...voxelRows];
  /** @type {Record<string, { x: number, y: number, label: string }[]>} */
  const series = {};
  for (const r of rows) (series[name(r)] ??= []).push({ x: cost(r), y: r.rmse, label: `step ${step(r)}` });
  writeFileSync(
    path.join(OUT, `baseline-volume-${view.name}.svg`),
    scatterChart({
      title: `Volume baseline, ${view.name} view: RMSE against cost (${report.resolution}, ${report.renderer.slice(0, 40)})`,
      xLabel: `volume cost per frame, ms (${report.timer === "EXT_disjoint_timer_query_webgl2" ? "GPU timer" : "wall"})`,
      yLabel: "RMSE against the reference (0–255)",
      series: Object.entries(series).map(([n, points]) => ({ name: n, line: true, points })),
      logY: true,
      pareto: true,
    }),
  );
  lines.push(
    `## ${view.name} view`,
    "",
    `![${view.name}](baseline-volume-${view.name}.svg)`,
    "",
    "| primitive | step (voxels) | samples per ray | cost ms | RMSE | SSIM |",
    "| --- | --- | --- | --- | --- | --- |",
    ...rows.map(
      (r) =>
        `| ${name(r)} | ${step(r)} | ${r.samplesPerRay.toFixed(0)} | ${cost(r).toFixed(0)} | ${r.rmse.toFixed(2)} | ` +
        `${r.ssim.toFixed(4)} |`,
    ),
    "",
    `Drift check: our trilinear at step ${PICTURE_STEP} cost ` +
      `${cost(ourRows.find((/** @type {any} */ r) => r.config.interpolation === "trilinear" && r.config.stepVoxels === PICTURE_STEP)).toFixed(0)} ms ` +
      `before the VoxelPrimitive's runs and ${cost(views[view.name].oursAgain).toFixed(0)} ms after them.`,
    "",
    "The VoxelPrimitive against our hardware trilinear at the same step:",
    "",
    "| VoxelPrimitive levels | step | cost ratio | RMSE ratio | samples ratio |",
    "| --- | --- | --- | --- | --- |",
    ...voxelRows.map((/** @type {any} */ voxel) => {
      const mine = ourRows.find(
        (/** @type {any} */ r) =>
          r.config.interpolation === "trilinear" && r.config.stepVoxels === voxel.config.stepSize,
      );
      return (
        `| ${voxel.config.levels} | ${voxel.config.stepSize} | ${(cost(voxel) / cost(mine)).toFixed(2)} | ` +
        `${(voxel.rmse / mine.rmse).toFixed(2)} | ${(voxel.samplesPerRay / mine.samplesPerRay).toFixed(2)} |`
      );
    }),
    "",
    "At equal or better accuracy: for each VoxelPrimitive setting, the cheapest of ours with an RMSE no larger:",
    "",
    "| VoxelPrimitive levels | step | its RMSE | its cost ms | ours | our RMSE | our cost ms | speed-up |",
    "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ...voxelRows.map((/** @type {any} */ voxel) => {
      const match = ourRows
        .filter((/** @type {any} */ r) => r.rmse <= voxel.rmse)
        .sort((/** @type {any} */ a, /** @type {any} */ b) => cost(a) - cost(b))[0];
      const head = `| ${voxel.config.levels} | ${voxel.config.stepSize} | ${voxel.rmse.toFixed(2)} | ${cost(voxel).toFixed(0)} |`;
      return match
        ? `${head} ${name(match).replace("TyphoonVolumePrimitive ", "")} step ${step(match)} | ` +
            `${match.rmse.toFixed(2)} | ${cost(match).toFixed(0)} | ${(cost(voxel) / cost(match)).toFixed(1)}× |`
        : `${head} none as accurate | | | |`;
    }),
    "",
  );
}
await writeMarkdown(path.join(OUT, "baseline-volume.md"), lines);
console.log(
  `bench:baseline-volume: wrote docs/bench/baseline-volume.json, .md, .png and ${VIEWS.length} charts in ` +
    `${report.seconds.toFixed(0)} s`,
);
