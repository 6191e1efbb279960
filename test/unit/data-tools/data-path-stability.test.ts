// Where the data path fails (issue 8's stability studies), against the synthetic Hato, which can be evaluated at
// any place and time: linear blending in time of a storm that moves further in one time step than its eye is wide
// (the ghosted eye), and 8-bit quantization of weak winds (their direction).
import { evaluateHato, hatoStormAt } from "../../../data-tools/synth/hato.js";
import { decodeCodes, encodeCodes, quantizationFor } from "../../../data-tools/tiles/quantize.js";

const HOUR = 3600_000;
const LANDFALL_EVE = Date.UTC(2017, 7, 23, 0); // 46 m/s, moving west-north-west at 8 m/s

/** Wind speed at 1000 hPa at the true eye halfway between two steps `gapH` hours apart, blended linearly. */
function blendedEyeSpeed(gapH: number): { blended: number; truth: number } {
  const t0 = LANDFALL_EVE - (gapH / 2) * HOUR;
  const t1 = LANDFALL_EVE + (gapH / 2) * HOUR;
  const eye = hatoStormAt(LANDFALL_EVE);
  const at = (timeMs: number) =>
    evaluateHato({ longitudeDeg: eye.longitudeDeg, latitudeDeg: eye.latitudeDeg, pressureHpa: 1000, timeMs });
  // The volume draws the speed tiles, blended as scalars (the vectors of opposite sides of the eye would cancel).
  return { blended: (at(t0).speedMps + at(t1).speedMps) / 2, truth: at(LANDFALL_EVE).speedMps };
}

test("linear blending in time fills a moving eye with eyewall wind unless the steps are minutes apart", () => {
  const rows = [0.25, 1, 3, 6].map((gapH) => ({ gapH, ...blendedEyeSpeed(gapH) }));
  console.log(
    `speed at the true eye halfway between steps: ${rows
      .map((r) => `${r.gapH} h: ${r.blended.toFixed(1)} m/s`)
      .join(", ")} (truth ${rows[0].truth.toFixed(1)} m/s)`,
  );
  // The eye moves 29 km an hour and its radius of maximum wind is 27 km: 15 minutes apart the blend keeps the calm
  // eye; an hour apart each step's eyewall already lies over the true eye, and the blend shows two half-eyes.
  expect(Math.abs(rows[0].blended - rows[0].truth)).toBeLessThan(5);
  for (const row of rows.slice(1)) expect(row.blended - row.truth).toBeGreaterThan(15);
});

test("8-bit tiles turn the direction of weak winds; 16-bit tiles keep it", () => {
  // A u/v slab of a strong storm (±50 m/s) that also holds weak winds of 0.5 to 2 m/s in every direction.
  const n = 720;
  const u = new Float32Array(n + 2);
  const v = new Float32Array(n + 2);
  for (let i = 0; i < n; i++) {
    const speed = 0.5 + (1.5 * (i % 4)) / 3;
    const angle = (i / n) * 2 * Math.PI;
    u[i] = speed * Math.cos(angle);
    v[i] = speed * Math.sin(angle);
  }
  u.set([-50, 50], n);
  v.set([-50, 50], n);
  const worstTurnDeg = (bits: 8 | 16) => {
    const decode = (values: Float32Array) => {
      const q = quantizationFor(values, bits);
      return decodeCodes(encodeCodes(values, q, bits), q, bits);
    };
    const du = decode(u);
    const dv = decode(v);
    let worst = 0;
    for (let i = 0; i < n; i++) {
      const turn = Math.abs(Math.atan2(u[i] * dv[i] - v[i] * du[i], u[i] * du[i] + v[i] * dv[i]));
      worst = Math.max(worst, (turn * 180) / Math.PI);
    }
    return worst;
  };
  const turn8 = worstTurnDeg(8);
  const turn16 = worstTurnDeg(16);
  console.log(
    `worst turn of a 0.5–2 m/s wind in a ±50 m/s slab: 8-bit ${turn8.toFixed(1)}°, 16-bit ${turn16.toFixed(2)}°`,
  );
  // One 8-bit code is 100/254 = 0.39 m/s: a 0.5 m/s wind can turn by tens of degrees.
  expect(turn8).toBeGreaterThan(20);
  expect(turn16).toBeLessThan(0.5);
});
