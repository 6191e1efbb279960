// @ts-check
// npm run bench:baseline-particles: the npm package cesium-wind-layer 0.10.1 against our WindParticlePrimitive, in
// one headless browser session (test/bench/baseline-particles/page.html, one Cesium for both).
// Cost: frame time of each on the sample typhoon's lowest level, same camera, clock step, particle count and
// on-screen particle size, their blocks of frames taking turns with the empty scene's. Accuracy: where each one's
// particles go in solid-body rotation (half a turn and one turn) and in a uniform wind at 60°N, read back from the
// GPU. Writes docs/bench/baseline-particles.json, baseline-particles.svg and baseline-particles.md.
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser, openPage } from "../../support/browser.js";
import { FLOWS } from "../../support/flows.js";
import { writeFlowTileSets } from "../../support/tiles.js";
import { median } from "../shared/frame-timer.js";
import { scatterChart } from "../shared/chart.js";
import { writeMarkdown } from "../shared/markdown.js";
import { machineDescription } from "../shared/machine.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const OUT = path.join(ROOT, "docs/bench");
const WORK = path.join(ROOT, ".tmp/bench-baseline-particles");
const LABEL = "bench:baseline-particles";
// cesium-wind-layer takes a particle texture size; the count is its square.
const SIZES = [64, 128, 256, 512];
const ROTATION_STEPS_S = [900, 1800, 3600];
const TURN_S = 48 * 3600;
const R = 6371000;
const RAD = Math.PI / 180;
const KM_PER_DEG = (R * RAD) / 1000;
// The cost runs: the camera of bench:particles, its clock step, blocks of frames (see runCosts in the page).
const COST_CAMERA = { longitude: 114.5, latitude: 19, height: 3_500_000, pitch: -90 };
const COST_SIZE = { width: 320, height: 240 };
const COST_TIME = "2017-08-22T12:00:00Z";
const COST_DT_S = 300;
const COST_ROUNDS = 3;
const COST_FRAMES_PER_BLOCK = 2;

/** A uniform wind of 10 m/s east and 10 m/s north at 55°N–65°N, where a degree of longitude is half as long as at 0°. */
const EAST_NORTH = {
  grid: { lon: [0, 0.25, 81], lat: [55, 0.25, 41] },
  heights: [1000],
  times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"],
  camera: { longitude: 10, latitude: 60, height: 3.0e6 },
  speedMps: 10,
  /** @param {number} _lon @param {number} _lat @param {number} _h @param {number} _t @param {Float64Array} out */
  wind(_lon, _lat, _h, _t, out) {
    out[0] = 10;
    out[1] = 10;
    out[2] = 0;
  },
};
const EAST_NORTH_DT_S = 600;
const EAST_NORTH_STEPS = 6;

/** cesium-wind-layer's metres per degree of longitude and latitude (lengthOfLonLat, its calculateSpeed shader). */
function theirMetresPerDegree(/** @type {number} */ latDeg) {
  const p = latDeg * RAD;
  return [
    111412.84 * Math.cos(p) - 93.5 * Math.cos(3 * p) + 0.118 * Math.cos(5 * p),
    111132.92 - 559.82 * Math.cos(2 * p) + 1.175 * Math.cos(4 * p) - 0.0023 * Math.cos(6 * p),
  ];
}

/**
 * The exact motion of cesium-wind-layer's equations (its metric, the analytic wind): RK4 in float64, 60 s steps.
 * `shiftDeg` moves the wind that far east and north, as its sampling does: half a cell, for it reads its linearly
 * filtered u and v textures at index / size, without the half-texel offset.
 * @param {any} flow @param {number} lon @param {number} lat @param {number} seconds @param {number} [shiftDeg]
 */
function theirExact(flow, lon, lat, seconds, shiftDeg = 0) {
  const wind = new Float64Array(3);
  const rate = (/** @type {number} */ x, /** @type {number} */ y) => {
    flow.wind(x - shiftDeg, y - shiftDeg, 0, 0, wind);
    const [mx, my] = theirMetresPerDegree(y);
    return [wind[0] / mx, wind[1] / my];
  };
  const h = 60;
  for (let t = 0; t < seconds; t += h) {
    const k1 = rate(lon, lat);
    const k2 = rate(lon + (h / 2) * k1[0], lat + (h / 2) * k1[1]);
    const k3 = rate(lon + (h / 2) * k2[0], lat + (h / 2) * k2[1]);
    const k4 = rate(lon + h * k3[0], lat + h * k3[1]);
    lon += (h / 6) * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    lat += (h / 6) * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
  }
  return [lon, lat];
}

/** 50th and 95th percentiles. @param {number[]} values */
function percentiles(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return { median: median(sorted), p95: sorted[Math.floor(sorted.length * 0.95)] };
}

/**
 * Opens the baseline page once; `call(name, spec)` runs one export of the page module in it and turns the page's
 * problems into an error.
 * @param {import("puppeteer-core").Browser} browser @param {string} serverUrl
 */
async function openBaselinePage(browser, serverUrl) {
  const { page, problems } = await openPage(browser, `${serverUrl}/test/bench/baseline-particles/page.html`, {
    width: 320,
    height: 240,
  });
  return {
    /** @param {string} name @param {unknown} spec @returns {Promise<any>} */
    async call(name, spec) {
      const result = await page.evaluate(
        async (module, n, s) => (await import(module))[n](s),
        "/test/bench/baseline-particles/page.js",
        name,
        /** @type {any} */ (spec),
      );
      if (problems.length > 0) throw new Error(`${LABEL}: the page reported ${problems.join("; ")}`);
      if (result.glError !== 0) throw new Error(`${LABEL}: ${name} left WebGL error ${result.glError}`);
      return result;
    },
    close: () => page.close(),
  };
}

/**
 * Solid-body rotation: the error after one turn against the exact solution of each library's own equations (ours:
 * back at the start; theirs: its ellipsoidal metric makes the orbits slightly elliptic, theirExact), its distance
 * from the start, and the centre the particles turn about, from half a turn: (start + half-turn position) / 2.
 * @param {any} page
 */
async function rotationAccuracy(page, /** @type {string} */ serverUrl) {
  const flow = FLOWS.rotation;
  const [lonC, latC] = flow.center;
  const cosC = Math.cos(latC * RAD);
  const km = (/** @type {number} */ dLon, /** @type {number} */ dLat) => KM_PER_DEG * Math.hypot(dLon * cosC, dLat);
  const rows = [];
  for (const dtS of ROTATION_STEPS_S) {
    const steps = TURN_S / dtS;
    for (const library of ["ours", "theirs"]) {
      const run = await page.call("runTracking", {
        library,
        manifest: `${serverUrl}/.tmp/bench-baseline-particles/rotation/manifest.json`,
        camera: flow.camera,
        size: 16,
        dtS,
        snapshots: [steps / 2, steps],
      });
      const fromStart = [];
      const fromExact = [];
      const fromShifted = [];
      const centreEast = [];
      const centreNorth = [];
      const exactCentreEast = [];
      const exactCentreNorth = [];
      for (let i = 0; i < run.alive.length; i++) {
        const [lon0, lat0] = [run.start[2 * i], run.start[2 * i + 1]];
        const [lonH, latH] = [run.snapshots[0][2 * i], run.snapshots[0][2 * i + 1]];
        const [lon1, lat1] = [run.snapshots[1][2 * i], run.snapshots[1][2 * i + 1]];
        const radius = Math.hypot((lon0 - lonC) * cosC, lat0 - latC);
        if (radius < 1 || radius > 6 || !run.alive[i]) continue;
        const [exactLon, exactLat] = library === "ours" ? [lon0, lat0] : theirExact(flow, lon0, lat0, TURN_S);
        const [halfLon, halfLat] =
          library === "ours" ? [2 * lonC - lon0, 2 * latC - lat0] : theirExact(flow, lon0, lat0, TURN_S / 2);
        fromStart.push(km(lon1 - lon0, lat1 - lat0));
        fromExact.push(km(lon1 - exactLon, lat1 - exactLat));
        if (library === "theirs") {
          const [shiftedLon, shiftedLat] = theirExact(flow, lon0, lat0, TURN_S, flow.grid.lon[1] / 2);
          fromShifted.push(km(lon1 - shiftedLon, lat1 - shiftedLat));
        }
        centreEast.push(KM_PER_DEG * ((lon0 + lonH) / 2 - lonC) * cosC);
        centreNorth.push(KM_PER_DEG * ((lat0 + latH) / 2 - latC));
        exactCentreEast.push(KM_PER_DEG * ((lon0 + halfLon) / 2 - lonC) * cosC);
        exactCentreNorth.push(KM_PER_DEG * ((lat0 + halfLat) / 2 - latC));
      }
      const row = {
        library,
        dtS,
        steps,
        particles: fromExact.length,
        errorKm: percentiles(fromExact),
        shiftedErrorKm: library === "theirs" ? percentiles(fromShifted) : null,
        fromStartKm: percentiles(fromStart),
        centreKm: { east: median(centreEast), north: median(centreNorth) },
        exactCentreKm: { east: median(exactCentreEast), north: median(exactCentreNorth) },
      };
      rows.push(row);
      console.log(
        `${LABEL}: rotation ${library} dt ${dtS} s: error ${row.errorKm.median.toFixed(2)} km, centre ` +
          `${row.centreKm.east.toFixed(1)} km E ${row.centreKm.north.toFixed(1)} km N`,
      );
    }
  }
  return rows;
}

/**
 * Uniform 10 m/s east and north at 60°N: the speeds read off each library's particles on a sphere of 6,371 km
 * (east: Δλ·R·cos φ / t, north: Δφ·R / t), and what its own metric predicts. Without cos(latitude) in the
 * conversion to degrees of longitude the east speed would read 10·cos 60° = 5 m/s.
 * @param {any} page
 */
async function eastwardAccuracy(page, /** @type {string} */ serverUrl) {
  const [lon0, dLon, nLon] = EAST_NORTH.grid.lon;
  const [lat0, dLat, nLat] = EAST_NORTH.grid.lat;
  const seconds = EAST_NORTH_DT_S * EAST_NORTH_STEPS;
  const rows = [];
  for (const library of ["ours", "theirs"]) {
    const run = await page.call("runTracking", {
      library,
      manifest: `${serverUrl}/.tmp/bench-baseline-particles/eastNorth/manifest.json`,
      camera: EAST_NORTH.camera,
      size: 16,
      dtS: EAST_NORTH_DT_S,
      snapshots: [EAST_NORTH_STEPS],
    });
    const east = [];
    const north = [];
    const predictedEast = [];
    const predictedNorth = [];
    for (let i = 0; i < run.alive.length; i++) {
      const [x0, y0] = [run.start[2 * i], run.start[2 * i + 1]];
      const [x1, y1] = [run.snapshots[0][2 * i], run.snapshots[0][2 * i + 1]];
      // Starts from which a particle stays inside the data (it moves about 0.65° east and 0.33° north).
      const inside = x0 < lon0 + (nLon - 1) * dLon - 1 && y0 < lat0 + (nLat - 1) * dLat - 0.5;
      if (!inside || !run.alive[i]) continue;
      const lat = (y0 + y1) / 2;
      east.push(((x1 - x0) * RAD * R * Math.cos(lat * RAD)) / seconds);
      north.push(((y1 - y0) * RAD * R) / seconds);
      const [mx, my] = library === "ours" ? [R * RAD * Math.cos(lat * RAD), R * RAD] : theirMetresPerDegree(lat);
      predictedEast.push((EAST_NORTH.speedMps * R * RAD * Math.cos(lat * RAD)) / mx);
      predictedNorth.push((EAST_NORTH.speedMps * R * RAD) / my);
    }
    const row = {
      library,
      particles: east.length,
      eastMps: median(east),
      northMps: median(north),
      predictedEastMps: median(predictedEast),
      predictedNorthMps: median(predictedNorth),
    };
    rows.push(row);
    console.log(`${LABEL}: 60°N ${library}: east ${row.eastMps.toFixed(3)} m/s, north ${row.northMps.toFixed(3)} m/s`);
  }
  return rows;
}

/** The matched-trail row: our trail of this many points a step apart, theirs as long on screen. */
const MATCHED_TRAIL = { points: 8, intervalS: COST_DT_S };

/**
 * Frame cost per particle count, ours against theirs, measured side by side: at the shortest trail (our ribbon and
 * our heads alone against theirs reaching as far as our head) and with matched trails (our ribbon of
 * MATCHED_TRAIL's points against theirs as long on screen at the median wind speed). @param {any} page
 */
async function costs(page, /** @type {string} */ serverUrl) {
  const rows = [];
  let info = { timer: "", renderer: "", cesium: "" };
  const common = {
    manifest: `${serverUrl}/examples/data/tiles/manifest.json`,
    ...COST_SIZE,
    time: COST_TIME,
    dtS: COST_DT_S,
    camera: COST_CAMERA,
    rounds: COST_ROUNDS,
    framesPerBlock: COST_FRAMES_PER_BLOCK,
  };
  for (const size of SIZES) {
    const shortest = await page.call("runCosts", {
      ...common,
      size,
      ours: { ribbon: {}, head: { trailStyle: "head" } },
    });
    const matched = await page.call("runCosts", {
      ...common,
      size,
      ours: { ribbon: { trailLength: MATCHED_TRAIL.points, trailIntervalS: MATCHED_TRAIL.intervalS } },
      matchTrail: MATCHED_TRAIL,
    });
    info = { timer: shortest.timer, renderer: shortest.renderer, cesium: shortest.cesium };
    /** Cost of each configuration: its median frame − the median empty frame of the same call. */
    const costOf = (/** @type {any} */ r) => {
      const emptyMs = median(r.frames.empty);
      return Object.fromEntries(Object.entries(r.frames).map(([name, frames]) => [name, median(frames) - emptyMs]));
    };
    const a = costOf(shortest);
    const b = costOf(matched);
    const row = {
      particles: size * size,
      oursMs: a.ribbon,
      headsMs: a.head,
      theirsMs: a.theirs,
      ratio: a.theirs / a.ribbon,
      headsRatio: a.theirs / a.head,
      matchedOursMs: b.ribbon,
      matchedTheirsMs: b.theirs,
      matchedRatio: b.theirs / b.ribbon,
      matchedLengthPx: matched.theirLengthPx,
      emptyMs: median(shortest.frames.empty),
      lit: shortest.lit,
      matchedLit: matched.lit,
    };
    rows.push({
      ...row,
      theirsOptions: shortest.theirsOptions,
      theirsPixelSize: shortest.pixelSize,
      frames: { shortest: shortest.frames, matched: matched.frames },
    });
    console.log(
      `${LABEL}: ${row.particles} particles: ribbon ${row.oursMs.toFixed(1)} ms, heads ${row.headsMs.toFixed(1)} ms, ` +
        `theirs ${row.theirsMs.toFixed(1)} ms (theirs/ribbon ${row.ratio.toFixed(3)}, theirs/heads ` +
        `${row.headsRatio.toFixed(3)}); matched trails ${row.matchedOursMs.toFixed(1)} against ` +
        `${row.matchedTheirsMs.toFixed(1)} ms (${row.matchedRatio.toFixed(3)})`,
    );
  }
  return { ...info, rows };
}

// The notes on its source in the report are for this version.
const baseline = JSON.parse(readFileSync(path.join(ROOT, "node_modules/cesium-wind-layer/package.json"), "utf8"));
if (baseline.version !== "0.10.1")
  throw new Error(`${LABEL}: expected cesium-wind-layer 0.10.1, found ${baseline.version}`);
const started = performance.now();
await ensureSample();
await writeFlowTileSets({ rotation: FLOWS.rotation, eastNorth: EAST_NORTH }, WORK);
const server = await startTestServer();
const chromium = await launchBrowser();
let rotation, eastward, cost, browserVersion;
try {
  browserVersion = await chromium.browser.version();
  const page = await openBaselinePage(chromium.browser, server.url);
  rotation = await rotationAccuracy(page, server.url);
  eastward = await eastwardAccuracy(page, server.url);
  cost = await costs(page, server.url);
  await page.close();
} finally {
  await chromium.close();
  await server.close();
}

if (!rotation || !eastward || !cost) throw new Error(`${LABEL}: no results`);
const report = {
  date: new Date().toISOString(),
  machine: machineDescription(),
  browser: browserVersion,
  renderer: cost.renderer,
  timer: cost.timer,
  resolution: `${COST_SIZE.width}×${COST_SIZE.height}`,
  seconds: (performance.now() - started) / 1000,
  baseline: `cesium-wind-layer ${baseline.version}`,
  cesium: cost.cesium,
  cost: { rows: cost.rows },
  accuracy: { rotation, eastward },
};
mkdirSync(OUT, { recursive: true });
writeFileSync(path.join(OUT, "baseline-particles.json"), `${JSON.stringify(report, null, 1)}\n`);
writeFileSync(
  path.join(OUT, "baseline-particles.svg"),
  scatterChart({
    title: "Particles: frame cost against count, ours and cesium-wind-layer (320×240)",
    xLabel: "particles",
    yLabel: "cost per frame (frame − empty frame), ms",
    series: [
      { name: "ours, ribbon, 1 point", key: "oursMs" },
      { name: "ours, heads alone", key: "headsMs" },
      { name: "cesium-wind-layer 0.10.1", key: "theirsMs" },
      { name: `ours, ribbon, ${MATCHED_TRAIL.points} points`, key: "matchedOursMs" },
      { name: "cesium-wind-layer, as long", key: "matchedTheirsMs" },
    ].map(({ name, key }) => ({
      name,
      line: true,
      points: cost.rows.map((/** @type {any} */ r) => ({ x: r.particles, y: r[key] })),
    })),
    logX: true,
    logY: true,
  }),
);

// Fixed decimals, without a minus sign on a zero.
const f = (/** @type {number} */ x, digits = 1) => x.toFixed(digits).replace(/^-(0\.?0*)$/, "$1");
const first = cost.rows[0];
const largest = cost.rows[cost.rows.length - 1];
const ratios = cost.rows.map((/** @type {any} */ r) => r.ratio);
const headsRatios = cost.rows.map((/** @type {any} */ r) => r.headsRatio);
const matchedRatios = cost.rows.map((/** @type {any} */ r) => r.matchedRatio);
const at = (/** @type {string} */ library, /** @type {number} */ dtS) => {
  const row = rotation.find((r) => r.library === library && r.dtS === dtS);
  if (!row) throw new Error(`${LABEL}: no rotation row for ${library} at ${dtS} s`);
  return row;
};
const [oursEast, theirsEast] = eastward;
// Pixels of a clip-space length at the particles' distance (theirs: widths and lengths are clip-space units).
const clipPx = (/** @type {number} */ clip) =>
  ((clip * first.theirsPixelSize) / (COST_CAMERA.height - first.theirsOptions.particleHeight)) * (COST_SIZE.height / 2);
const lines = [
  "# Baseline: cesium-wind-layer against WindParticlePrimitive",
  "",
  `Measured by \`npm run bench:baseline-particles\` on ${report.date.slice(0, 10)} in ${f(report.seconds, 0)} s: ` +
    `${report.machine}; ${report.browser}, renderer ${report.renderer}; timer: ${report.timer}. ` +
    `Both libraries ran in one page on one Cesium (${report.cesium}, its ES module: ` +
    "`test/bench/baseline-particles/page.html`).",
  "",
  "## Set-up",
  "",
  `Canvas ${report.resolution}; no globe, sky, atmosphere, sun, moon, fog or FXAA, black background ` +
    "(`bareViewer`) for both, so what is timed is what each library's particles add. Camera straight down from " +
    "3,500 km over 114.5°E, 19°N. Data: the sample typhoon (Hato, 2017), its lowest level (1000 hPa); the clock " +
    `starts at ${COST_TIME} for each count and advances ${COST_DT_S} s a frame.`,
  "",
  "| | ours: WindParticlePrimitive | theirs: cesium-wind-layer 0.10.1 |",
  "| --- | --- | --- |",
  "| particles | `particleCount` n | `particlesTextureSize` √n |",
  "| wind | the tile set through `TyphoonField`, `levels: [0]`; blends the time steps around the clock time, as it " +
    "always does | u and v of level 0 at 12:00Z from `field.loadVolume`: 101×81, rows south to north (`flipY` " +
    "false), bounds on the outermost grid points (105–130°E, 10–30°N); one time |",
  `| step | \`clockDriven\`: the clock's ${COST_DT_S} s a frame; \`integrator: "rk4"\`, the library's default (theirs takes a midpoint step; the tracking runs below use our rk2, the same scheme) | ` +
    `\`speedFactor\` ${f(first.theirsOptions.speedFactor, 4)} = 2 · ${COST_DT_S} / (pixelSize + 50), its ` +
    `pixelSize being ${first.theirsPixelSize} here, and its frameRateAdjustment held at 1: ${COST_DT_S} s a frame |`,
  "| drawing | `trailLength: 1` (the fewest points: the head and one segment; theirs draws one quad per particle), " +
    "`widthPx: 1.5`, `headLengthPx: 3`, colours and opacity: defaults | `lineWidth` " +
    `{${f(first.theirsOptions.lineWidth.min, 2)}, ${f(first.theirsOptions.lineWidth.max, 2)}}, \`lineLength\` ` +
    `{${f(first.theirsOptions.lineLength.min, 1)}, ${f(first.theirsOptions.lineLength.max, 1)}}: a quad 1.5 px ` +
    "wide at its bright end (0.75 px at the other) reaching about 3 px past the particle, like our head; our ramp's " +
    "six colours, evenly spaced over 0–60 m/s; `displayRange` −1–1000 m/s so that every particle draws; drop " +
    "rates: defaults |",
  `| height | level 0's height × \`heightExaggeration\` 30 = ${f(first.theirsOptions.particleHeight, 0)} m | \`particleHeight\` the same |`,
  "",
  "Its line width and length are clip-space units (its segment vertex shader adds pixelSize · lineWidth² and " +
    "pixelSize · lineLength to clip coordinates, before the perspective divide), so on screen they shrink with " +
    "distance; the values above give the pixels stated at this camera. Its defaults, {1, 2} and {20, 100}, draw " +
    `lines ${f(clipPx(2 * 0.5 * 2), 2)}–${f(clipPx(2 * 2 * 2), 2)} px wide and ${f(clipPx(20), 1)}–` +
    `${f(clipPx(100), 1)} px long here.`,
  "",
  `Per count and run, ${COST_ROUNDS} rounds of blocks (each configuration alone, then neither) in turn, the order rotating each ` +
    `round; a block is one settling frame and ${COST_FRAMES_PER_BLOCK} timed frames. Cost = median of the ` +
    `${COST_ROUNDS * COST_FRAMES_PER_BLOCK} frames with the particles − median of the ` +
    `${COST_ROUNDS * COST_FRAMES_PER_BLOCK} empty frames of the same run. All are built and warmed up together ` +
    "once per run (five frames and three steps of ours at least) and destroyed after it.",
  "",
  "## Cost",
  "",
  "![cost against count](baseline-particles.svg)",
  "",
  "At the shortest trail: our ribbon of 1 stored point (a strip of 5 vertices a particle: the head's tip and " +
    'two sides at each of 2 points) and our heads alone (`trailStyle: "head"`, a point sprite a particle), ' +
    "against theirs reaching as far as our head.",
  "",
  "| particles | ribbon ms | heads ms | theirs ms | theirs / ribbon | theirs / heads | empty frame ms | canvas drawn: ribbon | heads | theirs |",
  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
  ...cost.rows.map(
    (/** @type {any} */ r) =>
      `| ${r.particles} | ${f(r.oursMs)} | ${f(r.headsMs)} | ${f(r.theirsMs)} | ${f(r.ratio, 3)} | ` +
      `${f(r.headsRatio, 3)} | ${f(r.emptyMs)} | ${f(100 * r.lit.ribbon, 0)} % | ${f(100 * r.lit.head, 0)} % | ` +
      `${f(100 * r.lit.theirs, 0)} % |`,
  ),
  "",
  `With matched trails: our ribbon of ${MATCHED_TRAIL.points} points ${MATCHED_TRAIL.intervalS} s apart ` +
    `(\`trailLength: ${MATCHED_TRAIL.points}\`, \`trailIntervalS: ${MATCHED_TRAIL.intervalS}\`: one point a frame) ` +
    "against theirs with a `lineLength` as long on screen as our head and trail at the median wind speed of the " +
    `level (${f(first.matchedLengthPx, 1)} px here). Measured in a run of its own, interleaved as above.`,
  "",
  "| particles | ribbon ms | theirs ms | theirs / ribbon | canvas drawn: ribbon | theirs |",
  "| --- | --- | --- | --- | --- | --- |",
  ...cost.rows.map(
    (/** @type {any} */ r) =>
      `| ${r.particles} | ${f(r.matchedOursMs)} | ${f(r.matchedTheirsMs)} | ${f(r.matchedRatio, 3)} | ` +
      `${f(100 * r.matchedLit.ribbon, 0)} % | ${f(100 * r.matchedLit.theirs, 0)} % |`,
  ),
  "",
  "Canvas drawn: the share of pixels that are not black after a block, to check that both draw comparably (theirs " +
    "fades to transparent at the back of each quad).",
  "",
  "## Accuracy",
  "",
  "### How each one steps, from the source",
  "",
  "- **cesium-wind-layer** (`node_modules/cesium-wind-layer/dist/index.mjs`, shaders `calculateSpeed`, " +
    "`updatePosition`, `postProcessingPosition`): a midpoint (RK2) step in degrees. With S = (pixelSize + 50) · " +
    "speedFactor, the midpoint is p + 0.25 · S · wind(p) / L(p) and the displacement 0.5 · S · wind(midpoint) · " +
    "frameRateAdjustment metres, turned into degrees with L at p, the start of the step. L is metres per degree on " +
    "the WGS84 ellipsoid (`lengthOfLonLat`, cos(latitude) included for longitude). A frame thus advances " +
    "0.5 · S · frameRateAdjustment seconds. pixelSize is 1000 × the smaller visible share of the data's longitude " +
    "and latitude spans (at most 1000, updated when the camera moves and all four canvas corners hit the " +
    "ellipsoid), so the step follows the zoom; frameRateAdjustment is 60 / FPS, updated each second only while " +
    "FPS > 20. The step does not follow `viewer.clock`, and the wind has no time axis (`updateWindData` replaces " +
    "it). The midpoint is placed for the step before frameRateAdjustment scales it, so away from 60 FPS it is not " +
    "the midpoint of the step taken.",
  "- **Its sampling**: its own bilinear interpolation over four `texture()` reads at grid corners, but the u and v " +
    "textures filter linearly and are read at index / size, without the half-texel offset, so each corner read is " +
    "the mean of two neighbouring grid values in each direction: the field comes out shifted half a cell east and " +
    "north (0.125° here: 13.1 km east, 13.9 km north at 20°N) and smoothed.",
  "- **Its life cycle**: a particle is moved to a random place, uniform in degrees over the data's bounds, when it " +
    "leaves them, or with chance dropRate + dropRateBump · (its normalised speed) per frame: faster particles are " +
    "dropped more (its README says slower ones; its code default for dropRateBump is 0.01, the README's 0.001), " +
    "and the chance per simulated hour changes with the step. Its random numbers take a `Math.random()` seed " +
    "each frame.",
  "- **Ours** (`lib/particles/simulationClock.ts`, `glsl/particles/rk2.chunk.glsl`, `wind.chunk.glsl`): a step is " +
    "the clock's delta (speedFactor × wall-clock seconds while the clock stands), clamped to maximumStepS, whatever " +
    "the zoom or frame rate; rk2 is the midpoint rule with the wind at t + dt/2 and the metric at the midpoint; the " +
    "metric is a sphere of 6,371 km with cos(latitude); the wind is blended between time steps and read with the " +
    "grid points on texel centres. Drops and lifetimes count simulated seconds.",
  "",
  "### Measured: solid-body rotation",
  "",
  "The rotation flow of the tracking tests (`test/support/flows.js`: one turn in 48 hours about 120°E, " +
    "20°N) as one 16-bit tile set for both (theirs gets its level 0 through `loadVolume`); 256 particles, those 1° " +
    "to 6° from the centre kept; no drops; positions read back from the GPU (theirs from its internal " +
    "`postProcessingPosition` texture). The flow is made for a spherical metric, so the exact answer for theirs is " +
    "its own equations integrated in float64 (RK4, 60 s steps): on its ellipsoid the orbits are slightly elliptic " +
    "with a slightly different period. The next column models its sampling too (the wind shifted half a cell) and " +
    "leaves the error of its step alone. Centre: the median of (start + position after half a turn) / 2, where " +
    "each library has the flow's centre; for theirs its own equations without the shift put it at " +
    `${f(at("theirs", ROTATION_STEPS_S[0]).exactCentreKm.east)} km east, ` +
    `${f(at("theirs", ROTATION_STEPS_S[0]).exactCentreKm.north)} km north.`,
  "",
  "| library | step s | steps | particles | error after one turn, median km | 95th pct km | with the half-cell shift modelled, median km | distance from start km | centre east km | centre north km |",
  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
  ...rotation.map(
    (r) =>
      `| ${r.library} | ${r.dtS} | ${r.steps} | ${r.particles} | ${f(r.errorKm.median, 2)} | ${f(r.errorKm.p95, 2)} | ` +
      `${r.shiftedErrorKm ? f(r.shiftedErrorKm.median, 2) : "—"} | ${f(r.fromStartKm.median, 2)} | ` +
      `${f(r.centreKm.east)} | ${f(r.centreKm.north)} |`,
  ),
  "",
  "### Measured: eastward speed at 60°N",
  "",
  `A uniform wind of 10 m/s east and 10 m/s north over 0–20°E, 55–65°N, ${EAST_NORTH_STEPS} steps of ` +
    `${EAST_NORTH_DT_S} s; the speeds are read off the particles' displacements on the 6,371 km sphere. Without ` +
    "cos(latitude) the east speed would read 5 m/s. Its metric's prediction takes L at the middle of the track; " +
    "it takes L at the start of each step, 0.03° of latitude south of the step's middle, where cos(latitude) is " +
    "0.08 % larger (tan 60° × 0.0005 rad), which is the rest of the difference.",
  "",
  "| library | particles | east m/s | its metric predicts | north m/s | its metric predicts |",
  "| --- | --- | --- | --- | --- | --- |",
  ...eastward.map(
    (r) =>
      `| ${r.library} | ${r.particles} | ${f(r.eastMps, 3)} | ${f(r.predictedEastMps, 3)} | ${f(r.northMps, 3)} | ` +
      `${f(r.predictedNorthMps, 3)} |`,
  ),
  "",
  "## Reading",
  "",
  `On this software renderer cesium-wind-layer's particles cost ${f(Math.min(...ratios), 2)}–` +
    `${f(Math.max(...ratios), 2)} of our ribbons per frame at the shortest trail, at the same count, camera, step ` +
    `and on-screen size (${f(largest.theirsMs, 0)} against ${f(largest.oursMs, 0)} ms at ${largest.particles} ` +
    `particles), and ${f(Math.min(...matchedRatios), 2)}–${f(Math.max(...matchedRatios), 2)} with matched trails; ` +
    `our heads alone cost 1/${f(Math.min(...headsRatios), 1)}–1/${f(Math.max(...headsRatios), 1)} of theirs ` +
    "(a ratio below 1 means theirs is faster). It draws less per particle at the shortest trail: one quad (4 vertices, 6 indices) against our strip " +
    "of 5 vertices (head, and a trail that fades with age), which ours draws through the fusion framebuffer. " +
    "It is no more accurate: after one turn at 1800 s its particles are " +
    `${f(at("theirs", 1800).errorKm.median, 2)} km off against our ${f(at("ours", 1800).errorKm.median, 2)} km, ` +
    `${f(at("theirs", 1800).shiftedErrorKm?.median ?? NaN, 2)} km once its half-cell shift is modelled, so its ` +
    "midpoint step itself is about as good as ours; but its field sits half a grid cell north-east of the data (the " +
    `rotation centre ${f(at("theirs", 1800).centreKm.east)} km east and ${f(at("theirs", 1800).centreKm.north)} km ` +
    `north; ours ${f(at("ours", 1800).centreKm.east)} and ${f(at("ours", 1800).centreKm.north)}), and its step ` +
    "follows the zoom and the frame rate, not the clock, through a wind without time. Both convert to degrees with " +
    `cos(latitude): at 60°N its particles move east at ${f(theirsEast.eastMps, 2)} m/s for 10 (its ellipsoid ` +
    `predicts ${f(theirsEast.predictedEastMps, 2)}), ours at ${f(oursEast.eastMps, 2)}.`,
  "",
];
await writeMarkdown(path.join(OUT, "baseline-particles.md"), lines);
console.log(`${LABEL}: wrote docs/bench/baseline-particles.json, .md and .svg in ${f(report.seconds, 0)} s`);
