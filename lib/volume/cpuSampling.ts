/**
 * Reading a level volume on the CPU at texture coordinates, as the GPU reads
 * its 3D textures (clamp to edge, texel centres at (i + ½)/n), in float64, each
 * step where the storm motion shifts the point to (glsl/volume/sampling.chunk.glsl).
 */
import { motionPositionsInto, type StormMotion } from "../field/stormMotion";

/** One variable's level at two time steps, index = i + nx·(j + ny·k); NaN is missing. */
export interface VolumeValues {
  values0: Float32Array;
  values1: Float32Array;
  /** value = v0 + (v1 − v0) · weight (Eq. 13). */
  weight: number;
  size: readonly [number, number, number];
  /**
   * "motion" blending: the storm's move in the level texture's coordinates (`motionInTextureUnitsInto` of the
   * textures' `motion` and `bounds`). Absent or inactive: each step read at the point itself.
   */
  motion?: StormMotion;
}

const scratchPositions = new Float64Array(4);

/** Where (u, v) reads the earlier step (u0, v0) and the later (u1, v1), into `result` as [u0, v0, u1, v1]. */
export function stepPositionsInto(volume: VolumeValues, u: number, v: number, result: Float64Array): Float64Array {
  if (volume.motion === undefined) {
    result[0] = result[2] = u;
    result[1] = result[3] = v;
  } else {
    motionPositionsInto(volume.motion, u, v, volume.weight, result);
  }
  return result;
}

function stepPositions(volume: VolumeValues, u: number, v: number): Float64Array {
  return stepPositionsInto(volume, u, v, scratchPositions);
}

function clampIndex(i: number, n: number): number {
  return i < 0 ? 0 : i >= n ? n - 1 : i;
}

function nearestIndex(volume: VolumeValues, u: number, v: number, w: number): number {
  const [nx, ny, nz] = volume.size;
  const i = clampIndex(Math.floor(u * nx), nx);
  const j = clampIndex(Math.floor(v * ny), ny);
  const k = clampIndex(Math.floor(w * nz), nz);
  return i + nx * (j + ny * k);
}

/** The texel containing the point (what texelFetch of floor(uvw · size) gives), blended in time. */
export function sampleNearest(volume: VolumeValues, u: number, v: number, w: number): number {
  const [u0, v0, u1, v1] = stepPositions(volume, u, v);
  const a = volume.values0[nearestIndex(volume, u0, v0, w)];
  return a + (volume.values1[nearestIndex(volume, u1, v1, w)] - a) * volume.weight;
}

/** Trilinear interpolation of one step's values at (u, v, w), with the weights of {@link sampleTrilinear}. */
function trilinear(values: Float32Array, size: VolumeValues["size"], u: number, v: number, w: number): number {
  const [nx, ny, nz] = size;
  const px = u * nx - 0.5;
  const py = v * ny - 0.5;
  const pz = w * nz - 0.5;
  const x0 = Math.floor(px);
  const y0 = Math.floor(py);
  const z0 = Math.floor(pz);
  const fx = px - x0;
  const fy = py - y0;
  const fz = pz - z0;
  let sum = 0;
  for (let c = 0; c < 2; c++) {
    const k = clampIndex(z0 + c, nz);
    const wz = c === 0 ? 1 - fz : fz;
    for (let b = 0; b < 2; b++) {
      const j = clampIndex(y0 + b, ny);
      const wy = b === 0 ? 1 - fy : fy;
      for (let a = 0; a < 2; a++) {
        const i = clampIndex(x0 + a, nx);
        sum += (a === 0 ? 1 - fx : fx) * wy * wz * values[i + nx * (j + ny * k)];
      }
    }
  }
  return sum;
}

/**
 * Trilinear interpolation with the correct weights (the paper's Eq. 1 as printed drops factors; see docs/volume.md):
 * with fractional offsets (i, j, k), C = Σ C_abc · (a ? i : 1−i)(b ? j : 1−j)(c ? k : 1−k) over a, b, c ∈ {0, 1},
 * blended in time.
 */
export function sampleTrilinear(volume: VolumeValues, u: number, v: number, w: number): number {
  const [u0, v0, u1, v1] = stepPositions(volume, u, v);
  const sum0 = trilinear(volume.values0, volume.size, u0, v0, w);
  return sum0 + (trilinear(volume.values1, volume.size, u1, v1, w) - sum0) * volume.weight;
}
