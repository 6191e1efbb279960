// @ts-check
// npm run bench:empty-space: empty-space skipping on the sample typhoon, in the volume benchmark's three views, with
// the default transfer function and one that keeps calm air clear: the samples a frame takes with skipping off and on
// (the CPU twin of the shader on every pixel), the frame cost of each (blocks of frames interleaved in one page), and
// the RMSE between the two images. Writes docs/bench/empty-space.json, empty-space.svg and empty-space.md.
import { writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser } from "../../support/browser.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { scatterChart } from "../shared/chart.js";
import { writeMarkdown } from "../shared/markdown.js";
import { VOLUME_VIEWS } from "../shared/volume-views.js";
import { machineDescription } from "../shared/machine.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const OUT = path.join(ROOT, "docs/bench");
const WIDTH = 160;
const HEIGHT = 120;
const TIME = "2017-08-23T01:00:00Z"; // between two steps: both steps' cell ranges count
const TRANSFER_FUNCTIONS = [
  { name: "default (opacity from 0 m/s up)", opacityStops: undefined },
  {
    name: "calm air clear (below 15 m/s)",
    opacityStops: [
      { position: 0, opacity: 0 },
      { position: 0.3, opacity: 0 },
      { position: 0.45, opacity: 0.02 },
      { position: 1, opacity: 0.35 },
    ],
  },
];

await ensureSample();
const server = await startTestServer();
const chromium = await launchBrowser();
const started = performance.now();
/** @type {Record<string, any>} */
const views = {};
try {
  for (const view of VOLUME_VIEWS) {
    views[view.name] = await runInBenchPage({
      browser: chromium.browser,
      serverUrl: server.url,
      width: WIDTH,
      height: HEIGHT,
      label: "bench:empty-space",
      pageModule: "/test/bench/empty-space/page.js",
      exportName: "runEmptySpace",
      spec: {
        manifest: `${server.url}/examples/data/tiles/manifest.json`,
        width: WIDTH,
        height: HEIGHT,
        time: TIME,
        camera: view.camera,
        base: { valueRange: [0, 50], jitter: false },
        transferFunctions: TRANSFER_FUNCTIONS.map((tf) => ({
          name: tf.name,
          opacityStops: tf.opacityStops ?? [
            { position: 0, opacity: 0 },
            { position: 0.3, opacity: 0.02 },
            { position: 1, opacity: 0.35 },
          ],
        })),
        rounds: 4,
        repeats: 3,
      },
    });
    if (views[view.name].glError !== 0) {
      throw new Error(`bench:empty-space: ${view.name}: WebGL error ${views[view.name].glError}`);
    }
    console.log(`bench:empty-space: ${view.name} done`);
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
  seconds: (performance.now() - started) / 1000,
  views: Object.fromEntries(VOLUME_VIEWS.map((v) => [v.name, { camera: v.camera, ...views[v.name] }])),
};
writeFileSync(path.join(OUT, "empty-space.json"), `${JSON.stringify(report, null, 1)}\n`);

/** @param {any} r */
const saved = (r) => 1 - r.samplesOn / r.samplesOff;
writeFileSync(
  path.join(OUT, "empty-space.svg"),
  scatterChart({
    title: "Empty-space skipping: share of samples saved against the frame's cost ratio (on / off)",
    xLabel: "samples saved per frame, %",
    yLabel: "frame cost with skipping / without",
    series: TRANSFER_FUNCTIONS.map((tf) => ({
      name: tf.name,
      points: VOLUME_VIEWS.map((v) => {
        const r = views[v.name].rows.find((/** @type {any} */ row) => row.transferFunction === tf.name);
        return { x: 100 * saved(r), y: r.costOnMs / r.costOffMs, label: v.name };
      }),
    })),
  }),
);
await writeMarkdown(path.join(OUT, "empty-space.md"), [
  "# Empty-space skipping",
  "",
  `Measured by \`npm run bench:empty-space\` on ${report.date.slice(0, 10)}: ${report.machine}, ${report.renderer},`,
  `${report.resolution}, timer: ${report.timer}, the sample typhoon at ${TIME} (between two steps), the views of`,
  "the volume benchmark, hardware trilinear at step 0.5. Samples per frame are the CPU twin's of the shader on every",
  "pixel (the GPU keeps no count); cost is the volume's share of the frame, median of blocks of frames of the two",
  "settings interleaved; RMSE (0–255) is between the images with skipping on and off.",
  "",
  "![samples saved against cost](empty-space.svg)",
  "",
  "| view | transfer function | samples off | samples on | saved | cost off ms | cost on ms | on / off | RMSE |",
  "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
  ...VOLUME_VIEWS.flatMap((v) =>
    views[v.name].rows.map(
      (/** @type {any} */ r) =>
        `| ${v.name} | ${r.transferFunction} | ${r.samplesOff} | ${r.samplesOn} | ${(100 * saved(r)).toFixed(1)} % | ` +
        `${r.costOffMs.toFixed(0)} | ${r.costOnMs.toFixed(0)} | ${(r.costOnMs / r.costOffMs).toFixed(2)} | ${r.rmse.toFixed(3)} |`,
    ),
  ),
]);
console.log(`bench:empty-space: wrote docs/bench/empty-space.json, .md and .svg in ${report.seconds.toFixed(0)} s`);
