// @ts-check
// npm run bench:temporal: the error of blending in time for 1-, 3- and 6-hourly inputs, against the true field (the
// synthetic Hato evaluated at the in-between times themselves), for two methods:
// - linear: value = (1 − f)·A(p) + f·B(p), paper Eq. 13, what TyphoonField does;
// - motion-compensated: each step shifted along the storm track so that its eye lies where the eye is at the
//   in-between time, then blended: (1 − f)·A(p − f·Δ) + f·B(p + (1 − f)·Δ), Δ the eye's move from A to B (bilinear
//   reads off the grid). Its track either the synthetic storm's own (the best case) or one found in the gridded
//   field itself (what a tool could do with ERA5: the weakest wind inside the ring of strongest wind).
// Wind speed at 1000 hPa on a 0.25° grid over 105–130° E, 10–35° N, at a quarter, half and three quarters of each
// step, over the 24 hours before landfall; error over the whole grid and within 150 km of the true eye; cost as CPU
// time per blended grid. Writes docs/bench/temporal.json, temporal.svg, temporal-ghost.png and temporal.md.
import { writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { evaluateStorm, hatoStormAt } from "../../../data-tools/synth/hato.js";
import { scatterChart } from "../shared/chart.js";
import { median } from "../shared/frame-timer.js";
import { pictureGrid } from "../shared/picture-grid.js";
import { writeMarkdown } from "../shared/markdown.js";
import { distanceKm } from "../shared/great-circle.js";

const OUT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../../docs/bench");
const HOUR = 3600_000;
const START = Date.UTC(2017, 7, 22, 6);
const SPAN_H = 24;
const NX = 101;
const NY = 101;
const STEP_DEG = 0.25;
// The ring of strongest wind: within EYE_SEARCH_KM of the peak (about five radii of maximum wind; Hato's is 27 km),
// above RING_FRACTION of it.
const EYE_SEARCH_KM = 150;
const RING_FRACTION = 0.7;
const lonOf = (/** @type {number} */ i) => 105 + STEP_DEG * i;
const latOf = (/** @type {number} */ j) => 10 + STEP_DEG * j;

/** Wind speed at 1000 hPa over the grid at one time. */
function speedField(/** @type {number} */ timeMs) {
  const storm = hatoStormAt(timeMs);
  const out = new Float64Array(NX * NY);
  for (let j = 0; j < NY; j++) {
    for (let i = 0; i < NX; i++) out[i + NX * j] = evaluateStorm(storm, lonOf(i), latOf(j), 1000).speedMps;
  }
  return out;
}

/** Bilinear read of a grid field at fractional grid coordinates, clamped at the edges (as a texture is). */
function bilinear(/** @type {Float64Array} */ field, /** @type {number} */ x, /** @type {number} */ y) {
  const cx = Math.min(NX - 1, Math.max(0, x));
  const cy = Math.min(NY - 1, Math.max(0, y));
  const i = Math.min(NX - 2, Math.floor(cx));
  const j = Math.min(NY - 2, Math.floor(cy));
  const fx = cx - i;
  const fy = cy - j;
  const n = i + NX * j;
  const bottom = field[n] + (field[n + 1] - field[n]) * fx;
  const top = field[n + NX] + (field[n + NX + 1] - field[n + NX]) * fx;
  return bottom + (top - bottom) * fy;
}

/**
 * The storm's centre in a gridded speed field, in grid coordinates: the centroid of the ring of strongest wind
 * (weights: how far each point within EYE_SEARCH_KM of the peak exceeds RING_FRACTION of it). The eye itself is
 * no use on this grid: it is about one cell wide, so its weakest grid point jumps between cells and the calm
 * outside the storm is often weaker. The ring's centroid leans to the storm's stronger side, the same way at every
 * step, so the move between steps (all the blend needs) keeps little of that bias.
 */
function findCentre(/** @type {Float64Array} */ field) {
  let peak = 0;
  for (let n = 1; n < field.length; n++) if (field[n] > field[peak]) peak = n;
  const reach = Math.ceil(EYE_SEARCH_KM / (111.2 * STEP_DEG));
  const [pi, pj] = [peak % NX, Math.floor(peak / NX)];
  const floor = RING_FRACTION * field[peak];
  let sum = 0;
  let x = 0;
  let y = 0;
  for (let j = Math.max(0, pj - reach); j <= Math.min(NY - 1, pj + reach); j++) {
    for (let i = Math.max(0, pi - reach); i <= Math.min(NX - 1, pi + reach); i++) {
      const w = Math.max(0, field[i + NX * j] - floor);
      sum += w;
      x += w * i;
      y += w * j;
    }
  }
  return [x / sum, y / sum];
}

/**
 * The naive eye: the weakest grid point within EYE_SEARCH_KM / 2 of the strongest. Kept to show how the blend
 * fails with a track that jumps.
 */
function findWeakest(/** @type {Float64Array} */ field) {
  let peak = 0;
  for (let n = 1; n < field.length; n++) if (field[n] > field[peak]) peak = n;
  const reach = Math.ceil(EYE_SEARCH_KM / 2 / (111.2 * STEP_DEG));
  const [pi, pj] = [peak % NX, Math.floor(peak / NX)];
  let eye = peak;
  for (let j = Math.max(0, pj - reach); j <= Math.min(NY - 1, pj + reach); j++) {
    for (let i = Math.max(0, pi - reach); i <= Math.min(NX - 1, pi + reach); i++) {
      if (field[i + NX * j] < field[eye]) eye = i + NX * j;
    }
  }
  return [eye % NX, Math.floor(eye / NX)];
}

/** The synthetic storm's own eye at `timeMs`, in grid coordinates. */
function trueEye(/** @type {number} */ timeMs) {
  const storm = hatoStormAt(timeMs);
  return [(storm.longitudeDeg - lonOf(0)) / STEP_DEG, (storm.latitudeDeg - latOf(0)) / STEP_DEG];
}

/** @typedef {(a: Float64Array, b: Float64Array, f: number, move: number[], out: Float64Array) => void} Blend */
/** @type {Record<string, Blend>} */
const BLENDS = {
  linear: (a, b, f, _move, out) => {
    for (let n = 0; n < out.length; n++) out[n] = (1 - f) * a[n] + f * b[n];
  },
  "motion-compensated": (a, b, f, [dx, dy], out) => {
    for (let j = 0; j < NY; j++) {
      for (let i = 0; i < NX; i++) {
        out[i + NX * j] =
          (1 - f) * bilinear(a, i - f * dx, j - f * dy) + f * bilinear(b, i + (1 - f) * dx, j + (1 - f) * dy);
      }
    }
  },
};
const METHODS = [
  { name: "linear", blend: "linear", track: "none" },
  { name: "motion-compensated, true track", blend: "motion-compensated", track: "true" },
  { name: "motion-compensated, track found in the grid", blend: "motion-compensated", track: "found" },
  { name: "motion-compensated, naive track (weakest point)", blend: "motion-compensated", track: "weakest" },
];

/** @type {{ gapH: number, method: string, rmseMps: number, eyeRmseMps: number, worstMps: number, msPerGrid: number, worstEyeFoundOffKm?: number }[]} */
const rows = [];
for (const gapH of [1, 3, 6]) {
  /** @type {Record<string, { sumAll: number, countAll: number, sumEye: number, countEye: number, worst: number, ms: number[] }>} */
  const sums = Object.fromEntries(
    METHODS.map((m) => [m.name, { sumAll: 0, countAll: 0, sumEye: 0, countEye: 0, worst: 0, ms: [] }]),
  );
  let trackErrorKm = 0;
  const blended = new Float64Array(NX * NY);
  for (let k = 0; k < SPAN_H / gapH; k++) {
    const t0 = START + k * gapH * HOUR;
    const t1 = t0 + gapH * HOUR;
    const a = speedField(t0);
    const b = speedField(t1);
    const tracks = {
      none: [0, 0],
      true: [trueEye(t1)[0] - trueEye(t0)[0], trueEye(t1)[1] - trueEye(t0)[1]],
      found: [findCentre(b)[0] - findCentre(a)[0], findCentre(b)[1] - findCentre(a)[1]],
      weakest: [findWeakest(b)[0] - findWeakest(a)[0], findWeakest(b)[1] - findWeakest(a)[1]],
    };
    const found = findCentre(a);
    trackErrorKm = Math.max(
      trackErrorKm,
      distanceKm([lonOf(found[0]), latOf(found[1])], [lonOf(trueEye(t0)[0]), latOf(trueEye(t0)[1])]),
    );
    for (const f of [0.25, 0.5, 0.75]) {
      const t = t0 + f * gapH * HOUR;
      const truth = speedField(t);
      const eye = hatoStormAt(t);
      for (const method of METHODS) {
        const s = sums[method.name];
        const started = performance.now();
        BLENDS[method.blend](
          a,
          b,
          f,
          tracks[/** @type {"none" | "true" | "found" | "weakest"} */ (method.track)],
          blended,
        );
        s.ms.push(performance.now() - started);
        for (let j = 0; j < NY; j++) {
          for (let i = 0; i < NX; i++) {
            const n = i + NX * j;
            const error = blended[n] - truth[n];
            s.sumAll += error * error;
            s.countAll++;
            s.worst = Math.max(s.worst, Math.abs(error));
            if (distanceKm([lonOf(i), latOf(j)], [eye.longitudeDeg, eye.latitudeDeg]) < 150) {
              s.sumEye += error * error;
              s.countEye++;
            }
          }
        }
      }
    }
  }
  for (const method of METHODS) {
    const s = sums[method.name];
    rows.push({
      gapH,
      method: method.name,
      rmseMps: Math.sqrt(s.sumAll / s.countAll),
      eyeRmseMps: Math.sqrt(s.sumEye / s.countEye),
      worstMps: s.worst,
      msPerGrid: median(s.ms),
      ...(method.track === "found" ? { worstEyeFoundOffKm: trackErrorKm } : {}),
    });
  }
}
/**
 * The ghost, pictured: wind speed ±2° around the true eye halfway between two steps 6 hours apart, at 0.05° (the
 * gridded steps read bilinearly), each panel scaled ×3: the truth, the linear blend, the motion-compensated blend
 * with the track found in the grid. Blue 0 through green and yellow to red 50 m/s.
 */
function ghostPicture() {
  const t0 = START;
  const t1 = t0 + 6 * HOUR;
  const t = t0 + 3 * HOUR;
  const a = speedField(t0);
  const b = speedField(t1);
  const [ca, cb] = [findCentre(a), findCentre(b)];
  const [dx, dy] = [cb[0] - ca[0], cb[1] - ca[1]];
  const storm = hatoStormAt(t);
  const n = 81;
  const scale = 3;
  const panels = [
    (/** @type {number} */ lon, /** @type {number} */ lat) => evaluateStorm(storm, lon, lat, 1000).speedMps,
    (/** @type {number} */ gx, /** @type {number} */ gy) => 0.5 * bilinear(a, gx, gy) + 0.5 * bilinear(b, gx, gy),
    (/** @type {number} */ gx, /** @type {number} */ gy) =>
      0.5 * bilinear(a, gx - 0.5 * dx, gy - 0.5 * dy) + 0.5 * bilinear(b, gx + 0.5 * dx, gy + 0.5 * dy),
  ];
  const ramp = [
    [0, 0, 255],
    [0, 190, 255],
    [0, 255, 0],
    [255, 255, 0],
    [255, 0, 0],
  ];
  const size = n * scale;
  const pictures = panels.map((panel, k) => {
    const rgba = new Uint8Array(size * size * 4);
    for (let py = 0; py < n; py++) {
      for (let px = 0; px < n; px++) {
        const lon = storm.longitudeDeg + (px - (n - 1) / 2) * 0.05;
        const lat = storm.latitudeDeg + ((n - 1) / 2 - py) * 0.05;
        const value = k === 0 ? panel(lon, lat) : panel((lon - lonOf(0)) / STEP_DEG, (lat - latOf(0)) / STEP_DEG);
        const x = Math.min(0.9999, Math.max(0, value / 50)) * (ramp.length - 1);
        const i = Math.floor(x);
        const colour = ramp[i].map((c, ch) => c + (ramp[i + 1][ch] - c) * (x - i));
        for (let sy = 0; sy < scale; sy++) {
          for (let sx = 0; sx < scale; sx++) {
            rgba.set(colour, 4 * (px * scale + sx + size * (py * scale + sy)));
          }
        }
      }
    }
    return rgba;
  });
  writeFileSync(path.join(OUT, "temporal-ghost.png"), pictureGrid([pictures], size, size, 2));
}
ghostPicture();

const report = {
  date: new Date().toISOString(),
  field: "wind speed at 1000 hPa, 0.25°, 105–130° E × 10–35° N, 2017-08-22T06Z to 2017-08-23T06Z",
  cost: `CPU time to blend one ${NX}×${NY} grid in Node ${process.version}, median`,
  rows,
};
writeFileSync(path.join(OUT, "temporal.json"), `${JSON.stringify(report, null, 1)}\n`);
writeFileSync(
  path.join(OUT, "temporal.svg"),
  scatterChart({
    title: "Blending in time: error of the blended wind speed against the true field",
    xLabel: "time between input steps, hours",
    yLabel: "RMSE of wind speed, m/s",
    series: METHODS.flatMap((m) => [
      {
        name: `${m.name}, within 150 km of the eye`,
        line: true,
        points: rows.filter((r) => r.method === m.name).map((r) => ({ x: r.gapH, y: r.eyeRmseMps })),
      },
      {
        name: `${m.name}, whole grid`,
        line: true,
        points: rows.filter((r) => r.method === m.name).map((r) => ({ x: r.gapH, y: r.rmseMps })),
      },
    ]),
    logY: true,
  }),
);
await writeMarkdown(path.join(OUT, "temporal.md"), [
  "# Temporal interpolation: linear and motion-compensated blending against the true field",
  "",
  `Measured by \`npm run bench:temporal\` on ${report.date.slice(0, 10)}: ${report.field}; blended at a quarter, ` +
    "half and three quarters of each step. Linear is what TyphoonField does (paper Eq. 13); motion-compensated " +
    "shifts each step along the storm track before blending, with the synthetic storm's own track, with one " +
    `found in the grid (the centroid of the winds above ${100 * RING_FRACTION} % of the strongest, within ` +
    `${EYE_SEARCH_KM} km of it) or with a naive one (the weakest grid point within ${EYE_SEARCH_KM / 2} km of the ` +
    `strongest, which jumps between cells). Cost: ${report.cost}.`,
  "",
  "![temporal](temporal.svg)",
  "",
  "Halfway between two steps 6 hours apart (2017-08-22T09Z), ±2° around the true eye, left to right: the truth, " +
    "the linear blend (two half-eyes: the ghost), the motion-compensated blend with the track found in the grid. " +
    "Blue 0 m/s through green and yellow to red 50 m/s.",
  "",
  "![ghost](temporal-ghost.png)",
  "",
  "| input every | method | RMSE, whole grid | RMSE within 150 km of the eye | worst error | cost per grid |",
  "| --- | --- | --- | --- | --- | --- |",
  ...rows.map(
    (r) =>
      `| ${r.gapH} h | ${r.method} | ${r.rmseMps.toFixed(2)} m/s | ${r.eyeRmseMps.toFixed(2)} m/s | ` +
      `${r.worstMps.toFixed(1)} m/s | ${r.msPerGrid.toFixed(2)} ms |`,
  ),
  "",
  `The centre found in the grid is at most ${rows.find((r) => r.worstEyeFoundOffKm !== undefined)?.worstEyeFoundOffKm?.toFixed(1)} ` +
    "km from the true eye (over the 1-hourly steps).",
]);
console.log(`bench:temporal: ${JSON.stringify(rows.map((r) => [r.gapH, r.method, r.eyeRmseMps.toFixed(2)]))}`);
