// The CPU twin of the GPU integrators on flows with exact solutions: orders of convergence, RK4 on its circles,
// Euler's outward spiral, the antimeridian wrap, the pole guard, leaving the domain, and pathlines in a field
// that changes in time.
import {
  EARTH_RADIUS_M,
  MINIMUM_COS_LATITUDE,
  createIntegratorScratch,
  degreesPerSecondInto,
  insideDomain,
  stepParticle,
  trackParticle,
  wrapLongitude,
  type ParticleDomain,
  type WindSampler,
} from "../../../../lib/particles/integrators";
import type { ParticleIntegrator } from "../../../../lib/particles/particleOptions";

const RAD = Math.PI / 180;
const OMEGA = (2 * Math.PI) / (48 * 3600);
const CENTER = [120, 20];
const COS_C = Math.cos(CENTER[1] * RAD);
const WIDE: ParticleDomain = { west: 60, south: -30, east: 180, north: 70, minimumHeightM: 0, maximumHeightM: 1e4 };

/** Solid-body rotation: X = Δλ·cos φc and Y = Δφ turn at ω on circles. */
const rotation: WindSampler = (lon, lat, _h, _t, out) => {
  out[0] = (-OMEGA * EARTH_RADIUS_M * Math.cos(lat * RAD) * (lat - CENTER[1]) * RAD) / COS_C;
  out[1] = OMEGA * EARTH_RADIUS_M * (lon - CENTER[0]) * RAD * COS_C;
  out[2] = 0;
  return true;
};

const radiusOf = (p: Float64Array) => Math.hypot((p[0] - CENTER[0]) * COS_C, p[1] - CENTER[1]);

function rotate(integrator: ParticleIntegrator, dtS: number, turns = 1): { position: Float64Array; errorDeg: number } {
  const position = new Float64Array([CENTER[0] + 5 / COS_C, CENTER[1], 1000]);
  const steps = Math.round((turns * 2 * Math.PI) / OMEGA / dtS);
  expect(trackParticle(integrator, position, 0, dtS, steps, rotation, WIDE)).toBe(steps);
  // After whole turns the exact solution is back at the start: X = 5°, Y = 0.
  const errorDeg = Math.hypot((position[0] - CENTER[0]) * COS_C - 5, position[1] - CENTER[1]);
  return { position, errorDeg };
}

describe("solid-body rotation", () => {
  test("RK4 stays on its circle: radius drift below 1e-7 after one turn of 96 steps", () => {
    const { position } = rotate("rk4", 1800);
    expect(Math.abs(radiusOf(position) / 5 - 1)).toBeLessThan(1e-7);
  });

  test("Euler spirals outwards by exactly (1 + (ω·dt)²)^(N/2) per turn (its known failure)", () => {
    const { position } = rotate("euler", 1800);
    const expected = (1 + (OMEGA * 1800) ** 2) ** 48;
    expect(radiusOf(position) / 5).toBeCloseTo(expected, 10);
    expect(radiusOf(position) / 5).toBeGreaterThan(1.22);
  });

  test.each([
    ["euler", 1],
    ["rk2", 2],
    ["rk4", 4],
  ] as const)("%s converges with order %d (error ratio when dt halves)", (integrator, order) => {
    const coarse = rotate(integrator, 3600).errorDeg;
    const fine = rotate(integrator, 1800).errorDeg;
    expect(Math.log2(coarse / fine)).toBeGreaterThan(order - 0.2);
    expect(Math.log2(coarse / fine)).toBeLessThan(order + 0.3);
  });
});

describe("antimeridian and domain", () => {
  const domain: ParticleDomain = {
    west: 169.875,
    south: 9.875,
    east: 200.125,
    north: 20.125,
    minimumHeightM: 0,
    maximumHeightM: 0,
  };
  const east20: WindSampler = (_lon, _lat, _h, _t, out) => {
    out[0] = 20;
    out[1] = 0;
    out[2] = 0;
    return true;
  };

  test("wrapLongitude keeps the domain's own range across the antimeridian", () => {
    expect(wrapLongitude(-175, 169.875)).toBeCloseTo(185, 12);
    expect(wrapLongitude(185, 169.875)).toBeCloseTo(185, 12);
    expect(wrapLongitude(169.875 + 360, 169.875)).toBeCloseTo(169.875, 12);
    expect(wrapLongitude(-190, -180)).toBeCloseTo(170, 12);
  });

  test("a uniform flow crosses 180° by exactly u·t/(R cos φ)", () => {
    const position = new Float64Array([178, 15, 0]);
    expect(trackParticle("rk2", position, 0, 3600, 10, east20, domain)).toBe(10);
    const expected = 178 + (20 * 36000) / (EARTH_RADIUS_M * Math.cos(15 * RAD)) / RAD;
    expect(position[0]).toBeCloseTo(expected, 9);
    expect(position[0]).toBeGreaterThan(180);
  });

  test("a particle dies when it leaves the domain or enters missing data", () => {
    const s = createIntegratorScratch();
    expect(stepParticle("euler", new Float64Array([200, 15, 0]), 0, 3600, east20, domain, false, s)).toBe(false);
    const missing: WindSampler = (lon, _lat, _h, _t, out) => {
      out.fill(10);
      return lon < 175;
    };
    // RK4's later stages probe past 175°: the whole step fails, as on the GPU.
    expect(stepParticle("rk4", new Float64Array([174.9, 15, 0]), 0, 3600, missing, domain, false, s)).toBe(false);
    expect(stepParticle("rk4", new Float64Array([171, 15, 0]), 0, 3600, missing, domain, false, s)).toBe(true);
    expect(insideDomain([185, 20.2, 0], domain)).toBe(false);
    expect(insideDomain([185, 20, 5], domain)).toBe(false);
  });

  test("a domain spanning all longitudes has no east edge", () => {
    const globe: ParticleDomain = {
      west: -1,
      south: 79.875,
      east: 359,
      north: 89.875,
      minimumHeightM: 0,
      maximumHeightM: 0,
    };
    expect(insideDomain([358.5, 85, 0], globe)).toBe(true);
    expect(insideDomain([wrapLongitude(359.5, -1), 85, 0], globe)).toBe(true);
  });
});

describe("the pole guard", () => {
  test("poleward of 89° the longitude rate is capped at its value at 89°, finite at the pole", () => {
    const rate = new Float64Array(3);
    const at89 = degreesPerSecondInto(89, [10, 0, 0], false, new Float64Array(3))[0];
    expect(at89).toBeCloseTo(10 / (EARTH_RADIUS_M * MINIMUM_COS_LATITUDE) / RAD, 12);
    expect(degreesPerSecondInto(89.9, [10, 0, 0], false, rate)[0]).toBeCloseTo(at89, 12);
    expect(degreesPerSecondInto(89.999, [10, 0, 0], false, rate)[0]).toBeCloseTo(at89, 12);
    expect(Number.isFinite(degreesPerSecondInto(90, [10, 0, 0], false, rate)[0])).toBe(true);
    expect(degreesPerSecondInto(60, [10, 5, 1], false, rate)[0]).toBeCloseTo(10 / (EARTH_RADIUS_M * 0.5) / RAD, 12);
    expect(rate[1]).toBeCloseTo(5 / EARTH_RADIUS_M / RAD, 15);
    expect(rate[2]).toBe(0);
    expect(degreesPerSecondInto(60, [10, 5, 1], true, rate)[2]).toBe(1);
  });
});

describe("a field that changes in time", () => {
  // Eastward 20 m/s at t = 0 turning linearly to northward 20 m/s at t = 6 h (Eq. 13 between two steps).
  const T = 21600;
  const unsteady: WindSampler = (_lon, _lat, _h, t, out) => {
    const s = Math.min(1, Math.max(0, t / T));
    out[0] = 20 * (1 - s);
    out[1] = 20 * s;
    out[2] = 0;
    return true;
  };
  const frozen: WindSampler = (lon, lat, h, _t, out) => unsteady(lon, lat, h, 0, out);

  test("RK4 follows the pathline (216 km north) and not the streamline of the first field (none)", () => {
    const path = new Float64Array([120, 0, 0]);
    const stream = new Float64Array([120, 0, 0]);
    trackParticle("rk4", path, 0, 1800, 12, unsteady, WIDE);
    trackParticle("rk4", stream, 0, 1800, 12, frozen, WIDE);
    const northKm = (path[1] * RAD * EARTH_RADIUS_M) / 1000;
    expect(northKm).toBeCloseTo(216, 3);
    expect(stream[1]).toBeCloseTo(0, 12);
    expect(path[0] - 120).toBeLessThan((stream[0] - 120) * 0.51);
  });

  test("vertical motion moves the height by w·dt only when asked", () => {
    const rising: WindSampler = (_lon, _lat, _h, _t, out) => {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0.5;
      return true;
    };
    const domain = { ...WIDE, maximumHeightM: 5000 };
    const up = new Float64Array([120, 0, 1000]);
    trackParticle("euler", up, 0, 600, 4, rising, domain, true);
    expect(up[2]).toBeCloseTo(2200, 9);
    const flat = new Float64Array([120, 0, 1000]);
    trackParticle("euler", flat, 0, 600, 4, rising, domain, false);
    expect(flat[2]).toBe(1000);
  });
});
