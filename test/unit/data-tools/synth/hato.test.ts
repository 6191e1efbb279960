import { evaluateHato, evaluateStorm, hatoStormAt } from "../../../../data-tools/synth/hato.js";
import { standardHeightM } from "../../../../data-tools/synth/standard-atmosphere.js";
import { stormAtTime } from "../../../../data-tools/synth/track.js";

const PEAK_MS = Date.UTC(2017, 7, 23, 3);
const storm = hatoStormAt(PEAK_MS);
const KM_PER_DEG = (6371 * Math.PI) / 180;

/** A point `radiusKm` from the centre at `azimuthDeg` counter-clockwise from east. */
function pointAt(radiusKm: number, azimuthDeg: number) {
  const azimuthRad = (azimuthDeg * Math.PI) / 180;
  const latitudeDeg = storm.latitudeDeg + (radiusKm * Math.sin(azimuthRad)) / KM_PER_DEG;
  const meanLatitudeRad = (((latitudeDeg + storm.latitudeDeg) / 2) * Math.PI) / 180;
  const longitudeDeg =
    storm.longitudeDeg + (radiusKm * Math.cos(azimuthRad)) / (KM_PER_DEG * Math.cos(meanLatitudeRad));
  return { longitudeDeg, latitudeDeg };
}

function sample(radiusKm: number, azimuthDeg: number, pressureHpa: number) {
  return evaluateHato({ ...pointAt(radiusKm, azimuthDeg), pressureHpa, timeMs: PEAK_MS });
}

/** The largest speed on rings 1–100 km around the centre, every 5°. */
function maxSpeedMps(pressureHpa: number) {
  let best = 0;
  for (let radiusKm = 1; radiusKm <= 100; radiusKm += 1) {
    for (let azimuthDeg = 0; azimuthDeg < 360; azimuthDeg += 5) {
      best = Math.max(best, sample(radiusKm, azimuthDeg, pressureHpa).speedMps);
    }
  }
  return best;
}

describe("synthetic Hato", () => {
  test("the storm follows the track: Rm from Willoughby with the gradient-level wind", () => {
    expect(storm.latitudeDeg).toBeCloseTo(21.9, 12);
    expect(storm.gradientMaxWindMps).toBeCloseTo(stormAtTime(PEAK_MS).maxWindMps / 0.8, 12);
    expect(storm.radiusOfMaxWindKm).toBeGreaterThan(20);
    expect(storm.radiusOfMaxWindKm).toBeLessThan(30);
  });

  test("max 1000 hPa wind at 23/03Z is within +15 % of the track's 100 kt (51.4 m/s)", () => {
    // Not exact: the steering flow (0.55 × motion ≈ 5 m/s) adds on the right of the track, and the
    // Coriolis term keeps V(Rm) slightly under Vm.
    const trackMps = stormAtTime(PEAK_MS).maxWindMps;
    const modelMps = maxSpeedMps(1000);
    expect(modelMps).toBeGreaterThan(trackMps);
    expect(modelMps).toBeLessThan(trackMps * 1.15);
  });

  test("circulates counter-clockwise, with inflow at 1000 hPa and outflow at 200 hPa", () => {
    for (let azimuthDeg = 0; azimuthDeg < 360; azimuthDeg += 30) {
      const azimuthRad = (azimuthDeg * Math.PI) / 180;
      const radial = { east: Math.cos(azimuthRad), north: Math.sin(azimuthRad) };
      const surface = sample(storm.radiusOfMaxWindKm * 1.5, azimuthDeg, 1000);
      const relativeU = surface.uMps - storm.environmentEastMps;
      const relativeV = surface.vMps - storm.environmentNorthMps;
      expect(-relativeU * radial.north + relativeV * radial.east).toBeGreaterThan(20);
      expect(relativeU * radial.east + relativeV * radial.north).toBeLessThan(-5);
      const aloft = sample(300, azimuthDeg, 200);
      const outflow =
        (aloft.uMps - storm.environmentEastMps) * radial.east + (aloft.vMps - storm.environmentNorthMps) * radial.north;
      expect(outflow).toBeGreaterThan(3);
    }
  });

  test("the wind weakens with height above the boundary layer, to 10–25 % at 200 hPa", () => {
    const levels = [850, 700, 500, 400, 300, 250, 200];
    const speeds = levels.map(maxSpeedMps);
    for (let index = 1; index < speeds.length; index++) expect(speeds[index]).toBeLessThan(speeds[index - 1]);
    const tangentialAt = (pressureHpa: number) => {
      const point = pointAt(storm.radiusOfMaxWindKm, 90);
      const s = evaluateStorm(
        { ...storm, environmentEastMps: 0, environmentNorthMps: 0 },
        point.longitudeDeg,
        point.latitudeDeg,
        pressureHpa,
      );
      return -s.uMps;
    };
    const ratio = tangentialAt(200) / tangentialAt(850);
    expect(ratio).toBeGreaterThan(0.1);
    expect(ratio).toBeLessThan(0.25);
  });

  test("omega is negative (ascent) in the eyewall, positive in the eye, ~0 far away", () => {
    for (const pressureHpa of [850, 500, 300]) {
      const eyewall = sample(storm.radiusOfMaxWindKm, 45, pressureHpa);
      expect(eyewall.omegaPaPerS).toBeLessThan(-1);
      expect(eyewall.wMps).toBeGreaterThan(0.1);
      const eye = sample(0, 0, pressureHpa);
      expect(eye.omegaPaPerS).toBeGreaterThan(0.2);
      expect(eye.wMps).toBeLessThan(0);
      expect(Math.abs(sample(800, 0, pressureHpa).omegaPaPerS)).toBeLessThan(1e-6);
    }
  });

  test("geopotential rises with height, is lowest at the centre, and the core is warm", () => {
    const levels = [1000, 850, 500, 300, 200];
    const centre = levels.map((p) => sample(0, 0, p));
    const far = levels.map((p) => sample(1500, 0, p));
    for (let index = 1; index < levels.length; index++) {
      expect(centre[index].geopotentialM2PerS2).toBeGreaterThan(centre[index - 1].geopotentialM2PerS2);
    }
    levels.forEach((_, index) =>
      expect(centre[index].geopotentialM2PerS2).toBeLessThan(far[index].geopotentialM2PerS2),
    );
    // 62 hPa deficit / (1.15 kg m⁻³ · g) ≈ 550 m lower at the 1000 hPa surface.
    expect((far[0].geopotentialM2PerS2 - centre[0].geopotentialM2PerS2) / 9.80665).toBeCloseTo(
      6200 / 1.15 / 9.80665,
      -1,
    );
    expect(far[0].geopotentialM2PerS2 / 9.80665).toBeCloseTo(standardHeightM(1000), -1);
    expect(centre[2].temperatureK - far[2].temperatureK).toBeGreaterThan(8);
  });

  test("is continuous in time across a track fix and a pure function", () => {
    const point = { longitudeDeg: 114, latitudeDeg: 21.4, pressureHpa: 850 };
    const a = evaluateHato({ ...point, timeMs: Date.UTC(2017, 7, 23, 0) - 1000 });
    const b = evaluateHato({ ...point, timeMs: Date.UTC(2017, 7, 23, 0) + 1000 });
    expect(Math.abs(a.uMps - b.uMps)).toBeLessThan(0.05);
    expect(evaluateHato({ ...point, timeMs: PEAK_MS })).toEqual(evaluateHato({ ...point, timeMs: PEAK_MS }));
  });
});
