// @ts-check
// `npm run snapshot -- --out view.png [--time ISO] [--camera lon,lat,height[,heading,pitch]] [--size WxH]
// [--particles N] [--settle-frames N]`: renders the demo page (examples/index.html) headless, the sample typhoon
// fused, and writes a PNG. For machines without a display and for the pictures in docs/.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { launchBrowser, openPage } from "../test/support/browser.js";
import { ensureSample } from "./sample.js";
import { startServer } from "./server.js";

const USAGE =
  "usage: npm run snapshot -- --out FILE.png [--time ISO-8601] [--camera lon,lat,height[,heading,pitch]] " +
  "[--size WIDTHxHEIGHT] [--particles N] [--settle-frames N]";

/** The demo's view when no --camera is given: the South China Sea from the south-east, the storm in front. */
export const DEFAULT_CAMERA = { longitude: 114, latitude: 12.5, height: 1_600_000, heading: 0, pitch: -50 };

/**
 * @typedef {{ longitude: number, latitude: number, height: number, heading: number, pitch: number }} Camera
 * @typedef {{ out: string, time?: string, camera: Camera, width: number, height: number,
 *   particles?: number, settleFrames: number }} SnapshotOptions
 */

/**
 * Reads the command line; throws an Error naming the option and what is wrong.
 * @param {string[]} argv
 * @returns {SnapshotOptions}
 */
export function parseSnapshotArgs(argv) {
  /** @type {Record<string, string>} */
  const values = {};
  for (let i = 0; i < argv.length; i++) {
    const name = argv[i];
    if (!["--out", "--time", "--camera", "--size", "--particles", "--settle-frames"].includes(name)) {
      throw new Error(`snapshot: unknown option ${name}\n${USAGE}`);
    }
    const value = argv[++i];
    if (value === undefined || value.startsWith("--")) throw new Error(`snapshot: ${name} needs a value\n${USAGE}`);
    values[name] = value;
  }
  if (!values["--out"]) throw new Error(`snapshot: --out FILE.png is required\n${USAGE}`);
  if (!values["--out"].toLowerCase().endsWith(".png")) {
    throw new Error(`snapshot: --out ${values["--out"]}: the file must end in .png`);
  }
  if (values["--time"] !== undefined && Number.isNaN(Date.parse(values["--time"]))) {
    throw new Error(`snapshot: --time ${values["--time"]} is not an ISO 8601 time (e.g. 2017-08-23T03:00:00Z)`);
  }
  const [width, height] = (values["--size"] ?? "640x480").split("x").map(Number);
  if (!(Number.isInteger(width) && Number.isInteger(height) && width >= 16 && height >= 16 && width * height <= 4e6)) {
    throw new Error(`snapshot: --size ${values["--size"]} must be WIDTHxHEIGHT, 16 to 4 million pixels`);
  }
  return {
    out: path.resolve(values["--out"]),
    time: values["--time"],
    camera: parseCamera(values["--camera"]),
    width,
    height,
    particles: values["--particles"] === undefined ? undefined : positiveInteger("--particles", values["--particles"]),
    settleFrames: positiveInteger("--settle-frames", values["--settle-frames"] ?? "40"),
  };
}

/** @param {string | undefined} text @returns {Camera} */
function parseCamera(text) {
  if (text === undefined) return DEFAULT_CAMERA;
  const numbers = text.split(",").map(Number);
  const [longitude, latitude, height, heading = 0, pitch = -90] = numbers;
  const valid =
    (numbers.length === 3 || numbers.length === 5) &&
    numbers.every(Number.isFinite) &&
    Math.abs(latitude) <= 90 &&
    height > 0;
  if (!valid) {
    throw new Error(
      `snapshot: --camera ${text} must be lon,lat,height[,heading,pitch] in degrees and metres (|lat| ≤ 90, height > 0)`,
    );
  }
  return { longitude, latitude, height, heading, pitch };
}

/** @param {string} name @param {string} text */
function positiveInteger(name, text) {
  const value = Number(text);
  if (!Number.isInteger(value) || value < 1) throw new Error(`snapshot: ${name} ${text} must be a positive integer`);
  return value;
}

/**
 * Renders the demo and writes the PNG. The page's own render loop is stopped and frames are driven one by one, so
 * the picture does not depend on the machine's speed: the globe's imagery and the field's tiles are waited for, then
 * `settleFrames` frames grow the particle trails.
 * @param {SnapshotOptions} options
 * @returns {Promise<{ out: string, bytes: number, problems: string[] }>}
 */
export async function snapshot(options) {
  await ensureSample();
  const server = await startServer();
  const chromium = await launchBrowser();
  try {
    const { page, problems } = await openPage(chromium.browser, `${server.url}/examples/index.html`, {
      width: options.width,
      height: options.height,
    });
    // The demo's layers, or its message saying why there are none: however long this machine takes to get there.
    await page.waitForFunction(
      () => {
        const demo = /** @type {any} */ (window);
        return (demo.volume && demo.particles) || !document.getElementById("message")?.hidden;
      },
      { polling: 200 },
    );
    const dataUrl = await page.evaluate(renderSettled, {
      time: options.time,
      camera: options.camera,
      particles: options.particles,
      settleFrames: options.settleFrames,
    });
    const message = await page.$eval("#message", (element) =>
      /** @type {HTMLElement} */ (element).hidden ? "" : element.textContent,
    );
    await page.close();
    if (message) throw new Error(`snapshot: the demo says: ${message}`);
    const bytes = Buffer.from(dataUrl.slice(dataUrl.indexOf(",") + 1), "base64");
    mkdirSync(path.dirname(options.out), { recursive: true });
    writeFileSync(options.out, bytes);
    return { out: options.out, bytes: bytes.length, problems: [...problems] };
  } finally {
    await chromium.close();
    await server.close();
  }
}

/**
 * In the page: stop the render loop, set the clock and camera, wait for imagery and tiles, render, read back.
 * @param {{ time?: string, camera: Camera, particles?: number, settleFrames: number }} spec
 */
async function renderSettled({ time, camera, particles, settleFrames }) {
  const { viewer, field } = /** @type {any} */ (window);
  if (particles !== undefined) /** @type {any} */ (window).particles.setOptions({ particleCount: particles });
  const Cesium = /** @type {any} */ (window).Cesium;
  viewer.useDefaultRenderLoop = false;
  viewer.clock.shouldAnimate = false;
  if (time !== undefined) viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(time);
  viewer.camera.setView({
    destination: Cesium.Cartesian3.fromDegrees(camera.longitude, camera.latitude, camera.height),
    orientation: { heading: Cesium.Math.toRadians(camera.heading), pitch: Cesium.Math.toRadians(camera.pitch) },
  });
  const frame = () =>
    new Promise((resolve) => {
      viewer.resize();
      viewer.render();
      setTimeout(resolve, 20);
    });
  // Settled: the globe's tiles are in and the field has held the same bytes for five frames.
  let steady = 0;
  let last = -1;
  for (let i = 0; i < 600 && steady < 5; i++) {
    await frame();
    const bytes = field.residentBytes.gpu;
    steady = viewer.scene.globe.tilesLoaded && bytes > 0 && bytes === last ? steady + 1 : 0;
    last = bytes;
  }
  for (let i = 0; i < settleFrames; i++) await frame();
  viewer.resize();
  viewer.render();
  return viewer.scene.canvas.toDataURL("image/png");
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? "").href) {
  try {
    const result = await snapshot(parseSnapshotArgs(process.argv.slice(2)));
    for (const problem of result.problems) console.warn(`snapshot: the page reported ${problem}`);
    console.log(`snapshot: wrote ${result.out} (${(result.bytes / 1024).toFixed(0)} KiB)`);
  } catch (error) {
    console.error(error instanceof Error ? error.message : String(error));
    process.exitCode = 1;
  }
}
