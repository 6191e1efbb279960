// @ts-check
// npm run bench:stability-pictures: pictures for the stability studies in docs/accuracy.md, rendered headless from the sample
// typhoon: the grazing view through the eyewall with a method where it holds and where it fails (hybrid
// interpolation as s grows, a step too long). Writes docs/bench/stability-hybrid.png, the images side by side.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { PNG } from "pngjs";
import { ensureSample } from "../../examples/sample.js";
import { startServer } from "../../examples/server.js";
import { launchBrowser } from "../render/harness/browser.js";
import { runInBenchPage } from "./bench-page.js";
import { VOLUME_VIEWS } from "./volume-views.js";

const OUT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../docs/bench");
const WIDTH = 240;
const HEIGHT = 180;
// Left to right; docs/accuracy.md names them in this order.
const HYBRID_STRIP = [
  { interpolation: "trilinear", stepVoxels: 0.5 },
  { interpolation: "hybrid", hybridSpacing: 3, stepVoxels: 1 },
  { interpolation: "hybrid", hybridSpacing: 6, stepVoxels: 1 },
  { interpolation: "trilinear", stepVoxels: 2 },
];

/** The images (RGBA rows from the top, WIDTH × HEIGHT each) side by side, 2 px apart. */
function sideBySide(/** @type {number[][]} */ images) {
  const gap = 2;
  const strip = new PNG({ width: images.length * (WIDTH + gap) - gap, height: HEIGHT });
  strip.data.fill(255);
  images.forEach((rgba, n) => {
    for (let y = 0; y < HEIGHT; y++) {
      for (let x = 0; x < WIDTH; x++) {
        const from = 4 * (x + WIDTH * y);
        const to = 4 * (n * (WIDTH + gap) + x + strip.width * y);
        for (let c = 0; c < 3; c++) strip.data[to + c] = rgba[from + c];
        strip.data[to + 3] = 255;
      }
    }
  });
  return PNG.sync.write(strip);
}

await ensureSample();
const server = await startServer();
const chromium = await launchBrowser();
try {
  const grazing = VOLUME_VIEWS.find((v) => v.name === "grazing");
  const result = await runInBenchPage({
    browser: chromium.browser,
    serverUrl: server.url,
    width: WIDTH,
    height: HEIGHT,
    label: "bench:stability-pictures",
    pageModule: "/test/bench/stability-pictures-page.js",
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
  writeFileSync(path.join(OUT, "stability-hybrid.png"), sideBySide(result.images));
  console.log("bench:stability-pictures: wrote docs/bench/stability-hybrid.png");
} finally {
  await chromium.close();
  await server.close();
}
