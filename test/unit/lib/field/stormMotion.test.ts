import {
  createStormMotion,
  KM_PER_DEGREE,
  MAXIMUM_STORM_SPEED_MPS,
  motionInTextureUnitsInto,
  motionPositionsInto,
  motionShiftWeight,
  stormMotionInto,
  type StormMotion,
} from "../../../../lib/field/stormMotion";
import type { ManifestTrack } from "../../../../lib/data/manifestTypes";

const HOUR = 3600e3;
const timesMs = Float64Array.from([0, 6 * HOUR, 12 * HOUR]);
const track: ManifestTrack = {
  source: "test",
  points: [{ longitude: 120, latitude: 20 }, { longitude: 119, latitude: 20.5 }, null],
};

function motionOf(t: ManifestTrack | undefined, i0 = 0, i1 = 1, blending: "motion" | "linear" = "motion") {
  const motion = createStormMotion();
  const active = stormMotionInto(t, timesMs, i0, i1, blending, 300, motion);
  return { motion, active };
}

describe("stormMotionInto: the shift of a pair of steps, or linear blending", () => {
  test("a pair with both centres moves by the centres' difference, the ramp at least three moves wide", () => {
    const { motion, active } = motionOf(track);
    expect(active).toBe(true);
    expect(motion).toMatchObject({ x0: 120, y0: 20, moveX: -1, moveY: 0.5, periodX: 360, innerKm: 300 });
    expect(motion.kmPerX).toBeCloseTo(KM_PER_DEGREE * Math.cos((20.25 * Math.PI) / 180), 9);
    const moveKm = Math.hypot(motion.kmPerX, 0.5 * KM_PER_DEGREE);
    expect(motion.outerKm).toBeCloseTo(300 + Math.max(300, 3 * moveKm), 9);
  });

  test('linear blending: "linear", no track, the same step twice, a step without a centre, an implausible move', () => {
    expect(motionOf(track, 0, 1, "linear").active).toBe(false);
    expect(motionOf(undefined).active).toBe(false);
    expect(motionOf(track, 1, 1).active).toBe(false);
    expect(motionOf(track, 1, 2).active).toBe(false);
    // 6 h at MAXIMUM_STORM_SPEED_MPS is 864 km: a 10° jump is taken for a broken track.
    const jump: ManifestTrack = { source: "test", points: [track.points[0], { longitude: 130, latitude: 20 }, null] };
    const { motion, active } = motionOf(jump);
    expect(MAXIMUM_STORM_SPEED_MPS * 6 * 3600).toBeLessThan(10 * 0.9 * KM_PER_DEGREE * 1000);
    expect(active).toBe(false);
    expect([motion.moveX, motion.moveY]).toEqual([0, 0]);
  });

  test("across the antimeridian the move is the short way round", () => {
    const across: ManifestTrack = {
      source: "test",
      points: [{ longitude: 179.5, latitude: 20 }, { longitude: -179.5, latitude: 20 }, null],
    };
    expect(motionOf(across).motion.moveX).toBeCloseTo(1, 12);
  });
});

describe("motionPositionsInto: where a point reads each step", () => {
  const { motion } = motionOf(track);
  const out = new Float64Array(4);

  test("the storm's centre at f reads each step at that step's centre: one eye, where it is at f", () => {
    for (const f of [0, 0.25, 0.5, 0.9, 1]) {
      motionPositionsInto(motion, 120 - f, 20 + 0.5 * f, f, out);
      expect(out[0]).toBeCloseTo(120, 12);
      expect(out[1]).toBeCloseTo(20, 12);
      expect(out[2]).toBeCloseTo(119, 12);
      expect(out[3]).toBeCloseTo(20.5, 12);
    }
  });

  test("at a step's own time that step is read in place (blending is continuous at the steps)", () => {
    motionPositionsInto(motion, 120.3, 19.8, 0, out);
    expect([out[0], out[1]]).toEqual([120.3, 19.8]);
    motionPositionsInto(motion, 120.3, 19.8, 1, out);
    expect([out[2], out[3]]).toEqual([120.3, 19.8]);
  });

  test("beyond outerKm nothing moves; inactive motion moves nothing", () => {
    const farDeg = motion.outerKm / KM_PER_DEGREE + 0.5;
    motionPositionsInto(motion, 119.5, 20.25 + farDeg, 0.5, out);
    expect(Array.from(out)).toEqual([119.5, 20.25 + farDeg, 119.5, 20.25 + farDeg]);
    motionPositionsInto(createStormMotion(), 119.5, 20.25, 0.5, out);
    expect(Array.from(out)).toEqual([119.5, 20.25, 119.5, 20.25]);
  });

  test("g is 1 within innerKm, smoothstep to 0 at outerKm, and wraps round the globe", () => {
    const north = (km: number) => motionShiftWeight(motion, 119.5, 20.25 + km / KM_PER_DEGREE, 0.5);
    expect(north(0)).toBe(1);
    expect(north(299)).toBe(1);
    expect(north((motion.innerKm + motion.outerKm) / 2)).toBeCloseTo(0.5, 9);
    expect(north(motion.outerKm + 1)).toBe(0);
    const wrapped: StormMotion = { ...motion, x0: 179.8 };
    expect(motionShiftWeight(wrapped, -179.9, 20.25, 0)).toBe(1);
  });

  test("the shifted positions never fold, even for a storm at the speed limit (Jacobian determinant > 0.5)", () => {
    // 800 km in 6 h: just under MAXIMUM_STORM_SPEED_MPS.
    const fast: ManifestTrack = {
      source: "test",
      points: [{ longitude: 120, latitude: 20 }, { longitude: 120, latitude: 20 + 800 / KM_PER_DEGREE }, null],
    };
    const { motion: m, active } = motionOf(fast);
    expect(active).toBe(true);
    const h = 1e-4;
    let worst = Infinity;
    for (const f of [0.25, 0.5, 0.75]) {
      for (let km = -3000; km <= 3000; km += 25) {
        const y = m.y0 + f * m.moveY + km / KM_PER_DEGREE;
        for (const side of [0, 2]) {
          const a = new Float64Array(4);
          const b = new Float64Array(4);
          motionPositionsInto(m, 120, y - h, f, a);
          motionPositionsInto(m, 120, y + h, f, b);
          worst = Math.min(worst, (b[side + 1] - a[side + 1]) / (2 * h));
        }
      }
    }
    expect(worst).toBeGreaterThan(0.5);
  });
});

test("motionInTextureUnitsInto: the same shift in a level texture's coordinates", () => {
  const { motion } = motionOf(track);
  const bounds = { west: 110, south: 10, east: 130, north: 30 };
  const texture = motionInTextureUnitsInto(motion, bounds, createStormMotion());
  const degrees = new Float64Array(4);
  const uv = new Float64Array(4);
  for (const [lon, lat, f] of [
    [119.6, 20.1, 0.3],
    [121.5, 22.0, 0.7],
    [116.0, 17.0, 0.5],
  ]) {
    motionPositionsInto(motion, lon, lat, f, degrees);
    motionPositionsInto(texture, (lon - 110) / 20, (lat - 10) / 20, f, uv);
    expect(uv[0] * 20 + 110).toBeCloseTo(degrees[0], 10);
    expect(uv[1] * 20 + 10).toBeCloseTo(degrees[1], 10);
    expect(uv[2] * 20 + 110).toBeCloseTo(degrees[2], 10);
    expect(uv[3] * 20 + 10).toBeCloseTo(degrees[3], 10);
  }
});
