import { resampleSlab, resampledAxis } from "../../../../data-tools/dataset/resample.js";

const linear = (lon: number, lat: number, level: number) => 2 + 0.5 * lon - 0.25 * lat + 10 * level;

function slabOn(longitude: { start: number; step: number; count: number }, latitude: typeof longitude, nz: number) {
  const out = new Float32Array(longitude.count * latitude.count * nz);
  for (let z = 0; z < nz; z++)
    for (let y = 0; y < latitude.count; y++)
      for (let x = 0; x < longitude.count; x++) {
        out[x + longitude.count * (y + latitude.count * z)] = linear(
          longitude.start + x * longitude.step,
          latitude.start + y * latitude.step,
          z,
        );
      }
  return out;
}

describe("--resolution", () => {
  const from = { longitude: { start: 110, step: 1, count: 11 }, latitude: { start: 15, step: 1, count: 6 } };

  test.each([0.5, 0.3, 2, 2.5])("bilinear resampling to %d° is exact on a linear field", (stepDeg) => {
    const to = {
      longitude: resampledAxis(from.longitude, stepDeg, "longitude"),
      latitude: resampledAxis(from.latitude, stepDeg, "latitude"),
    };
    const out = resampleSlab(slabOn(from.longitude, from.latitude, 2), from, to);
    const expected = slabOn(to.longitude, to.latitude, 2);
    expect(out.length).toBe(expected.length);
    out.forEach((value, index) => expect(value).toBeCloseTo(expected[index], 4));
  });

  test("the axis keeps its start and fits inside the domain", () => {
    expect(resampledAxis(from.longitude, 3, "longitude")).toEqual({ start: 110, step: 3, count: 4 });
    expect(() => resampledAxis(from.latitude, 6, "latitude")).toThrow(
      "build: --resolution 6 leaves fewer than 2 cells along latitude (the domain spans 5°)",
    );
  });

  test("missing cells are left out of the weights; all four missing gives NaN", () => {
    const grid = { longitude: { start: 0, step: 1, count: 2 }, latitude: { start: 0, step: 1, count: 2 } };
    const half = { longitude: { start: 0, step: 0.5, count: 3 }, latitude: { start: 0, step: 0.5, count: 3 } };
    const out = resampleSlab(Float32Array.from([NaN, 4, 8, 12]), grid, half);
    expect(out[1]).toBe(4); // between the missing cell and 4: only 4 counts
    expect(out[4]).toBe(8); // centre: mean of 4, 8, 12
    expect(out[8]).toBe(12);
    expect(Number.isNaN(resampleSlab(Float32Array.from([NaN, NaN, NaN, NaN]), grid, half)[4])).toBe(true);
  });
});
