import {
  cartesianFromGeodetic,
  ellipsoidRoots,
  geodeticFromCartesian,
  latitudeConeRoots,
  longitudeOffset,
  meridianRoot,
  pointInBox,
  shellInterval,
  type Geodetic,
  type Ray,
  type ShellBox,
} from "../../../../lib/volume/shellGeometry";

const D = Math.PI / 180;
const g: Geodetic = { longitude: 0, latitude: 0, heightM: 0 };

function rayBetween(from: [number, number, number], to: [number, number, number]): Ray {
  const d = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  const len = Math.hypot(d[0], d[1], d[2]);
  return { origin: from, direction: [d[0] / len, d[1] / len, d[2] / len] };
}

function at(ray: Ray, t: number): Geodetic {
  const [ox, oy, oz] = ray.origin;
  const [dx, dy, dz] = ray.direction;
  return geodeticFromCartesian(ox + t * dx, oy + t * dy, oz + t * dz, { longitude: 0, latitude: 0, heightM: 0 });
}

/** The first stretch inside the box by brute force: 50 000 steps along the ray. */
function bruteInterval(ray: Ray, box: ShellBox, tMax: number): [number, number] | undefined {
  const n = 50_000;
  let enter: number | undefined;
  for (let i = 0; i <= n; i++) {
    const t = (tMax * i) / n;
    const inside = pointInBox(ray, t, box);
    if (inside && enter === undefined) enter = t;
    if (!inside && enter !== undefined) return [enter, t];
  }
  return enter === undefined ? undefined : [enter, tMax];
}

const box: ShellBox = {
  west: 105 * D,
  south: 10 * D,
  east: 130 * D,
  north: 30 * D,
  minimumHeightM: 3000,
  maximumHeightM: 350_000,
};

describe("geodetic conversions", () => {
  test.each([
    [0, 0, 0],
    [117.5, 20, 12_000],
    [-179.9, -65, 350_000],
    [45, 89.9, 1_000_000],
    [10, -89.95, 500],
  ])("(%f°, %f°, %f m) round-trips within a millimetre", (lon, lat, h) => {
    const p = cartesianFromGeodetic(lon * D, lat * D, h, [0, 0, 0]);
    geodeticFromCartesian(p[0], p[1], p[2], g);
    expect(Math.abs(g.heightM - h)).toBeLessThan(1e-3);
    // 1e-10 rad is 0.6 mm on the ground.
    expect(Math.abs(g.latitude - lat * D)).toBeLessThan(1e-10);
    expect(Math.abs(Math.cos(g.longitude - lon * D) - 1)).toBeLessThan(1e-12);
  });

  test("longitude offsets wrap across the antimeridian and stay small just west of the edge", () => {
    const west = 170 * D;
    const span = 20 * D;
    expect(longitudeOffset(-175 * D, west, span) / D).toBeCloseTo(15, 9);
    expect(longitudeOffset(170 * D, west, span) / D).toBeCloseTo(0, 9);
    expect(longitudeOffset(169.999 * D, west, span) / D).toBeCloseTo(-0.001, 9);
    // The wrap point sits opposite the box, halfway round the unused 340°: offsets lie in [−170°, 190°).
    expect(longitudeOffset(359 * D, west, span) / D).toBeCloseTo(189, 9);
    expect(longitudeOffset(1 * D, west, span) / D).toBeCloseTo(-169, 9);
  });
});

describe("ray-surface roots", () => {
  const top = cartesianFromGeodetic(117 * D, 20 * D, 2_000_000, [0, 0, 0]);
  const down = rayBetween(top, cartesianFromGeodetic(117 * D, 20 * D, 0, [0, 0, 0]));

  test("a vertical ray meets the height-h ellipsoid close to geodetic height h", () => {
    for (const h of [0, 3000, 350_000]) {
      const roots: number[] = [];
      ellipsoidRoots(down, h, roots);
      const first = Math.min(...roots);
      // The radii-(a+h, b+h) surface departs from constant geodetic height by under e²·h (a few hundred m at 350 km).
      expect(Math.abs(at(down, first).heightM - h)).toBeLessThan(Math.max(1e-3, 0.0067 * h));
    }
  });

  test("meridian and latitude-cone roots lie on their surfaces", () => {
    const from = cartesianFromGeodetic(100 * D, 5 * D, 800_000, [0, 0, 0]);
    const ray = rayBetween(from, cartesianFromGeodetic(135 * D, 35 * D, 0, [0, 0, 0]));
    const roots: number[] = [];
    meridianRoot(ray, 120 * D, roots);
    expect(at(ray, roots[0]).longitude / D).toBeCloseTo(120, 9);
    for (const latitude of [10, 30]) {
      const cone: number[] = [];
      latitudeConeRoots(ray, latitude * D, cone);
      const onSurface = cone.filter((t) => Math.abs(at(ray, t).latitude / D - latitude) < 1e-8); // 1e-8° is 1 mm
      expect(onSurface.length).toBeGreaterThan(0);
    }
  });
});

describe("shellInterval", () => {
  const interval: [number, number] = [0, 0];

  test("a vertical ray through the box enters at its top and leaves at its floor", () => {
    const top = cartesianFromGeodetic(117 * D, 20 * D, 2_000_000, [0, 0, 0]);
    const ray = rayBetween(top, cartesianFromGeodetic(117 * D, 20 * D, 0, [0, 0, 0]));
    expect(shellInterval(ray, box, interval)).toBe(true);
    expect(at(ray, interval[0]).heightM).toBeCloseTo(350_000, -3);
    expect(at(ray, interval[1]).heightM).toBeCloseTo(3000, -2);
  });

  test("a ray that passes outside the box misses it", () => {
    const from = cartesianFromGeodetic(90 * D, 20 * D, 2_000_000, [0, 0, 0]);
    const ray = rayBetween(from, cartesianFromGeodetic(95 * D, 20 * D, 0, [0, 0, 0]));
    expect(shellInterval(ray, box, interval)).toBe(false);
  });

  test("a grazing ray enters through the west face: the entry point is on the 105° meridian", () => {
    const from = cartesianFromGeodetic(100 * D, 20 * D, 100_000, [0, 0, 0]);
    const ray = rayBetween(from, cartesianFromGeodetic(120 * D, 20 * D, 100_000, [0, 0, 0]));
    expect(shellInterval(ray, box, interval)).toBe(true);
    expect(at(ray, interval[0]).longitude / D).toBeCloseTo(105, 8);
  });

  test("agrees with brute-force marching for 40 random rays, within 40 m", () => {
    let seed = 12345;
    const random = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
    let hits = 0;
    for (let i = 0; i < 40; i++) {
      const from = cartesianFromGeodetic(
        (95 + 45 * random()) * D,
        (0 + 40 * random()) * D,
        5e5 + 2e6 * random(),
        [0, 0, 0],
      );
      const to = cartesianFromGeodetic((100 + 35 * random()) * D, (5 + 30 * random()) * D, 0, [0, 0, 0]);
      const ray = rayBetween(from, to);
      const tMax = Math.hypot(to[0] - from[0], to[1] - from[1], to[2] - from[2]) * 1.5;
      const brute = bruteInterval(ray, box, tMax);
      const found = shellInterval(ray, box, interval);
      expect(found).toBe(brute !== undefined);
      if (brute === undefined) continue;
      hits++;
      const stepM = tMax / 50_000;
      expect(Math.abs(interval[0] - brute[0])).toBeLessThan(stepM + 40);
      expect(Math.abs(interval[1] - brute[1])).toBeLessThan(stepM + 40);
    }
    expect(hits).toBeGreaterThan(12);
  });

  test("works across the antimeridian (170° E to 170° W) and in the southern hemisphere", () => {
    const across: ShellBox = {
      west: 170 * D,
      east: 190 * D,
      south: -30 * D,
      north: -5 * D,
      minimumHeightM: 0,
      maximumHeightM: 300_000,
    };
    const top = cartesianFromGeodetic(-175 * D, -20 * D, 1_000_000, [0, 0, 0]);
    const ray = rayBetween(top, cartesianFromGeodetic(-175 * D, -20 * D, 0, [0, 0, 0]));
    expect(shellInterval(ray, across, interval)).toBe(true);
    expect(at(ray, interval[0]).heightM).toBeCloseTo(300_000, -3);
    // A ray at 165° E, outside, misses; a slanted one from 175° E to 175° W stays inside across 180°.
    const outside = rayBetween(
      cartesianFromGeodetic(165 * D, -20 * D, 1e6, [0, 0, 0]),
      cartesianFromGeodetic(165 * D, -20 * D, 0, [0, 0, 0]),
    );
    expect(shellInterval(outside, across, interval)).toBe(false);
    const slanted = rayBetween(
      cartesianFromGeodetic(175 * D, -20 * D, 100_000, [0, 0, 0]),
      cartesianFromGeodetic(-175 * D, -20 * D, 100_000, [0, 0, 0]),
    );
    expect(shellInterval(slanted, across, interval)).toBe(true);
    expect(interval[0]).toBeCloseTo(0, 6);
    // It leaves through the east face (170° W), and its whole stretch lies in the box.
    expect(at(slanted, interval[1]).longitude / D).toBeCloseTo(-170, 7);
    for (let f = 0.05; f < 1; f += 0.1) {
      const offset = longitudeOffset(at(slanted, f * interval[1]).longitude, across.west, across.east - across.west);
      expect(offset).toBeGreaterThanOrEqual(0);
      expect(offset).toBeLessThanOrEqual(across.east - across.west);
    }
  });
});
