// @ts-check
// npm run bench:stability-pictures: pictures for the stability studies in docs/accuracy.md, rendered headless from the sample
// typhoon: the grazing view through the eyewall with a method where it holds and where it fails (hybrid
// interpolation as s grows, a step too long), written as docs/bench/stability-hybrid.png, the images side by side;
// and one particle's path in solid-body rotation with 2-hour steps per integrator (Euler spirals out), written as
// docs/bench/stability-euler.svg.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser } from "../../support/browser.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { pictureGrid } from "../shared/picture-grid.js";
import { scatterChart } from "../shared/chart.js";
import { VOLUME_VIEWS } from "../shared/volume-views.js";

const OUT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../../docs/bench");
const WIDTH = 240;
const HEIGHT = 180;
// Left to right; docs/accuracy.md names them in this order.
const HYBRID_STRIP = [
  { interpolation: "trilinear", stepVoxels: 0.5 },
  { interpolation: "hybrid", hybridSpacing: 3, stepVoxels: 1 },
  { interpolation: "hybrid", hybridSpacing: 6, stepVoxels: 1 },
  { interpolation: "trilinear", stepVoxels: 2 },
];

await ensureSample();
const server = await startTestServer();
const chromium = await launchBrowser();
try {
  const grazing = VOLUME_VIEWS.find((v) => v.name === "grazing");
  const result = await runInBenchPage({
    browser: chromium.browser,
    serverUrl: server.url,
    width: WIDTH,
    height: HEIGHT,
    label: "bench:stability-pictures",
    pageModule: "/test/bench/stability-pictures/page.js",
    exportName: "renderVolumeStrip",
    spec: {
      manifest: `${server.url}/examples/data/tiles/manifest.json`,
      width: WIDTH,
      height: HEIGHT,
      time: "2017-08-23T00:00:00Z",
      camera: grazing?.camera,
      base: { valueRange: [0, 50], maximumSamples: 4096 },
      configs: HYBRID_STRIP,
    },
  });
  if (result.glError !== 0) throw new Error(`bench:stability-pictures: WebGL error ${result.glError}`);
  mkdirSync(OUT, { recursive: true });
  writeFileSync(path.join(OUT, "stability-hybrid.png"), pictureGrid([result.images], WIDTH, HEIGHT, 2));
  const DT_S = 7200;
  const TURNS = 2;
  const spiral = await runInBenchPage({
    browser: chromium.browser,
    serverUrl: server.url,
    width: 160,
    height: 120,
    label: "bench:stability-pictures",
    pageModule: "/test/bench/stability-pictures/page.js",
    exportName: "traceRotation",
    // 3° east of the centre of a rotation with one turn in 48 hours: 24 steps a turn.
    spec: { integrators: ["euler", "rk2", "rk4"], start: [123, 20], dtS: DT_S, steps: (TURNS * 48 * 3600) / DT_S },
  });
  const [lon0, lat0] = spiral.center;
  const km = (/** @type {number[]} */ [lon, lat]) => ({
    x: (lon - lon0) * 111.195 * Math.cos((lat0 * Math.PI) / 180),
    y: (lat - lat0) * 111.195,
  });
  const exact = Array.from({ length: 97 }, (_, k) => {
    const angle = (2 * Math.PI * k) / 96;
    const r = 3 * 111.195 * Math.cos((lat0 * Math.PI) / 180);
    return { x: r * Math.cos(angle), y: r * Math.sin(angle) };
  });
  writeFileSync(
    path.join(OUT, "stability-euler.svg"),
    scatterChart({
      title: `One particle, ${TURNS} turns of solid-body rotation in steps of ${DT_S / 3600} h (24 a turn)`,
      xLabel: "km east of the centre",
      yLabel: "km north of the centre",
      series: [
        { name: "exact orbit", line: true, points: exact },
        ...Object.entries(spiral.paths).map(([integrator, points]) => ({
          name: integrator,
          line: true,
          points: /** @type {number[][]} */ (points).map(km),
        })),
      ],
      width: 760,
      height: 600,
    }),
  );
  console.log("bench:stability-pictures: wrote docs/bench/stability-hybrid.png and stability-euler.svg");
} finally {
  await chromium.close();
  await server.close();
}
