// @ts-check
// Heights in metres for the vertical levels, and which levels to keep. The
// tiles need metres, strictly ascending; files give pressure (hPa, Pa), height
// (m, km) or nothing at all (a single level such as 10 m wind).
import { DataError } from "../errors.js";

/** Standard gravity, m s-2 (WMO), the g0 of geopotential height z/g0. */
export const G0_MPS2 = 9.80665;
/** ISA sea-level temperature, K. */
export const T0_K = 288.15;
/** ISA tropospheric lapse rate, K m-1. */
export const LAPSE_K_PER_M = 0.0065;
/** ISA sea-level pressure, hPa. */
export const P0_HPA = 1013.25;
/** ISA tropopause: pressure (hPa), height (m) and temperature (K). */
export const TROPOPAUSE = { pressureHpa: 226.32, heightM: 11000, temperatureK: 216.65 };
/** Specific gas constant of dry air used by the ISA, J kg-1 K-1. */
export const R_DRY = 287.05287;

/**
 * Height of a pressure level in the standard atmosphere:
 * h = (T0/L)(1 − (p/p0)^0.190263) below the tropopause, h = 11000 + 6341.6 ln(226.32/p) above it.
 * @param {number} pressureHpa
 * @returns {number} metres
 */
export function pressureToHeightM(pressureHpa) {
  if (pressureHpa >= TROPOPAUSE.pressureHpa) {
    return (T0_K / LAPSE_K_PER_M) * (1 - Math.pow(pressureHpa / P0_HPA, 0.190263));
  }
  return TROPOPAUSE.heightM + 6341.6 * Math.log(TROPOPAUSE.pressureHpa / pressureHpa);
}

/**
 * ISA temperature at a height (troposphere and the isothermal layer above it).
 * @param {number} heightM
 * @returns {number} kelvin
 */
export function isaTemperatureK(heightM) {
  return heightM < TROPOPAUSE.heightM ? T0_K - LAPSE_K_PER_M * heightM : TROPOPAUSE.temperatureK;
}

/**
 * Mean height per level from a geopotential slab, ignoring missing cells.
 * @param {Float32Array} slab nx × ny × nz, level slowest
 * @param {number} levelCount nz
 * @param {boolean} isGeopotential true for z in m2 s-2 (divided by g0), false for a height already in metres
 * @param {string} file
 * @param {string} name the geopotential variable, for messages
 * @returns {number[]} one height per level, in the slab's level order
 */
export function geopotentialHeightsM(slab, levelCount, isGeopotential, file, name) {
  const cells = slab.length / levelCount;
  const heights = [];
  for (let level = 0; level < levelCount; level++) {
    let sum = 0;
    let valid = 0;
    for (let index = level * cells; index < (level + 1) * cells; index++) {
      const value = slab[index];
      if (!Number.isNaN(value)) {
        sum += value;
        valid++;
      }
    }
    if (valid === 0)
      throw new DataError(file, `"${name}" has no valid value at vertical level index ${level} in the domain`);
    heights.push(isGeopotential ? sum / valid / G0_MPS2 : sum / valid);
  }
  return heights;
}

/**
 * The height of a single-level variable from its name: u10 → 10 m, u100 → 100 m, anything else 0 m.
 * @param {string} name
 */
export function singleLevelHeightM(name) {
  const match = /^[a-z]+_?(\d+)m?$/i.exec(name) ?? /^(\d+)m?_?[a-z]+$/i.exec(name);
  return match ? Number(match[1]) : 0;
}

/**
 * @typedef {{ levels?: number[], maxHeightM?: number }} LevelSelection
 */

/**
 * The stored level indices to keep, ordered by ascending height.
 * @param {ArrayLike<number>} values stored level values (file units)
 * @param {number[]} heightsM height of each stored level
 * @param {LevelSelection} selection --levels (file units) and --max-height (m)
 * @param {string} file
 * @param {{ name: string, units: string }} coordinate for messages
 * @returns {number[]}
 */
export function chooseLevels(values, heightsM, selection, file, coordinate) {
  const all = Array.from(values);
  let kept = all.map((_, index) => index);
  if (selection.levels) {
    kept = selection.levels.map((wanted) => {
      const index = all.findIndex((value) => Math.abs(value - wanted) <= 1e-6 * Math.max(1, Math.abs(value)));
      if (index === -1) {
        throw new DataError(
          file,
          `--levels ${wanted}: "${coordinate.name}" has no such level (it has ${all.join(", ")} ${coordinate.units})`,
        );
      }
      return index;
    });
    kept = [...new Set(kept)];
  }
  if (selection.maxHeightM !== undefined) {
    const limit = selection.maxHeightM;
    kept = kept.filter((index) => heightsM[index] <= limit);
    if (kept.length === 0) {
      const lowest = Math.min(...heightsM).toFixed(1);
      throw new DataError(file, `--max-height ${limit} keeps no level (the lowest level is at ${lowest} m)`);
    }
  }
  kept.sort((a, b) => heightsM[a] - heightsM[b]);
  for (let index = 1; index < kept.length; index++) {
    if (!(heightsM[kept[index]] > heightsM[kept[index - 1]])) {
      throw new DataError(
        file,
        `levels ${all[kept[index - 1]]} and ${all[kept[index]]} ${coordinate.units} of "${coordinate.name}" ` +
          `have the same height (${heightsM[kept[index]].toFixed(1)} m)`,
      );
    }
  }
  return kept;
}
