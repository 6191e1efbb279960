// @ts-check
// npm run bench:temporal: the error of blending in time for 1-, 3- and 6-hourly input against the true field (the
// synthetic Hato evaluated at the in-between times themselves), measured on the library's own blend:
// - its CPU twin, TyphoonField.sample (in Node, on tile sets the tool built: tiles.js), in "linear" blending (paper
//   Eq. 13) and in "motion" blending along the track the tool found in the grid (`--track auto`) or the storm's own
//   (`--track FILE`): RMSE of wind speed at 1000 hPa over the grid, within 150 km of the eye, beyond 600 km (the far
//   field, which "motion" must leave as "linear" has it), the worst error, and the CPU time per grid (cpu.js);
// - the GPU, the volume primitive drawn at 03Z between steps 2, 3 and 6 h apart, in both blendings, each image held to
//   its CPU twin's and compared with the truth drawn at 03Z itself (gpu.js), and the ghost pictured from those images.
// Writes docs/bench/temporal.json, temporal.svg, temporal-ghost.png and temporal.md.
import { writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { launchBrowser } from "../../support/browser.js";
import { startTestServer } from "../../support/server.js";
import { scatterChart } from "../shared/chart.js";
import { writeMarkdown } from "../shared/markdown.js";
import { pictureGrid } from "../shared/picture-grid.js";
import { cpuErrors, EYE_KM, FAR_KM } from "./cpu.js";
import { meanRgbDifference } from "../../support/ghost-scene.js";
import { GPU_HEIGHT, GPU_WIDTH, gpuImage } from "./gpu.js";
import { GAPS_H, GPU_PAIRS_H, GPU_TIME, temporalTileSets } from "./tiles.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const OUT = path.join(ROOT, "docs/bench");
const lib = await import("../../../dist/cesium-typhoon.js");
const sets = await temporalTileSets();

/** @type {{ gapH: number, method: string, rmseMps: number, eyeRmseMps: number, farRmseMps: number, worstMps: number, msPerGrid: number, trackOffKm?: number }[]} */
const rows = [];
for (const gapH of GAPS_H) {
  const found = await cpuErrors(lib, sets.cpu[gapH].found);
  const own = await cpuErrors(lib, sets.cpu[gapH].true);
  rows.push({ gapH, method: "linear", ...found.linear });
  rows.push({ gapH, method: "motion, track found in the grid", ...found.motion, trackOffKm: found.trackOffKm });
  rows.push({ gapH, method: "motion, the storm's own track", ...own.motion });
}

const server = await startTestServer();
const chromium = await launchBrowser();
const session = { browser: chromium.browser, serverUrl: server.url };
/** @type {{ gapH: number, weight: number, linearOff: number, motionOff: number, linearTwin: number, motionTwin: number, motionTwinMax: number, linearMs: number, motionMs: number }[]} */
const gpuRows = [];
/** @type {ArrayLike<number>[]} */
let ghost = [];
try {
  const truth = await gpuImage(session, sets.gpuTruth, "linear");
  if (truth.weight !== 0) throw new Error(`bench:temporal: the truth was blended (weight ${truth.weight})`);
  for (const gapH of Object.keys(GPU_PAIRS_H).map(Number)) {
    const linear = await gpuImage(session, sets.gpu[gapH], "linear");
    const motion = await gpuImage(session, sets.gpu[gapH], "motion");
    if (!motion.motion) throw new Error(`bench:temporal: the ${gapH}-hour GPU set blended without its track`);
    gpuRows.push({
      gapH,
      weight: motion.weight,
      linearOff: meanRgbDifference(linear.image, truth.image),
      motionOff: meanRgbDifference(motion.image, truth.image),
      linearTwin: linear.twinMean,
      motionTwin: motion.twinMean,
      motionTwinMax: motion.twinMax,
      linearMs: linear.frameMs,
      motionMs: motion.frameMs,
    });
    if (gapH === 6) ghost = [truth.image, linear.image, motion.image];
  }
} finally {
  await chromium.close();
  await server.close();
}

/** `rgba` (width × height) scaled up `k` times, nearest. */
function scaled(/** @type {ArrayLike<number>} */ rgba, /** @type {number} */ k) {
  const out = new Uint8Array(GPU_WIDTH * k * GPU_HEIGHT * k * 4);
  for (let y = 0; y < GPU_HEIGHT * k; y++) {
    for (let x = 0; x < GPU_WIDTH * k; x++) {
      const from = 4 * (Math.floor(x / k) + GPU_WIDTH * Math.floor(y / k));
      for (let c = 0; c < 4; c++) out[4 * (x + GPU_WIDTH * k * y) + c] = rgba[from + c];
    }
  }
  return out;
}
writeFileSync(
  path.join(OUT, "temporal-ghost.png"),
  pictureGrid([ghost.map((image) => scaled(image, 3))], 3 * GPU_WIDTH, 3 * GPU_HEIGHT, 6),
);

const METHODS = [...new Set(rows.map((r) => r.method))];
const report = {
  date: new Date().toISOString(),
  field: "wind speed at 1000 hPa, 0.25°, 105–130° E × 10–35° N, 2017-08-22T06Z to 2017-08-23T06Z",
  cost: `CPU time of TyphoonField.sample over one 101×101 grid in Node ${process.version}, median`,
  rows,
  gpu: gpuRows,
};
writeFileSync(path.join(OUT, "temporal.json"), `${JSON.stringify(report, null, 1)}\n`);
writeFileSync(
  path.join(OUT, "temporal.svg"),
  scatterChart({
    title: "Blending in time (the library's CPU twin): error of wind speed against the true field",
    xLabel: "time between input steps, hours",
    yLabel: "RMSE of wind speed, m/s",
    series: METHODS.flatMap((method) => [
      {
        name: `${method}, within ${EYE_KM} km of the eye`,
        line: true,
        points: rows.filter((r) => r.method === method).map((r) => ({ x: r.gapH, y: r.eyeRmseMps })),
      },
      {
        name: `${method}, whole grid`,
        line: true,
        points: rows.filter((r) => r.method === method).map((r) => ({ x: r.gapH, y: r.rmseMps })),
      },
    ]),
    logY: true,
  }),
);
const far = (/** @type {number} */ gapH, /** @type {string} */ method) =>
  rows.find((r) => r.gapH === gapH && r.method === method)?.farRmseMps ?? NaN;
const farChange = Math.max(...GAPS_H.map((g) => Math.abs(far(g, METHODS[1]) - far(g, "linear"))));
const worstTrackKm = Math.max(...rows.map((r) => r.trackOffKm ?? 0));
await writeMarkdown(path.join(OUT, "temporal.md"), [
  "# Temporal interpolation: the library's linear and motion-compensated blending against the true field",
  "",
  `Measured by \`npm run bench:temporal\` on ${report.date.slice(0, 10)}: ${report.field}; tile sets built by ` +
    "`typhoon-tiles synth` and `build` every 1, 3 and 6 hours, blended at a quarter, half and three quarters of " +
    'each step by the library\'s CPU twin, `TyphoonField.sample`: `timeBlending: "linear"` (paper Eq. 13) and ' +
    '`"motion"` (each step shifted along the storm track before blending, docs/field.md), with the track that ' +
    "`build --track auto` found in the grid or with the storm's own (`--track FILE`). " +
    `Cost: ${report.cost}.`,
  "",
  "![temporal](temporal.svg)",
  "",
  "| input every | blending | RMSE, whole grid | RMSE within 150 km of the eye | RMSE beyond 600 km | worst error | cost per grid |",
  "| --- | --- | --- | --- | --- | --- | --- |",
  ...rows.map(
    (r) =>
      `| ${r.gapH} h | ${r.method} | ${r.rmseMps.toFixed(2)} m/s | ${r.eyeRmseMps.toFixed(2)} m/s | ` +
      `${r.farRmseMps.toFixed(4)} m/s | ${r.worstMps.toFixed(1)} m/s | ${r.msPerGrid.toFixed(1)} ms |`,
  ),
  "",
  `The track found in the grid is at most ${worstTrackKm.toFixed(1)} km from the true eye. Beyond ${FAR_KM} km of ` +
    `the eye "motion" changes the RMSE by at most ${farChange.toExponential(1)} m/s (the shift fades to nothing ` +
    "between 300 km and at least 600 km from the centre).",
  "",
  `## On the GPU`,
  "",
  `The volume primitive drawn from above at ${GPU_TIME.slice(11, 16)}Z (0.25°, 1000/850/500 hPa, ` +
    `${GPU_WIDTH}×${GPU_HEIGHT} pixels) between two steps of the same storm, each blending's image compared with ` +
    "the truth (a 1-hourly set drawn at 03Z itself, a step) and with its own CPU twin (the reference ray caster " +
    "with the same blend): mean per-pixel RGB difference, 0–255; and the time of one frame in each blending " +
    "(SwiftShader, one frame each after a warm-up frame: noisy).",
  "",
  "| steps | at | linear: off the truth | motion: off the truth | linear: off its twin | motion: off its twin (worst pixel) | frame, linear / motion |",
  "| --- | --- | --- | --- | --- | --- | --- |",
  ...gpuRows.map(
    (r) =>
      `| ${GPU_PAIRS_H[r.gapH].map((h) => `0${h}Z`).join(", ")} (${r.gapH} h) | ${(r.weight * 100).toFixed(0)} % | ` +
      `${r.linearOff.toFixed(2)} | ${r.motionOff.toFixed(2)} | ${r.linearTwin.toFixed(2)} | ` +
      `${r.motionTwin.toFixed(2)} (${r.motionTwinMax.toFixed(1)}) | ${r.linearMs.toFixed(0)} / ${r.motionMs.toFixed(0)} ms |`,
  ),
  "",
  "Halfway between 00Z and 06Z, left to right: the truth at 03Z, the linear blend (two half-eyes: the ghost), the " +
    "motion blend (one eye, where it is at 03Z), as the GPU draws them.",
  "",
  "![ghost](temporal-ghost.png)",
]);
console.log(`bench:temporal: ${JSON.stringify(rows.map((r) => [r.gapH, r.method, r.eyeRmseMps.toFixed(2)]))}`);
console.log(`bench:temporal: GPU ${JSON.stringify(gpuRows)}`);
