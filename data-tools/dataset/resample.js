// @ts-check
// --resolution: bilinear resampling of each horizontal slice onto another
// regular grid over the same domain. Missing cells are left out of the
// weights rather than spreading NaN over their neighbours.
import { UsageError } from "../errors.js";

/** @typedef {import("./types.js").RegularAxis} RegularAxis */

/**
 * The resampled axis: same start, the new step, as many cells as fit in the domain.
 * @param {RegularAxis} source
 * @param {number} stepDeg
 * @param {string} axisName for messages
 * @returns {RegularAxis}
 */
export function resampledAxis(source, stepDeg, axisName) {
  const spanDeg = (source.count - 1) * source.step;
  const count = Math.floor(spanDeg / stepDeg + 1e-9) + 1;
  if (count < 2) {
    throw new UsageError(
      `build: --resolution ${stepDeg} leaves fewer than 2 cells along ${axisName} (the domain spans ${spanDeg}°)`,
    );
  }
  return { start: source.start, step: stepDeg, count };
}

/**
 * For each target cell: the lower source index and the weight of the upper one.
 * @param {RegularAxis} source
 * @param {RegularAxis} target
 */
function weights(source, target) {
  const lower = new Int32Array(target.count);
  const fraction = new Float64Array(target.count);
  for (let index = 0; index < target.count; index++) {
    const position = (target.start + index * target.step - source.start) / source.step;
    const base = Math.min(Math.max(Math.floor(position), 0), source.count - 2);
    lower[index] = base;
    fraction[index] = Math.min(Math.max(position - base, 0), 1);
  }
  return { lower, fraction };
}

/**
 * Bilinear blend of four corners that leaves missing corners out and renormalises the weights.
 * @param {number} v00 lower-left
 * @param {number} v10 lower-right
 * @param {number} v01 upper-left
 * @param {number} v11 upper-right
 * @param {number} fx weight of the right column, 0..1
 * @param {number} fy weight of the upper row, 0..1
 */
function blend(v00, v10, v01, v11, fx, fy) {
  let sum = 0;
  let weight = 0;
  const add = (/** @type {number} */ value, /** @type {number} */ w) => {
    if (w > 0 && !Number.isNaN(value)) {
      sum += value * w;
      weight += w;
    }
  };
  add(v00, (1 - fx) * (1 - fy));
  add(v10, fx * (1 - fy));
  add(v01, (1 - fx) * fy);
  add(v11, fx * fy);
  return weight > 1e-9 ? sum / weight : NaN;
}

/**
 * Bilinear, NaN-aware resampling of every level of a slab.
 * @param {Float32Array} slab nx × ny × nz, index x + nx·(y + ny·z)
 * @param {{ longitude: RegularAxis, latitude: RegularAxis }} from
 * @param {{ longitude: RegularAxis, latitude: RegularAxis }} to
 * @returns {Float32Array} to.nx × to.ny × nz
 */
export function resampleSlab(slab, from, to) {
  const nx = from.longitude.count;
  const ny = from.latitude.count;
  const nz = slab.length / (nx * ny);
  const mx = to.longitude.count;
  const my = to.latitude.count;
  const columns = weights(from.longitude, to.longitude);
  const rows = weights(from.latitude, to.latitude);
  const out = new Float32Array(mx * my * nz);
  for (let z = 0; z < nz; z++) {
    for (let y = 0; y < my; y++) {
      const y0 = rows.lower[y];
      const fy = rows.fraction[y];
      const base0 = nx * (y0 + ny * z);
      const base1 = base0 + nx;
      for (let x = 0; x < mx; x++) {
        const x0 = columns.lower[x];
        out[x + mx * (y + my * z)] = blend(
          slab[base0 + x0],
          slab[base0 + x0 + 1],
          slab[base1 + x0],
          slab[base1 + x0 + 1],
          columns.fraction[x],
          fy,
        );
      }
    }
  }
  return out;
}
