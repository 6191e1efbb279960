// @ts-check
// npm run bench:temporal: the error of linear blending in time (paper Eq. 13, what TyphoonField does) for 1-, 3-
// and 6-hourly inputs, against the true field: the synthetic Hato evaluated at the in-between times themselves.
// Wind speed at 1000 hPa on a 0.25° grid over 105–130° E, 10–35° N, at a quarter, half and three quarters of each
// step, over the 24 hours before landfall; the error over the whole grid and within 150 km of the true eye.
// Writes docs/bench/temporal.json, temporal.svg and temporal.md.
import { writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { evaluateStorm, hatoStormAt } from "../../data-tools/synth/hato.js";
import { scatterChart } from "./chart.js";
import { writeMarkdown } from "./markdown.js";

const OUT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../docs/bench");
const HOUR = 3600_000;
const START = Date.UTC(2017, 7, 22, 6);
const SPAN_H = 24;
const NX = 101;
const NY = 101;
const lonOf = (/** @type {number} */ i) => 105 + 0.25 * i;
const latOf = (/** @type {number} */ j) => 10 + 0.25 * j;

/** Wind speed at 1000 hPa over the grid at one time. */
function speedField(/** @type {number} */ timeMs) {
  const storm = hatoStormAt(timeMs);
  const out = new Float64Array(NX * NY);
  for (let j = 0; j < NY; j++) {
    for (let i = 0; i < NX; i++) out[i + NX * j] = evaluateStorm(storm, lonOf(i), latOf(j), 1000).speedMps;
  }
  return out;
}

/** Great-circle distance in km. */
function distanceKm(/** @type {number[]} */ a, /** @type {number[]} */ b) {
  const r = Math.PI / 180;
  const h =
    Math.sin(((b[1] - a[1]) * r) / 2) ** 2 +
    Math.cos(a[1] * r) * Math.cos(b[1] * r) * Math.sin(((b[0] - a[0]) * r) / 2) ** 2;
  return 2 * 6371 * Math.asin(Math.sqrt(h));
}

const rows = [];
for (const gapH of [1, 3, 6]) {
  let sumAll = 0;
  let countAll = 0;
  let sumEye = 0;
  let countEye = 0;
  let worst = 0;
  for (let k = 0; k < SPAN_H / gapH; k++) {
    const t0 = START + k * gapH * HOUR;
    const a = speedField(t0);
    const b = speedField(t0 + gapH * HOUR);
    for (const f of [0.25, 0.5, 0.75]) {
      const t = t0 + f * gapH * HOUR;
      const truth = speedField(t);
      const eye = hatoStormAt(t);
      for (let j = 0; j < NY; j++) {
        for (let i = 0; i < NX; i++) {
          const n = i + NX * j;
          const error = (1 - f) * a[n] + f * b[n] - truth[n];
          sumAll += error * error;
          countAll++;
          worst = Math.max(worst, Math.abs(error));
          if (distanceKm([lonOf(i), latOf(j)], [eye.longitudeDeg, eye.latitudeDeg]) < 150) {
            sumEye += error * error;
            countEye++;
          }
        }
      }
    }
  }
  rows.push({
    gapH,
    rmseMps: Math.sqrt(sumAll / countAll),
    eyeRmseMps: Math.sqrt(sumEye / countEye),
    worstMps: worst,
  });
}
const report = {
  date: new Date().toISOString(),
  field: "wind speed at 1000 hPa, 0.25°, 105–130° E × 10–35° N, 2017-08-22T06Z to 2017-08-23T06Z",
  rows,
};
writeFileSync(path.join(OUT, "temporal.json"), `${JSON.stringify(report, null, 1)}\n`);
writeFileSync(
  path.join(OUT, "temporal.svg"),
  scatterChart({
    title: "Linear blending in time: error of the blended wind speed against the true field",
    xLabel: "time between input steps, hours",
    yLabel: "RMSE of wind speed, m/s",
    series: [
      { name: "whole grid", line: true, points: rows.map((r) => ({ x: r.gapH, y: r.rmseMps })) },
      { name: "within 150 km of the eye", line: true, points: rows.map((r) => ({ x: r.gapH, y: r.eyeRmseMps })) },
    ],
    logY: true,
  }),
);
await writeMarkdown(path.join(OUT, "temporal.md"), [
  "# Temporal interpolation: linear blending against the true field",
  "",
  `Measured by \`npm run bench:temporal\` on ${report.date.slice(0, 10)}: ${report.field}; blended at a quarter, half`,
  "and three quarters of each step, as TyphoonField blends the two steps around the clock (paper Eq. 13).",
  "",
  "![temporal](temporal.svg)",
  "",
  "| input every | RMSE, whole grid | RMSE within 150 km of the eye | worst error |",
  "| --- | --- | --- | --- |",
  ...rows.map(
    (r) =>
      `| ${r.gapH} h | ${r.rmseMps.toFixed(2)} m/s | ${r.eyeRmseMps.toFixed(2)} m/s | ${r.worstMps.toFixed(1)} m/s |`,
  ),
  "",
  "A motion-compensated blend (each step shifted along the storm track before blending) would remove most of the",
  "error near the eye; it is not implemented.",
]);
console.log(`bench:temporal: ${JSON.stringify(rows)}`);
