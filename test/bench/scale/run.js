// @ts-check
// npm run bench:scale: the work per frame follows the view, not the data set. The sample domain (25° × 20°) and a
// global 0.25° tile set (six levels, 1441 × 641 cells a level), each seen at the typhoon and from far away: frame
// cost of the volume and 4,096 particles, the field's resident GPU and CPU bytes, the level of detail chosen and
// the 3D texture drawn. Writes docs/bench/scale.json and scale.md.
import { writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser } from "../../support/browser.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { makeSampleTiles } from "../../support/tiles.js";
import { writeMarkdown } from "../shared/markdown.js";

const OUT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../../docs/bench");
const VIEWS = [
  { name: "at the typhoon", camera: { longitude: 114.5, latitude: 21.5, height: 900_000, pitch: -90 } },
  { name: "from far away", camera: { longitude: 114.5, latitude: 21.5, height: 20_000_000, pitch: -90 } },
];

await ensureSample();
const sets = [
  { name: "sample domain (105–130° E, 10–30° N, 0.25°, 14 levels)", manifest: "/examples/data/tiles/manifest.json" },
  {
    name: "global (180° W–180° E, 80° S–80° N, 0.25°, 6 levels)",
    manifest: await makeSampleTiles("bench-global", { bbox: "-180,-80,180,80", resolution: "0.25" }),
  },
];
const server = await startTestServer();
const chromium = await launchBrowser();
const rows = [];
try {
  for (const set of sets) {
    for (const view of VIEWS) {
      const result = await runInBenchPage({
        browser: chromium.browser,
        serverUrl: server.url,
        width: 160,
        height: 120,
        label: "bench:scale",
        pageModule: "/test/bench/scale/page.js",
        exportName: "runScaleView",
        spec: {
          manifest: `${server.url}${set.manifest}`,
          width: 160,
          height: 120,
          time: "2017-08-23T00:00:00Z",
          camera: view.camera,
          repeats: 3,
        },
      });
      rows.push({ set: set.name, view: view.name, ...result });
      console.log(`bench:scale: ${set.name}, ${view.name}: ${JSON.stringify(result)}`);
    }
  }
} finally {
  await chromium.close();
  await server.close();
}
const report = { date: new Date().toISOString(), resolution: "160×120", rows };
writeFileSync(path.join(OUT, "scale.json"), `${JSON.stringify(report, null, 1)}\n`);
const mb = (/** @type {number} */ bytes) => (bytes / 1e6).toFixed(1);
await writeMarkdown(path.join(OUT, "scale.md"), [
  "# Scale: the work per frame follows the view",
  "",
  `Measured by \`npm run bench:scale\` on ${report.date.slice(0, 10)} at ${report.resolution} (SwiftShader): the`,
  "volume and 4,096 particles over each tile set, once the field holds steady. Frame cost is the wall time of a",
  "forced render minus the empty scene's, median of three.",
  "",
  "| tile set | view | level of detail | 3D texture | field GPU MB | field CPU MB | frame cost ms |",
  "| --- | --- | --- | --- | --- | --- | --- |",
  ...rows.map(
    (r) =>
      `| ${r.set} | ${r.view} | ${r.level + 1} of ${r.levels} | ${r.texture.join(" × ")} | ` +
      `${mb(r.residentBytes.gpu)} | ${mb(r.residentBytes.cpu)} | ${r.frameMs.toFixed(0)} |`,
  ),
]);
console.log("bench:scale: wrote docs/bench/scale.json and scale.md");
