/**
 * Reading a level volume on the CPU at texture coordinates, as the GPU reads
 * its 3D textures (clamp to edge, texel centres at (i + ½)/n), in float64, each
 * step where the storm motion shifts the point to (glsl/volume/sampling.chunk.glsl).
 */
import { BRICK_COLUMNS } from "../field/brickLayout";
import { motionPositionsInto, type StormMotion } from "../field/stormMotion";

/**
 * Which level draws each brick of the drawn level (the GPU's page tables, lib/field/BrickPyramid.ts), and the values
 * of each level a page uses: with it, a point reads the level its brick says, as the GPU does.
 */
export interface BrickPages {
  /** The level drawing each drawn-level brick at each step (VolumeTextures.pageLevels0/1); −1: none (missing). */
  readonly levels0: Int8Array;
  readonly levels1: Int8Array;
  /** The drawn level. */
  readonly drawnLevel: number;
  /** Each step's values of each level, by level index (a level no page uses may be absent). */
  readonly values0: readonly (Float32Array | undefined)[];
  readonly values1: readonly (Float32Array | undefined)[];
  /** Each level's size in texels. */
  readonly sizes: readonly (readonly [number, number, number])[];
}

/** One variable's level at two time steps, index = i + nx·(j + ny·k); NaN is missing. */
export interface VolumeValues {
  /** The drawn level's values at the earlier and the later step. */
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
  /** Bricks of coarser levels drawing parts of the view; absent: the drawn level everywhere. */
  pages?: BrickPages;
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

function nearestIndex(size: VolumeValues["size"], u: number, v: number, w: number): number {
  const [nx, ny, nz] = size;
  const i = clampIndex(Math.floor(u * nx), nx);
  const j = clampIndex(Math.floor(v * ny), ny);
  const k = clampIndex(Math.floor(w * nz), nz);
  return i + nx * (j + ny * k);
}

/** The texel containing the point (what texelFetch of floor(uvw · size) gives), blended in time. */
export function sampleNearest(volume: VolumeValues, u: number, v: number, w: number): number {
  const [u0, v0, u1, v1] = stepPositions(volume, u, v);
  const a = nearestOfStep(volume, 0, u0, v0, w);
  return a + (nearestOfStep(volume, 1, u1, v1, w) - a) * volume.weight;
}

/**
 * The page (drawn-level brick, row by row) holding the drawn-level texel position (x, y) of a level of `size`,
 * clamped onto the level as glsl/common/bricks.chunk.glsl's pageOf clamps it.
 */
export function pageIndexAt(size: VolumeValues["size"], x: number, y: number): number {
  const [nx, ny] = size;
  const across = Math.ceil(nx / BRICK_COLUMNS);
  const px = Math.min(Math.floor(Math.min(Math.max(x, 0), nx) / BRICK_COLUMNS), across - 1);
  const py = Math.min(Math.floor(Math.min(Math.max(y, 0), ny) / BRICK_COLUMNS), Math.ceil(ny / BRICK_COLUMNS) - 1);
  return py * across + px;
}

/** The level drawing the drawn-level texel position (x, y) at a step, as the GPU's page table says; −1: no brick. */
function pageLevelAt(pages: BrickPages, size: VolumeValues["size"], step: 0 | 1, x: number, y: number): number {
  return (step === 0 ? pages.levels0 : pages.levels1)[pageIndexAt(size, x, y)];
}

/**
 * Where a step reads (u, v) of the drawn level: into `scratchRead` the values, their size and the point in their
 * level's texture coordinates (the drawn level's own, or the coarser level its brick says, as the GPU's page table
 * maps it); false where no brick draws it.
 */
function readOf(volume: VolumeValues, step: 0 | 1, u: number, v: number): boolean {
  const r = scratchRead;
  const pages = volume.pages;
  r.values = step === 0 ? volume.values0 : volume.values1;
  r.size = volume.size;
  r.u = u;
  r.v = v;
  if (pages === undefined) return true;
  const [nx, ny] = volume.size;
  const x = Math.min(Math.max(u * nx, 0), nx);
  const y = Math.min(Math.max(v * ny, 0), ny);
  const level = pageLevelAt(pages, volume.size, step, x, y);
  if (level < 0) return false;
  if (level === pages.drawnLevel) return true;
  const scale = 2 ** (level - pages.drawnLevel);
  const size = pages.sizes[level];
  r.values = (step === 0 ? pages.values0 : pages.values1)[level]!;
  r.size = size;
  r.u = (x * scale) / size[0];
  r.v = (y * scale) / size[1];
  return true;
}

const scratchRead = {
  values: new Float32Array(0) as Float32Array<ArrayBufferLike>,
  size: [1, 1, 1] as readonly [number, number, number],
  u: 0,
  v: 0,
};

function nearestOfStep(volume: VolumeValues, step: 0 | 1, u: number, v: number, w: number): number {
  if (volume.pages === undefined)
    return (step === 0 ? volume.values0 : volume.values1)[nearestIndex(volume.size, u, v, w)];
  // The GPU takes the drawn-level texel's centre to the level that draws it (glsl/volume/sampling.chunk.glsl).
  const [nx, ny] = volume.size;
  const cu = (Math.min(Math.max(Math.floor(u * nx), 0), nx - 1) + 0.5) / nx;
  const cv = (Math.min(Math.max(Math.floor(v * ny), 0), ny - 1) + 0.5) / ny;
  if (!readOf(volume, step, cu, cv)) return Number.NaN;
  const r = scratchRead;
  return r.values[nearestIndex(r.size, r.u, r.v, w)];
}

function trilinearOfStep(volume: VolumeValues, step: 0 | 1, u: number, v: number, w: number): number {
  if (!readOf(volume, step, u, v)) return Number.NaN;
  const r = scratchRead;
  return trilinear(r.values, r.size, r.u, r.v, w);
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
  const sum0 = trilinearOfStep(volume, 0, u0, v0, w);
  return sum0 + (trilinearOfStep(volume, 1, u1, v1, w) - sum0) * volume.weight;
}
