// @ts-check
// npm run bench:scale: the work per frame follows the view, not the data set. Three tile sets: the sample domain
// (25° × 20°), a global 0.25° set of 6 levels, and a global 0.25° set of ERA5's 37 pressure levels, hourly (two hours,
// made by `typhoon-tiles synth` and `build` at run time into .tmp/, never committed: about 1 GB of NetCDF). Each is
// seen at the storm (oblique, 1,600 km; and again with the volume clipped to the sample's heights), across the
// antimeridian and from 20,000 km, with the volume and 4,096
// particles at 160×120: the field's resident GPU and CPU bytes, bricks resident and wanted, the levels drawn and the
// one at the storm, the volume's samples per frame and the frame cost. Writes docs/bench/scale.json and scale.md.
// `--only sample|global|era5` runs one set.
import { writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample, makeSampleTiles } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser } from "../../support/browser.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { writeMarkdown } from "../shared/markdown.js";

const OUT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../../docs/bench");
/** Hato's centre near the bench's time (2017-08-23 00:00 UTC), for the level drawn there. */
const STORM = [116.5, 20.5];
/** The sample's top level (200 hPa), m: the storm view again with the volume clipped to the sample's heights. */
const SAMPLE_TOP_M = 11_784;
const VIEWS = [
  { name: "at the storm", camera: { longitude: 116.5, latitude: 7.5, height: 1_600_000, pitch: -45 } },
  {
    name: "at the storm, 0–11.8 km drawn",
    camera: { longitude: 116.5, latitude: 7.5, height: 1_600_000, pitch: -45 },
    volume: { clip: { maximumHeightM: SAMPLE_TOP_M } },
  },
  { name: "across the antimeridian", camera: { longitude: 180, latitude: 15, height: 3_000_000, pitch: -50 } },
  { name: "from 20,000 km", camera: { longitude: 116.5, latitude: 20.5, height: 20_000_000, pitch: -90 } },
];
/**
 * The field's maximumScreenSpaceError: 2 pixels of this 160×120 canvas are 16 (the default) of a 1280×960 one, so
 * each view loads the levels a screen of that size asks for, at a cost measured on the small canvas.
 */
const SCREEN_SPACE_ERROR = 2;
const ERA5_LEVELS =
  "1,2,3,5,7,10,20,30,50,70,100,125,150,175,200,225,250,300,350,400,450,500,550,600,650,700,750,775,800,825,850,875,900,925,950,975,1000";

const only = process.argv.includes("--only") ? process.argv[process.argv.indexOf("--only") + 1] : undefined;
await ensureSample();
const sets = [
  {
    key: "sample",
    name: "sample domain (105–130° E, 10–30° N, 0.25°, 14 levels)",
    manifest: async () => "/examples/data/tiles/manifest.json",
  },
  {
    key: "global",
    name: "global (180° W–180° E, 80° S–80° N, 0.25°, 6 levels)",
    manifest: () => makeSampleTiles("bench-global", { bbox: "-180,-80,180,80", resolution: "0.25" }),
  },
  {
    key: "era5",
    name: "global ERA5-like (180° W–180° E, 90° S–90° N, 0.25°, 37 levels, hourly)",
    manifest: () =>
      makeSampleTiles("bench-era5-global", {
        bbox: "-180,-90,180,90",
        resolution: "0.25",
        levels: ERA5_LEVELS,
        times: [
          "--start",
          "2017-08-23T00:00:00Z",
          "--end",
          "2017-08-23T01:00:00Z",
          "--step",
          "1",
          "--format",
          "netcdf3-64bit",
        ],
      }),
  },
].filter((set) => only === undefined || set.key === only);
const server = await startTestServer();
const chromium = await launchBrowser();
const rows = [];
try {
  for (const set of sets) {
    const manifest = await set.manifest();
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
          manifest: `${server.url}${manifest}`,
          width: 160,
          height: 120,
          time: "2017-08-23T00:00:00Z",
          camera: view.camera,
          volume: view.volume ?? {},
          repeats: 3,
          storm: STORM,
          maximumScreenSpaceError: SCREEN_SPACE_ERROR,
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
  "volume and 4,096 particles over each tile set, once the field holds steady, with `maximumScreenSpaceError: 2`:",
  "the levels a 1280×960 canvas asks for at the default 16. GPU bytes are the field's bricks for",
  "the volume and the particles together (speed, u, v; both bracketing steps); bricks are those on the GPU and those",
  "the frame wants (per variable and step, with their ancestors). Levels count from 0, the coarsest. Samples per",
  "frame are the volume's, from the CPU twin on every 16th pixel (skipping as the GPU does); of those pixels' rays",
  "that meet the volume, the mean length inside it (to the ground) and the share that take `maximumSamples` (256).",
  "Frame cost is the wall time of a forced render",
  "minus the empty scene's, median of three. The second storm view clips the volume to the sample's heights (up to",
  "200 hPa): the ERA5-like set's 37 levels reach 1 hPa, 48 km, drawn 1,434 km thick at the default 30× exaggeration.",
  "",
  "| tile set | view | levels drawn (of) | level at the storm | field GPU MB | field CPU MB | bricks resident / wanted | samples per frame | mean ray path km | rays at the sample cap | frame cost ms |",
  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
  ...rows.map(
    (r) =>
      `| ${r.set} | ${r.view} | ${r.levelsDrawn.join(", ")} (${r.levels}) | ${r.levelAtStorm < 0 ? "not in view" : r.levelAtStorm} | ` +
      `${mb(r.residentBytes.gpu)} | ${mb(r.residentBytes.cpu)} | ${r.bricks.resident} / ${r.bricks.wanted} | ` +
      `${(r.samplesPerFrame / 1e6).toFixed(2)} M | ${r.meanPathKm.toFixed(0)} | ${(100 * r.raysAtSampleCap).toFixed(0)} % | ` +
      `${r.frameMs.toFixed(0)} |`,
  ),
]);
console.log("bench:scale: wrote docs/bench/scale.json and scale.md");
