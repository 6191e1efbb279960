import type { GridAxis } from "./manifestTypes";

/** Where a volume's cells are: regular cell centres in degrees, irregular heights in metres. */
export interface VolumeGeometry {
  readonly longitude: GridAxis;
  readonly latitude: GridAxis;
  /** Strictly ascending, metres; one per vertical level. */
  readonly heights: readonly number[];
}

/** Value of cell (i, j, k) = (column, row from the south, vertical level); NaN where missing or not loaded. */
export type CellLookup = (i: number, j: number, k: number) => number;

/** Scratch for one axis: lower cell, upper cell, weight of the upper cell. */
interface AxisPosition {
  lower: number;
  upper: number;
  weight: number;
}

const scratchX: AxisPosition = { lower: 0, upper: 0, weight: 0 };
const scratchY: AxisPosition = { lower: 0, upper: 0, weight: 0 };
const scratchZ: AxisPosition = { lower: 0, upper: 0, weight: 0 };

/**
 * Position on a regular axis of cell centres. Like a CLAMP_TO_EDGE texture, a
 * point up to half a cell beyond the outer centres takes the edge value; past
 * that it is outside. A 360° longitude axis wraps from its last cell to its first.
 */
function regularAxis(axis: GridAxis, coordinate: number, wraps: boolean, result: AxisPosition): boolean {
  const u = (coordinate - axis.start) / axis.step;
  if (wraps) {
    const lower = Math.floor(u);
    result.lower = ((lower % axis.count) + axis.count) % axis.count;
    result.upper = (result.lower + 1) % axis.count;
    result.weight = u - lower;
    return true;
  }
  if (!(u >= -0.5 && u <= axis.count - 0.5)) return false;
  const clamped = Math.min(Math.max(u, 0), axis.count - 1);
  result.lower = Math.min(Math.floor(clamped), axis.count - 1);
  result.upper = Math.min(result.lower + 1, axis.count - 1);
  result.weight = clamped - result.lower;
  return true;
}

/** Position among irregular heights by binary search; a single level takes any height (a 2D field). */
function heightAxis(heights: readonly number[], heightM: number, result: AxisPosition): boolean {
  const last = heights.length - 1;
  if (last === 0) {
    result.lower = result.upper = 0;
    result.weight = 0;
    return Number.isFinite(heightM);
  }
  if (!(heightM >= heights[0] && heightM <= heights[last])) return false;
  let low = 0;
  let high = last;
  while (high - low > 1) {
    const middle = (low + high) >>> 1;
    if (heights[middle] <= heightM) low = middle;
    else high = middle;
  }
  result.lower = low;
  result.upper = high;
  result.weight = (heightM - heights[low]) / (heights[high] - heights[low]);
  return true;
}

/** Longitude moved into the axis' frame [west edge, west edge + 360). */
function longitudeInFrame(axis: GridAxis, longitude: number): number {
  const edge = axis.start - axis.step / 2;
  return edge + ((((longitude - edge) % 360) + 360) % 360);
}

/**
 * Trilinear interpolation at a point, linear in degrees and in metres between
 * the bracketing heights. A corner with weight 0 is not read, so a NaN there
 * cannot spoil an exact hit; a NaN corner with weight > 0 makes the result
 * undefined, as a GPU's linear filter spreads NaN.
 *
 * @param longitude - Degrees, any multiple of 360 away from the grid's frame.
 * @param latitude - Degrees.
 * @param heightM - Metres, within [heights[0], heights[nz − 1]] (any height when nz = 1).
 * @returns The value, or undefined outside the volume or next to missing data. Performance: O(log nz), no allocation.
 */
export function sampleTrilinear(
  geometry: VolumeGeometry,
  lookup: CellLookup,
  longitude: number,
  latitude: number,
  heightM: number,
): number | undefined {
  const lonAxis = geometry.longitude;
  const wraps = Math.abs(lonAxis.count * lonAxis.step - 360) < 1e-9;
  if (!Number.isFinite(longitude)) return undefined;
  if (!regularAxis(lonAxis, longitudeInFrame(lonAxis, longitude), wraps, scratchX)) return undefined;
  if (!regularAxis(geometry.latitude, latitude, false, scratchY)) return undefined;
  if (!heightAxis(geometry.heights, heightM, scratchZ)) return undefined;
  let sum = 0;
  for (let corner = 0; corner < 8; corner++) {
    const wx = corner & 1 ? scratchX.weight : 1 - scratchX.weight;
    const wy = corner & 2 ? scratchY.weight : 1 - scratchY.weight;
    const wz = corner & 4 ? scratchZ.weight : 1 - scratchZ.weight;
    const weight = wx * wy * wz;
    if (weight === 0) continue;
    const i = corner & 1 ? scratchX.upper : scratchX.lower;
    const j = corner & 2 ? scratchY.upper : scratchY.lower;
    const k = corner & 4 ? scratchZ.upper : scratchZ.lower;
    const value = lookup(i, j, k);
    if (Number.isNaN(value)) return undefined;
    sum += weight * value;
  }
  return sum;
}

/**
 * {@link sampleTrilinear} on a whole decoded volume in 3D-texture order
 * (index = i + nx·(j + ny·k)). Performance: allocates one closure per call.
 */
export function sampleVolume(
  volume: Float32Array,
  geometry: VolumeGeometry,
  longitude: number,
  latitude: number,
  heightM: number,
): number | undefined {
  const nx = geometry.longitude.count;
  const ny = geometry.latitude.count;
  return sampleTrilinear(geometry, (i, j, k) => volume[i + nx * (j + ny * k)], longitude, latitude, heightM);
}

/**
 * Linear blend of two time steps: v0 + (v1 − v0) · weight. With weight 0 only
 * v0 is needed and with weight 1 only v1, so the other may be undefined.
 */
export function blendTimes(v0: number | undefined, v1: number | undefined, weight: number): number | undefined {
  if (weight === 0) return v0;
  if (weight === 1) return v1;
  if (v0 === undefined || v1 === undefined) return undefined;
  return v0 + (v1 - v0) * weight;
}
