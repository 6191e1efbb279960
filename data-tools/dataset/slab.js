// @ts-check
// Reads one time step of one variable as the normalised slab the tiles want:
// index x + nx·(y + ny·z), x west→east, y south→north, z by ascending height,
// whatever the file's dimension order and storage direction. Each read asks
// the reader for the hyperslab it needs only (the bbox's rows, one or two
// column ranges, the span of the chosen levels, one time step).
import { cOrderStrides } from "../readers/array-types.js";
import { contiguousRuns } from "./horizontal.js";

/** @typedef {import("./types.js").NetCDFFile} NetCDFFile */
/** @typedef {import("./types.js").NetCDFVariable} NetCDFVariable */
/** @typedef {import("./coordinates.js").DimensionLayout} DimensionLayout */

/**
 * @typedef {object} SlabPlan
 * @property {NetCDFFile} file
 * @property {NetCDFVariable} variable
 * @property {DimensionLayout} layout
 * @property {Int32Array} columns storage longitude index of each output column
 * @property {Int32Array} rows storage latitude index of each output row
 * @property {number[]} levels storage vertical index of each output level ([0] without a vertical dimension)
 * @property {Record<string, number>} extraIndex the index read along each extra dimension
 */

/**
 * Reads the slab of one variable at one stored time index.
 * @param {SlabPlan} plan
 * @param {number} timeIndex index along the time dimension (ignored without one)
 * @returns {Promise<Float32Array>}
 */
export async function readPlannedSlab(plan, timeIndex) {
  const { layout, rows, levels, columns } = plan;
  const nx = columns.length;
  const ny = rows.length;
  const nz = levels.length;
  const rank = plan.variable.dimensions.length;
  const rowMin = Math.min(...rows);
  const levelMin = layout.vertical === -1 ? 0 : Math.min(...levels);
  const start = new Array(rank).fill(0);
  const count = new Array(rank).fill(1);
  if (layout.time !== -1) start[layout.time] = timeIndex;
  for (const extra of layout.extra) start[extra.index] = plan.extraIndex[extra.name];
  start[layout.latitude] = rowMin;
  count[layout.latitude] = Math.max(...rows) - rowMin + 1;
  if (layout.vertical !== -1) {
    start[layout.vertical] = levelMin;
    count[layout.vertical] = Math.max(...levels) - levelMin + 1;
  }
  const out = new Float32Array(nx * ny * nz);
  for (const run of contiguousRuns(columns)) {
    start[layout.longitude] = run.storageMin;
    count[layout.longitude] = run.length;
    const block = await plan.file.read(plan.variable.name, start, count);
    const strides = cOrderStrides(count);
    const rowOffsets = rows.map((row) => (row - rowMin) * strides[layout.latitude]);
    const levelOffsets = levels.map((level) =>
      layout.vertical === -1 ? 0 : (level - levelMin) * strides[layout.vertical],
    );
    const columnStride = strides[layout.longitude];
    const firstColumnOffset = (columns[run.outStart] - run.storageMin) * columnStride;
    // Row by row in output order: where longitude is the stored array's last axis (most files), a row of the run
    // is one contiguous copy, and otherwise the writes at least run in order.
    const contiguous = columnStride === 1 && run.direction === 1;
    const step = run.direction * columnStride;
    for (let z = 0; z < nz; z++) {
      for (let y = 0; y < ny; y++) {
        const from = firstColumnOffset + rowOffsets[y] + levelOffsets[z];
        const to = run.outStart + nx * (y + ny * z);
        if (contiguous) {
          out.set(block.subarray(from, from + run.length), to);
        } else {
          for (let i = 0; i < run.length; i++) out[to + i] = block[from + i * step];
        }
      }
    }
  }
  return out;
}
