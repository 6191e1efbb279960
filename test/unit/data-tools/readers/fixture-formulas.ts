// The analytic fields of test/fixtures/make_fixtures.py, written again here so the reader tests
// compare decoded values with the formula and never with anything a reader produced.
import { fileURLToPath } from "node:url";

/** Absolute path of a file in test/fixtures/. */
export function fixture(name: string): string {
  return fileURLToPath(new URL(`../../../fixtures/${name}`, import.meta.url));
}

/** 2017-08-22T00:00:00Z in seconds since 1970-01-01. */
export const SECONDS_2017_08_22 = Date.UTC(2017, 7, 22) / 1000;
/** Hours since 2017-08-22 00:00 UTC of the fixtures' time steps. */
export const T_HOURS = [0, 6, 12];

/** t hours since 2017-08-22, level in the file's vertical unit (hPa or m; 0 without one), degrees as stored. */
export type Formula = (tHours: number, level: number, lat: number, lon: number) => number;

export const windU: Formula = (t, level, lat, lon) => 10 + 0.1 * lat - 0.05 * lon + 0.01 * level + 0.1 * t;
export const windV: Formula = (t, level, lat, lon) => -5 + 0.2 * lat + 0.03 * lon - 0.005 * level - 0.05 * t;
export const omega: Formula = (t, level, lat, lon) => 0.002 * lat - 0.001 * lon + 0.0001 * level - 0.001 * t;
export const geopotential: Formula = (t, level, lat) => {
  const heightM = 44330.8 * (1 - (level / 1013.25) ** 0.190263);
  return 9.80665 * heightM + 10 * lat + t;
};

/** `count` values from `first` in steps of `step`, as numpy's arange makes the fixture axes. */
export function axis(first: number, step: number, count: number): number[] {
  return Array.from({ length: count }, (_, index) => first + index * step);
}

/** Rounds to float32, the precision the fixtures store coordinates and values in. */
export const f32 = Math.fround;

/**
 * Compares a (time, level, lat, lon) array in C order with a formula at every cell. Cells listed in
 * `missing` must be NaN; every other cell within `tolerance(expected)`. Returns the largest error.
 */
export function expectGrid(
  values: Float32Array,
  axes: { t: number[]; level: number[]; lat: number[]; lon: number[] },
  formula: Formula,
  tolerance: (expected: number) => number,
  missing: number[][] = [],
): number {
  const { t, level, lat, lon } = axes;
  expect(values.length).toBe(t.length * level.length * lat.length * lon.length);
  const missingKeys = new Set(missing.map((cell) => cell.join(",")));
  let worst = 0;
  let index = 0;
  for (let it = 0; it < t.length; it++) {
    for (let ik = 0; ik < level.length; ik++) {
      for (let iy = 0; iy < lat.length; iy++) {
        for (let ix = 0; ix < lon.length; ix++, index++) {
          const value = values[index];
          if (missingKeys.has([it, ik, iy, ix].join(","))) {
            expect(value).toBeNaN();
            continue;
          }
          const expected = formula(t[it], level[ik], lat[iy], lon[ix]);
          const error = Math.abs(value - expected);
          if (!(error <= tolerance(expected))) {
            throw new Error(`cell [${it},${ik},${iy},${ix}]: got ${value}, formula gives ${expected}`);
          }
          worst = Math.max(worst, error);
        }
      }
    }
  }
  return worst;
}

/** float32 storage keeps about 7 significant digits. */
export const float32Tolerance = (expected: number) => Math.abs(expected) * 2 ** -23 + 1e-6;

/** A raw read as a plain array, for `toEqual` (any typed array, 64-bit ones as bigint). */
export function list(values: ArrayLike<number | bigint>): (number | bigint)[] {
  return Array.from(values);
}
