/**
 * The range of values in each cell, for empty-space skipping: a coarse grid of cells of CELL_TEXELS texels, each
 * holding the least and greatest value a trilinear read inside it can return (the texels of the cell and the
 * one-texel border around it, which filtering reaches). Missing texels (NaN) are left out; a cell with no value holds
 * (+∞, −∞), an empty range. The GPU's come per brick, computed as the brick is uploaded (brickCellRangesInto); the CPU
 * twin's per whole level (levelCellRanges), the same values on the same cells.
 */
import type { TilePlacement } from "../data/tileGrid";
import { BRICK_COLUMNS, BRICK_PITCH } from "./brickLayout";

/** Texels of a cell along x (west → east), y (south → north) and z (levels). */
export const CELL_TEXELS: readonly [number, number, number] = [8, 8, 4];

/** Cells of a level texture of `size` texels, into `result`. */
export function cellGridSize(size: readonly number[], result: [number, number, number]): [number, number, number] {
  for (let axis = 0; axis < 3; axis++) result[axis] = Math.ceil(size[axis] / CELL_TEXELS[axis]);
  return result;
}

/** Interleaved (min, max) per cell, x fastest, empty ranges; see {@link addTileToRanges}. */
export function createCellRanges(size: readonly number[]): Float32Array {
  const cells = cellGridSize(size, [0, 0, 0]);
  const ranges = new Float32Array(2 * cells[0] * cells[1] * cells[2]);
  for (let i = 0; i < ranges.length; i += 2) {
    ranges[i] = Infinity;
    ranges[i + 1] = -Infinity;
  }
  return ranges;
}

/**
 * Widens the cells that `tile` (placed at `placement` in a level texture of `size`) reaches: each texel counts in every
 * cell whose one-texel border holds it. `slack` (relative) widens each value first, for the rounding of the GPU copy
 * (2⁻¹¹ for R16F). Performance: O(tile texels), at most 8 cells a texel on cell borders, one elsewhere.
 */
export function addTileToRanges(
  ranges: Float32Array,
  size: readonly number[],
  tile: Float32Array,
  placement: TilePlacement,
  slack: number,
): void {
  const [nx, ny, nz] = size;
  const cells = cellGridSize(size, scratchCells);
  const [mx, my, mz] = CELL_TEXELS;
  const { width, height, depth, column0, row0 } = placement;
  for (let k = 0; k < depth; k++) {
    const cz0 = Math.floor(Math.max(k - 1, 0) / mz);
    const cz1 = Math.floor(Math.min(k + 1, nz - 1) / mz);
    for (let j = 0; j < height; j++) {
      const y = row0 + j;
      const cy0 = Math.floor(Math.max(y - 1, 0) / my);
      const cy1 = Math.floor(Math.min(y + 1, ny - 1) / my);
      for (let i = 0; i < width; i++) {
        const value = tile[i + width * (j + height * k)];
        if (Number.isNaN(value)) continue;
        const low = value - Math.abs(value) * slack;
        const high = value + Math.abs(value) * slack;
        const x = column0 + i;
        const cx0 = Math.floor(Math.max(x - 1, 0) / mx);
        const cx1 = Math.floor(Math.min(x + 1, nx - 1) / mx);
        for (let cz = cz0; cz <= cz1; cz++) {
          for (let cy = cy0; cy <= cy1; cy++) {
            for (let cx = cx0; cx <= cx1; cx++) {
              const c = 2 * (cx + cells[0] * (cy + cells[1] * cz));
              if (low < ranges[c]) ranges[c] = low;
              if (high > ranges[c + 1]) ranges[c + 1] = high;
            }
          }
        }
      }
    }
  }
}

const scratchCells: [number, number, number] = [0, 0, 0];

/**
 * The cell ranges of a whole level volume (index i + nx · (j + ny · k)), as the GPU's bricks hold them: for the CPU
 * twin of empty-space skipping. Performance: O(volume), allocates the ranges.
 */
export function levelCellRanges(
  values: Float32Array,
  size: readonly [number, number, number],
  slack: number,
): Float32Array {
  const ranges = createCellRanges(size);
  addTileToRanges(
    ranges,
    size,
    values,
    { column0: 0, row0: 0, width: size[0], height: size[1], depth: size[2] },
    slack,
  );
  return ranges;
}

/** Cells of a brick (lib/field/brickLayout.ts) along x and y: BRICK_COLUMNS / 8. */
export const BRICK_CELLS: readonly [number, number] = [BRICK_COLUMNS / CELL_TEXELS[0], BRICK_COLUMNS / CELL_TEXELS[1]];

/** Cells of a brick of `depth` heights along z (a brick holds every height). */
export function brickCellsDeep(depth: number): number {
  return Math.ceil(depth / CELL_TEXELS[2]);
}

/**
 * The cell ranges of one brick from its values with their border (gatherBrick's BRICK_PITCH² · depth), into `out`:
 * 8 × 8 × ⌈depth / 4⌉ interleaved (min, max), x fastest, each over its cell and the one-texel border around it (the
 * same values as the whole level's cells, the border holding the neighbours and the level's edges repeated).
 * Performance: O(brick texels), no allocation.
 */
export function brickCellRangesInto(
  brick: Float32Array,
  depth: number,
  slack: number,
  out: Float32Array,
): Float32Array {
  const [cx, cy] = BRICK_CELLS;
  const mz = CELL_TEXELS[2];
  const cz = brickCellsDeep(depth);
  for (let c = 0; c < 2 * cx * cy * cz; c += 2) {
    out[c] = Infinity;
    out[c + 1] = -Infinity;
  }
  for (let z = 0; z < cz; z++) {
    const k0 = Math.max(0, z * mz - 1);
    const k1 = Math.min(depth - 1, z * mz + mz);
    for (let y = 0; y < cy; y++) {
      for (let x = 0; x < cx; x++) {
        let low = Infinity;
        let high = -Infinity;
        for (let k = k0; k <= k1; k++) {
          for (let j = y * CELL_TEXELS[1]; j < y * CELL_TEXELS[1] + CELL_TEXELS[1] + 2; j++) {
            const row = BRICK_PITCH * (j + BRICK_PITCH * k);
            for (let i = x * CELL_TEXELS[0]; i < x * CELL_TEXELS[0] + CELL_TEXELS[0] + 2; i++) {
              const value = brick[row + i];
              if (value < low) low = value;
              if (value > high) high = value;
            }
          }
        }
        const c = 2 * (x + cx * (y + cy * z));
        if (low <= high) {
          out[c] = low - Math.abs(low) * slack;
          out[c + 1] = high + Math.abs(high) * slack;
        }
      }
    }
  }
  return out;
}
