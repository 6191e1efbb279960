import { blendTimes, sampleVolume, type VolumeGeometry } from "../../../../lib/data/sampler";

// f is trilinear in (lon, lat, height) between grid points, so trilinear interpolation must reproduce it exactly.
// Heights are irregular; between neighbouring levels f is linear in metres, which is what the vertical search assumes.
const geometry: VolumeGeometry = {
  longitude: { start: 100, step: 0.5, count: 5 },
  latitude: { start: 10, step: 0.25, count: 4 },
  heights: [50, 300, 1000, 3000],
};
const f = (lon: number, lat: number, h: number) => 2 + 3 * lon - 5 * lat + 0.01 * h + 0.2 * lon * lat - 0.001 * lat * h;

function volumeOf(fn: typeof f, g = geometry): Float32Array {
  const { longitude: x, latitude: y, heights } = g;
  const volume = new Float64Array(x.count * y.count * heights.length);
  for (let k = 0; k < heights.length; k++)
    for (let j = 0; j < y.count; j++)
      for (let i = 0; i < x.count; i++)
        volume[i + x.count * (j + y.count * k)] = fn(x.start + i * x.step, y.start + j * y.step, heights[k]);
  return Float32Array.from(volume);
}

describe("sampleVolume", () => {
  const volume = volumeOf(f);

  test("is exact (to float32) on a trilinear field at arbitrary points", () => {
    for (const [lon, lat, h] of [
      [100.13, 10.07, 77],
      [101.9, 10.74, 2999],
      [100.5, 10.25, 300],
      [101.37, 10.61, 1850.5],
    ]) {
      const expected = f(lon, lat, h);
      expect(Math.abs(sampleVolume(volume, geometry, lon, lat, h)! - expected)).toBeLessThan(
        1e-4 * Math.abs(expected) + 1e-4,
      );
    }
  });

  test("takes the edge value up to half a cell past the outer centres, undefined beyond", () => {
    expect(sampleVolume(volume, geometry, 99.8, 10, 50)).toBeCloseTo(f(100, 10, 50), 4);
    expect(sampleVolume(volume, geometry, 99.7, 10, 50)).toBeUndefined();
    expect(sampleVolume(volume, geometry, 100, 10.9, 50)).toBeUndefined();
    expect(sampleVolume(volume, geometry, 100, 10, 49)).toBeUndefined();
    expect(sampleVolume(volume, geometry, 100, 10, 3001)).toBeUndefined();
  });

  test("understands longitudes a multiple of 360 away", () => {
    expect(sampleVolume(volume, geometry, 101.2 - 360, 10.3, 500)).toBeCloseTo(
      sampleVolume(volume, geometry, 101.2, 10.3, 500)!,
      6,
    );
  });

  test("a NaN corner with weight gives undefined; one with weight 0 is not read", () => {
    const holed = volume.slice();
    holed[1 + 5 * (1 + 4 * 1)] = NaN; // cell (101, 10.25, 300 m)
    expect(sampleVolume(holed, geometry, 100.7, 10.1, 200)).toBeUndefined();
    expect(sampleVolume(holed, geometry, 100.5, 10.25, 1000)).toBeCloseTo(f(100.5, 10.25, 1000), 3);
    expect(sampleVolume(holed, geometry, 101.5, 10.5, 300)).toBeCloseTo(f(101.5, 10.5, 300), 3);
  });

  test("wraps across the seam of a 360° grid", () => {
    const global: VolumeGeometry = {
      longitude: { start: 0, step: 90, count: 4 },
      latitude: { start: 0, step: 1, count: 1 },
      heights: [0],
    };
    const ring = Float32Array.from([0, 10, 20, 30]);
    expect(sampleVolume(ring, global, 315, 0, 0)).toBeCloseTo(15, 6); // halfway between 270° (30) and 360° = 0° (0)
    expect(sampleVolume(ring, global, -45, 0, 0)).toBeCloseTo(15, 6);
  });
});

describe("blendTimes", () => {
  test("blends linearly and needs only one side at weight 0 or 1", () => {
    expect(blendTimes(10, 20, 0.25)).toBe(12.5);
    expect(blendTimes(10, undefined, 0)).toBe(10);
    expect(blendTimes(undefined, 20, 1)).toBe(20);
    expect(blendTimes(10, undefined, 0.5)).toBeUndefined();
  });
});
