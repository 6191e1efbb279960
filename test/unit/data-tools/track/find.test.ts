// The storm's centre found in the gridded wind (typhoon-tiles build --track auto), against the synthetic storms'
// true centres: Hato on its JTWC track (the sample's storm, whose track is known), and a held-back storm on another
// path (recurving north-east, weaker, in another corner of the domain), which the finder's constants were not
// chosen on. Steps where no storm is strong enough are marked null, not invented.
import { evaluateStorm, hatoStormAt } from "../../../../data-tools/synth/hato.js";
import { createCentreFinder, DEFAULT_MINIMUM_WIND_MPS } from "../../../../data-tools/track/find.js";

const HOUR = 3_600_000;
// The sample's domain (105–130° E, 10–30° N) at its 0.25° resolution, at 1000 hPa.
const GRID = { longitude: { start: 105, step: 0.25, count: 101 }, latitude: { start: 10, step: 0.25, count: 81 } };
const KM_PER_DEG = (6371 * Math.PI) / 180;

type Storm = ReturnType<typeof hatoStormAt>;

const CELLS = GRID.longitude.count * GRID.latitude.count;

/** The storm's wind at 1000 hPa on the grid, as float32 (as a tile set's source slabs are). */
function windLevel(storm: Storm) {
  const { longitude, latitude } = GRID;
  const level = { u: new Float32Array(CELLS), v: new Float32Array(CELLS), speed: new Float32Array(CELLS) };
  for (let j = 0; j < latitude.count; j++) {
    for (let i = 0; i < longitude.count; i++) {
      const sample = evaluateStorm(
        storm,
        longitude.start + longitude.step * i,
        latitude.start + latitude.step * j,
        1000,
      );
      const n = i + longitude.count * j;
      [level.u[n], level.v[n], level.speed[n]] = [sample.uMps, sample.vMps, sample.speedMps];
    }
  }
  return level;
}

/** The wind of two storms, each point the stronger's. */
function strongerOf(a: ReturnType<typeof windLevel>, b: ReturnType<typeof windLevel>) {
  const level = { u: new Float32Array(CELLS), v: new Float32Array(CELLS), speed: new Float32Array(CELLS) };
  for (let n = 0; n < CELLS; n++) {
    const from = a.speed[n] >= b.speed[n] ? a : b;
    [level.u[n], level.v[n], level.speed[n]] = [from.u[n], from.v[n], from.speed[n]];
  }
  return level;
}

/** A uniform wind of `speed` m/s from the west. */
function calm(speed: number) {
  return {
    u: new Float32Array(CELLS).fill(speed),
    v: new Float32Array(CELLS),
    speed: new Float32Array(CELLS).fill(speed),
  };
}

function distanceKm(lonA: number, latA: number, lonB: number, latB: number): number {
  const east = (lonA - lonB) * Math.cos((((latA + latB) / 2) * Math.PI) / 180);
  return KM_PER_DEG * Math.hypot(east, latA - latB);
}

/** Runs the finder over `storms` (one per step, `hoursApart`) and returns each step's error, km, or null. */
function errorsAlong(storms: Storm[], hoursApart: number): (number | null)[] {
  const finder = createCentreFinder(GRID);
  return storms.map((storm, step) => {
    const found = finder.next(windLevel(storm), step * hoursApart * HOUR);
    return found === null ? null : distanceKm(found.longitude, found.latitude, storm.longitudeDeg, storm.latitudeDeg);
  });
}

test("Hato's centre is found within 30 km at every 6-hourly step it is a storm in the sample's domain", () => {
  // 2017-08-21T12Z (45 kt, entering the domain's east) to 08-24T00Z (landfall and decay, 35 kt).
  const start = Date.UTC(2017, 7, 21, 12);
  const storms = Array.from({ length: 11 }, (_, k) => hatoStormAt(start + 6 * k * HOUR));
  const errors = errorsAlong(storms, 6);
  console.log(`Hato, 6-hourly: ${errors.map((e) => (e === null ? "none" : e.toFixed(1))).join(", ")} km`);
  for (const error of errors) {
    expect(error).not.toBeNull();
    expect(error!).toBeLessThan(30);
  }
  // The guess alone (the ring's centroid) was 35–55 km off while Hato was weak: the fit is what gets it within 30.
  expect(Math.max(...errors.map((e) => e!))).toBeLessThan(10);
});

test("a held-back storm on another path, hourly, is found within 30 km at every step", () => {
  // Weaker than Hato at its peak, recurving from 14° N 127° E to the north-east at 5–8 m/s.
  const peak = hatoStormAt(Date.UTC(2017, 7, 22, 12));
  const storms = Array.from({ length: 25 }, (_, h) => ({
    ...peak,
    longitudeDeg: 124 + 0.02 * h + 0.0015 * h * h,
    latitudeDeg: 14 + 0.05 * h,
  }));
  const errors = errorsAlong(storms, 1);
  console.log(`other path, hourly: worst ${Math.max(...errors.map((e) => e ?? Infinity)).toFixed(1)} km`);
  for (const error of errors) {
    expect(error).not.toBeNull();
    expect(error!).toBeLessThan(30);
  }
});

test("a step without a storm is marked null, and the track is not taken by a stronger system far away", () => {
  const storm = hatoStormAt(Date.UTC(2017, 7, 22, 18));
  const finder = createCentreFinder(GRID);
  const first = finder.next(windLevel(storm), 0);
  expect(first).not.toBeNull();
  // No storm: calm, or a uniform wind just under the threshold.
  expect(finder.next(calm(3), HOUR)).toBeNull();
  expect(finder.next(calm(DEFAULT_MINIMUM_WIND_MPS - 0.1), 2 * HOUR)).toBeNull();
  // The storm three hours on, and a stronger one 1,100 km away: the track stays with the storm it follows.
  const stronger = { ...storm, longitudeDeg: 122, latitudeDeg: 12, gradientMaxWindMps: storm.gradientMaxWindMps * 1.3 };
  const next = finder.next(strongerOf(windLevel(storm), windLevel(stronger)), 3 * HOUR)!;
  expect(distanceKm(next.longitude, next.latitude, storm.longitudeDeg, storm.latitudeDeg)).toBeLessThan(30);
  expect(next.ringPoints).toBeGreaterThan(10);
  expect(next.peakWindMps).toBeGreaterThan(DEFAULT_MINIMUM_WIND_MPS);
  expect(next.method).toBe("circulation");
  const short = { ...windLevel(storm), v: new Float32Array(10) };
  expect(() => finder.next(short, 4 * HOUR)).toThrow(/a level of v of 10 values, expected 101 × 81/);
});
