// @ts-check
// The level-of-detail quadtree: which levels exist, how a coarse level is
// made from the finest one, and how a level is cut into tiles. A scene far
// from the storm loads level 0 (the whole domain in a few tiles); each finer
// level halves the cell size, down to the source grid.

/** The most columns (and rows) one tile holds. */
export const TILE_MAX_COLUMNS = 256;

/**
 * @typedef {{ start: number, step: number, count: number }} Axis cell centres start, start + step, …; step in degrees
 * @typedef {{ longitude: Axis, latitude: Axis, tilesX: number, tilesY: number, factor: number }} Level
 *   factor: source cells per level cell along each horizontal axis (a power of two; 1 at the finest level)
 * @typedef {{ x: number, y: number, x0: number, y0: number, width: number, height: number }} TileRange
 *   tile column x / row y (y = 0 southmost); it holds level columns [x0, x0 + width) and rows [y0, y0 + height)
 */

/**
 * The pyramid for a grid: L = 1 + max(0, ceil(log2(max(nx, ny) / 256))) levels, index 0 the coarsest, L − 1 the grid.
 * @example pyramidLevels({ longitude: { start: 0, step: 0.25, count: 1440 }, latitude: { start: -90, step: 0.25, count: 721 } })
 *   // → 4 levels; level 0 has 180 × 91 columns in one tile
 * @param {{ longitude: Axis, latitude: Axis }} grid the finest (source) grid
 * @returns {Level[]}
 */
export function pyramidLevels(grid) {
  const widest = Math.max(grid.longitude.count, grid.latitude.count);
  let levelCount = 1;
  while (TILE_MAX_COLUMNS * 2 ** (levelCount - 1) < widest) levelCount++;
  /** @type {Level[]} */
  const levels = [];
  for (let level = 0; level < levelCount; level++) {
    const factor = 2 ** (levelCount - 1 - level);
    const longitude = coarsenAxis(grid.longitude, factor);
    const latitude = coarsenAxis(grid.latitude, factor);
    levels.push({
      longitude,
      latitude,
      tilesX: Math.ceil(longitude.count / TILE_MAX_COLUMNS),
      tilesY: Math.ceil(latitude.count / TILE_MAX_COLUMNS),
      factor,
    });
  }
  return levels;
}

/**
 * @param {Axis} axis
 * @param {number} factor
 * @returns {Axis}
 */
function coarsenAxis(axis, factor) {
  // The centre of a full block of `factor` cells; the partial last block keeps the same spacing.
  return {
    start: axis.start + ((factor - 1) * axis.step) / 2,
    step: factor * axis.step,
    count: Math.ceil(axis.count / factor),
  };
}

/**
 * Block means of factor × factor horizontal cells, each vertical level on its own. A coarse cell is the mean of the
 * valid (non-NaN) cells of its block, NaN if none; the partial blocks at the east and north edges average the cells
 * they have. factor 1 returns `values` itself (no copy). O(nx × ny × nz), sums in float64.
 * @param {Float32Array} values index x + nx × (y + ny × z)
 * @param {number} nx
 * @param {number} ny
 * @param {number} nz
 * @param {number} factor a positive integer
 * @returns {{ values: Float32Array, nx: number, ny: number }}
 */
export function downsample(values, nx, ny, nz, factor) {
  if (factor === 1) return { values, nx, ny };
  const outNx = Math.ceil(nx / factor);
  const outNy = Math.ceil(ny / factor);
  const out = new Float32Array(outNx * outNy * nz);
  const sums = new Float64Array(outNx);
  const counts = new Uint32Array(outNx);
  for (let z = 0; z < nz; z++) {
    for (let outY = 0; outY < outNy; outY++) {
      sums.fill(0);
      counts.fill(0);
      const yEnd = Math.min(ny, (outY + 1) * factor);
      for (let y = outY * factor; y < yEnd; y++) {
        const row = nx * (y + ny * z);
        for (let x = 0; x < nx; x++) {
          const value = values[row + x];
          if (Number.isNaN(value)) continue;
          const outX = Math.floor(x / factor);
          sums[outX] += value;
          counts[outX]++;
        }
      }
      const outRow = outNx * (outY + outNy * z);
      for (let outX = 0; outX < outNx; outX++) {
        out[outRow + outX] = counts[outX] > 0 ? sums[outX] / counts[outX] : NaN;
      }
    }
  }
  return { values: out, nx: outNx, ny: outNy };
}

/**
 * The tiles of a level, row by row from the south-west: tile (x, y) holds columns [256x, min(256x + 256, count)).
 * @param {Pick<Level, "longitude" | "latitude">} level
 * @returns {TileRange[]}
 */
export function tileRanges(level) {
  /** @type {TileRange[]} */
  const ranges = [];
  const columns = level.longitude.count;
  const rows = level.latitude.count;
  for (let y = 0; y * TILE_MAX_COLUMNS < rows; y++) {
    for (let x = 0; x * TILE_MAX_COLUMNS < columns; x++) {
      const x0 = x * TILE_MAX_COLUMNS;
      const y0 = y * TILE_MAX_COLUMNS;
      ranges.push({
        x,
        y,
        x0,
        y0,
        width: Math.min(TILE_MAX_COLUMNS, columns - x0),
        height: Math.min(TILE_MAX_COLUMNS, rows - y0),
      });
    }
  }
  return ranges;
}

/**
 * Copies a w × h window of every vertical level into atlas sample order: index i + w × (j + h × k),
 * j counted from the south, k = 0 the lowest level — the order of a tile PNG's samples.
 * @param {Float32Array} values index x + nx × (y + ny × z)
 * @param {number} nx
 * @param {number} ny
 * @param {number} nz
 * @param {number} x0 first column
 * @param {number} y0 first row
 * @param {number} w columns
 * @param {number} h rows
 * @returns {Float32Array}
 */
export function extractTile(values, nx, ny, nz, x0, y0, w, h) {
  const tile = new Float32Array(w * h * nz);
  for (let k = 0; k < nz; k++) {
    for (let j = 0; j < h; j++) {
      const from = x0 + nx * (y0 + j + ny * k);
      tile.set(values.subarray(from, from + w), w * (j + h * k));
    }
  }
  return tile;
}
