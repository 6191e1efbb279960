// @ts-check
// The horizontal crop: which stored columns and rows make up the output grid,
// west→east and south→north. Longitude is written in whichever representation
// (−180..180, 0..360 or past 180 as in 170..190) keeps the requested bbox
// contiguous; on a global grid a bbox across the storage seam reads two column
// ranges that the caller joins.
import { DataError } from "../errors.js";
import { checkRegular, unwrapLongitude } from "./coordinates.js";

/** @typedef {import("./types.js").RegularAxis} RegularAxis */
/** @typedef {{ west: number, south: number, east: number, north: number }} Bbox */

/**
 * @typedef {object} AxisSelection
 * @property {RegularAxis} axis the output axis, ascending
 * @property {Int32Array} indices storage index of each output column (or row)
 * @property {string | undefined} conversion a provenance note when the order or representation changed
 */

/**
 * @typedef {object} Run
 * @property {number} outStart first output position of the run
 * @property {number} length number of output positions
 * @property {number} storageMin smallest storage index read
 * @property {number} direction +1 when storage ascends with output, −1 when it descends
 */

// Fractions of a step that still count as "on" a grid line.
const SNAP = 1e-6;

/**
 * Splits storage indices into runs of consecutive indices (+1 or −1 steps), one hyperslab read each.
 * @param {Int32Array} indices
 * @returns {Run[]}
 */
export function contiguousRuns(indices) {
  /** @type {Run[]} */
  const runs = [];
  let start = 0;
  while (start < indices.length) {
    let direction = indices.length > start + 1 ? indices[start + 1] - indices[start] : 1;
    if (Math.abs(direction) !== 1) direction = 1;
    let end = start + 1;
    while (end < indices.length && indices[end] - indices[end - 1] === direction) end++;
    const length = end - start;
    const storageMin = direction === 1 ? indices[start] : indices[end - 1];
    runs.push({ outStart: start, length, storageMin, direction });
    start = end;
  }
  return runs;
}

/**
 * The ascending-order → storage-order map of a regular coordinate.
 * @param {number} storageCount
 * @param {boolean} descending
 * @param {number} ascendingIndex
 */
function storageIndex(storageCount, descending, ascendingIndex) {
  return descending ? storageCount - 1 - ascendingIndex : ascendingIndex;
}

/**
 * Selects the longitude columns.
 * @param {ArrayLike<number>} values the stored longitude coordinate
 * @param {Bbox | undefined} bbox undefined = every column
 * @param {string} file
 * @param {string} name the coordinate's name
 * @returns {AxisSelection & { global: boolean }}
 */
export function selectLongitude(values, bbox, file, name) {
  const unwrapped = unwrapLongitude(values);
  const regular = checkRegular(unwrapped?.values ?? values, file, name);
  const { step, descending } = regular;
  const spanDeg = regular.count * step;
  // A grid that repeats its first column at +360° (0 … 360 inclusive) is global with one duplicate.
  const repeatsSeam = Math.abs(spanDeg - step - 360) < 1e-3 * step;
  const count = repeatsSeam ? regular.count - 1 : regular.count;
  const global = repeatsSeam || Math.abs(spanDeg - 360) < 1e-3 * step;
  if (spanDeg > 360 + step * 1.001 && !repeatsSeam) {
    throw new DataError(file, `coordinate "${name}" spans more than 360° (${regular.count} × ${step}°)`);
  }
  // With a repeated seam the ascending order's last value is the duplicate: for
  // descending storage that is storage index 0, so ascending index i maps one further.
  const offset = repeatsSeam && descending ? 1 : 0;
  const toStorage = (/** @type {number} */ i) => storageIndex(regular.count, descending, i) - offset;
  const first = regular.first;
  let startIndex = 0;
  let columns = count;
  let shiftDeg = 0;
  if (bbox) {
    const west = bbox.west;
    const east = bbox.east <= bbox.west ? bbox.east + 360 : bbox.east;
    if (global) {
      startIndex = Math.ceil((west - first) / step - SNAP);
      columns = Math.min(count, Math.floor((east - (first + startIndex * step)) / step + SNAP) + 1);
    } else {
      const best = bestShift(first, step, count, west, east);
      startIndex = best.from;
      columns = best.to - best.from + 1;
      shiftDeg = best.shiftDeg;
    }
    if (columns <= 0) throw outside(file, bbox, values, "longitude");
  }
  const indices = new Int32Array(columns);
  for (let j = 0; j < columns; j++) indices[j] = toStorage((((startIndex + j) % count) + count) % count);
  const start = first + shiftDeg + startIndex * step;
  const end = start + (columns - 1) * step;
  const notes = [];
  if (unwrapped !== undefined) {
    notes.push(`unwrapped across the antimeridian (a jump of ∓360° at index ${unwrapped.index})`);
  }
  if (descending) notes.push("reversed to west→east");
  if (global && (((startIndex % count) + count) % count) + columns > count)
    notes.push("joined across the storage seam");
  if (start < first - SNAP * step || end > first + (regular.count - 1) * step + SNAP * step) {
    notes.push(`written as ${round(start)} … ${round(end)} to keep the domain contiguous`);
  }
  return {
    axis: { start, step, count: columns },
    indices,
    global,
    conversion: notes.length ? `longitude: ${notes.join(", ")}` : undefined,
  };
}

/**
 * The 360° shift of a regional grid that overlaps [west, east] most.
 * @param {number} first
 * @param {number} step
 * @param {number} count
 * @param {number} west
 * @param {number} east
 */
function bestShift(first, step, count, west, east) {
  let best = { from: 0, to: -1, shiftDeg: 0 };
  for (const shiftDeg of [0, -360, 360, -720, 720]) {
    const origin = first + shiftDeg;
    const from = Math.max(0, Math.ceil((west - origin) / step - SNAP));
    const to = Math.min(count - 1, Math.floor((east - origin) / step + SNAP));
    if (to - from > best.to - best.from) best = { from, to, shiftDeg };
  }
  return best;
}

/**
 * Selects the latitude rows, south→north.
 * @param {ArrayLike<number>} values the stored latitude coordinate
 * @param {Bbox | undefined} bbox
 * @param {string} file
 * @param {string} name
 * @returns {AxisSelection}
 */
export function selectLatitude(values, bbox, file, name) {
  const regular = checkRegular(values, file, name);
  const { first, step, count, descending } = regular;
  if (first < -90 - 1e-6 || first + (count - 1) * step > 90 + 1e-6) {
    throw new DataError(file, `coordinate "${name}" runs outside −90…90 (${values[0]} … ${values[count - 1]})`);
  }
  let from = 0;
  let to = count - 1;
  if (bbox) {
    from = Math.max(0, Math.ceil((bbox.south - first) / step - SNAP));
    to = Math.min(count - 1, Math.floor((bbox.north - first) / step + SNAP));
    if (to < from) throw outside(file, bbox, values, "latitude");
  }
  const indices = new Int32Array(to - from + 1);
  for (let j = 0; j < indices.length; j++) indices[j] = storageIndex(count, descending, from + j);
  return {
    axis: { start: first + from * step, step, count: indices.length },
    indices,
    conversion: descending ? "latitude: flipped to south→north" : undefined,
  };
}

/** @param {number} value */
function round(value) {
  return Math.round(value * 1e6) / 1e6;
}

/**
 * @param {string} file
 * @param {Bbox} bbox
 * @param {ArrayLike<number>} values
 * @param {string} axis
 */
function outside(file, bbox, values, axis) {
  const range = `${round(Math.min(values[0], values[values.length - 1]))} … ${round(Math.max(values[0], values[values.length - 1]))}`;
  return new DataError(
    file,
    `--bbox ${bbox.west},${bbox.south},${bbox.east},${bbox.north} is outside the data (its ${axis} covers ${range})`,
  );
}
