import { blendSlabs, targetTimes, temporalReader } from "../../../../data-tools/dataset/temporal.js";

const HOUR = 3_600_000;

describe("temporal interpolation (Eq. 13)", () => {
  // A field linear in time per cell: V(t) = a + b t, t in hours.
  const a = [1, -2, 3.5, 0];
  const b = [0.5, 0.25, -1, 2];
  const sourceMs = [0, 6 * HOUR, 12 * HOUR];
  const slabAt = (hours: number) => Float32Array.from(a.map((value, index) => value + b[index] * hours));

  test("target times run from the first to the last source time", () => {
    expect(targetTimes(sourceMs, 4)).toEqual([0, 4, 8, 12].map((hours) => hours * HOUR));
    expect(() => targetTimes(sourceMs, 0)).toThrow("build: --time-step must be a positive number of hours, got 0");
  });

  test("is exact on a field linear in time, and reads each source step once", async () => {
    const calls: string[] = [];
    const read = temporalReader(sourceMs, targetTimes(sourceMs, 1), async (name, index) => {
      calls.push(`${name}@${index}`);
      return slabAt(sourceMs[index] / HOUR);
    });
    for (let hours = 0; hours <= 12; hours++) {
      for (const name of ["u", "v"]) {
        const slab = await read(name, hours);
        const expected = slabAt(hours);
        slab.forEach((value, index) => expect(value).toBeCloseTo(expected[index], 5));
      }
    }
    expect(calls).toEqual(["u@0", "v@0", "u@1", "v@1", "u@2", "v@2"]);
  });

  test("a missing value on either side stays missing", () => {
    const out = blendSlabs(Float32Array.from([NaN, 1, 2]), Float32Array.from([1, NaN, 4]), 0.5);
    expect(Number.isNaN(out[0]) && Number.isNaN(out[1])).toBe(true);
    expect(out[2]).toBe(3);
  });
});
