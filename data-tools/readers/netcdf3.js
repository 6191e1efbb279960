// @ts-check
// NetCDF3 reader (classic, 64-bit offset, CDF-5). Only the header is held in memory; hyperslabs are
// read straight from the file at each variable's offset, so memory stays bounded by the slab
// requested even for files of many gigabytes.
import { open } from "node:fs/promises";
import { DataError } from "../errors.js";
import { TYPE_SIZE_BYTES, padTo4 } from "./netcdf3-grammar.js";
import { HeaderNeedsMoreBytes, parseHeader3 } from "./netcdf3-header.js";
import { ARRAY_TYPES } from "./array-types.js";

/** First header read; grown by doubling for files with very many variables or attributes. */
const INITIAL_HEADER_BYTES = 64 * 1024;
/** Runs of the slab closer than this in the file are fetched by one read, the gap discarded. */
const MAX_GAP_BYTES = 64 * 1024;

/**
 * Where a variable's bytes are: a fixed-size variable is one block at `beginByte`; a record
 * variable has one block of `blockBytes` per record, `recordStrideBytes` apart.
 * @typedef {{ beginByte: number, blockBytes: number, isRecord: boolean, elementBytes: number }} Layout
 */

/** @typedef {{ handle: import("node:fs/promises").FileHandle, path: string }} Source */

/**
 * @param {import("node:fs/promises").FileHandle} handle
 * @param {string} path
 * @param {number} fileBytes
 */
async function readHeader(handle, path, fileBytes) {
  for (let length = Math.min(INITIAL_HEADER_BYTES, fileBytes); ; length = Math.min(length * 2, fileBytes)) {
    const bytes = new Uint8Array(length);
    await handle.read(bytes, 0, length, 0);
    try {
      return parseHeader3(bytes);
    } catch (error) {
      if (!(error instanceof HeaderNeedsMoreBytes)) {
        throw new DataError(path, `NetCDF3 header is corrupt: ${error instanceof Error ? error.message : error}`);
      }
      if (length === fileBytes)
        throw new DataError(path, `truncated: the NetCDF3 header ends past the end of the file`);
    }
  }
}

/**
 * Record size: each record variable's slice padded to 4 bytes, except that a lone record
 * variable is packed without padding (netCDF-C's special case, which netcdfjs 4 misses).
 * @param {{ isRecord: boolean, blockBytes: number }[]} layouts
 */
function recordStride(layouts) {
  const records = layouts.filter((layout) => layout.isRecord);
  if (records.length === 1) return records[0].blockBytes;
  return records.reduce((sum, layout) => sum + padTo4(layout.blockBytes), 0);
}

/**
 * Opens a NetCDF3 file and parses its header.
 * @param {string} path
 * @returns {Promise<import("./types.js").RawFile>}
 */
export async function openNetCDF3(path) {
  const handle = await open(path, "r");
  try {
    const fileBytes = (await handle.stat()).size;
    const header = await readHeader(handle, path, fileBytes);
    const recordDimensionId = header.dimensions.findIndex((dimension) => dimension.size === 0);
    const layouts = header.variables.map((variable) => {
      const isRecord = recordDimensionId !== -1 && variable.dimensionIds[0] === recordDimensionId;
      const innerIds = isRecord ? variable.dimensionIds.slice(1) : variable.dimensionIds;
      const elementBytes = TYPE_SIZE_BYTES[variable.type];
      const blockBytes = innerIds.reduce((product, id) => product * header.dimensions[id].size, elementBytes);
      return { beginByte: variable.beginByte, blockBytes, isRecord, elementBytes };
    });
    const strideBytes = recordStride(layouts);
    const firstRecordByte = Math.min(...layouts.filter((l) => l.isRecord).map((l) => l.beginByte));
    const recordCount =
      header.recordCount ?? (strideBytes > 0 ? Math.floor((fileBytes - firstRecordByte) / strideBytes) : 0);
    /** @type {import("./types.js").Dimension[]} */
    const dimensions = header.dimensions.map((dimension, id) => ({
      name: dimension.name,
      size: id === recordDimensionId ? recordCount : dimension.size,
      unlimited: id === recordDimensionId,
    }));
    /** @type {import("./types.js").Variable[]} */
    const variables = header.variables.map((variable) => ({
      name: variable.name,
      dimensions: variable.dimensionIds.map((id) => dimensions[id].name),
      shape: variable.dimensionIds.map((id) => dimensions[id].size),
      type: variable.type,
      attributes: variable.attributes,
    }));
    variables.forEach((variable, index) => {
      const layout = layouts[index];
      const endByte = layout.isRecord
        ? layout.beginByte + Math.max(0, recordCount - 1) * strideBytes + (recordCount > 0 ? layout.blockBytes : 0)
        : layout.beginByte + layout.blockBytes;
      if (endByte > fileBytes) {
        throw new DataError(
          path,
          `truncated: variable "${variable.name}" needs bytes up to ${endByte} but the file has ${fileBytes}`,
        );
      }
    });
    const layoutByName = new Map(variables.map((variable, index) => [variable.name, layouts[index]]));
    return {
      path,
      format:
        header.version === 1 ? "netcdf3-classic" : header.version === 2 ? "netcdf3-64bit-offset" : "netcdf3-64bit-data",
      dimensions,
      globalAttributes: header.globalAttributes,
      variables,
      readSlab: (variable, start, count) =>
        readSlab(
          { handle, path },
          variable,
          /** @type {Layout} */ (layoutByName.get(variable.name)),
          strideBytes,
          start,
          count,
        ),
      close: () => handle.close(),
    };
  } catch (error) {
    await handle.close();
    throw error;
  }
}

/**
 * The byte runs of a hyperslab, in output order: `[fileByte, byteLength]` pairs. Trailing
 * dimensions the slab covers whole merge into one run, so a full lat/lon slice is one run.
 * @param {import("./types.js").Variable} variable
 * @param {Layout} layout
 * @param {number} strideBytes
 * @param {number[]} start
 * @param {number[]} count
 * @returns {Generator<[number, number]>}
 */
function* slabRuns(variable, layout, strideBytes, start, count) {
  const rank = variable.shape.length;
  if (rank === 0) {
    yield [layout.beginByte, layout.elementBytes];
    return;
  }
  if (count.some((n) => n === 0)) return;
  // Byte stride of each dimension; the record dimension strides over whole records.
  const strides = new Array(rank);
  let stride = layout.elementBytes;
  for (let axis = rank - 1; axis >= 0; axis--) {
    strides[axis] = layout.isRecord && axis === 0 ? strideBytes : stride;
    stride *= variable.shape[axis];
  }
  // Records follow each other without a gap only when this is the file's lone record variable.
  const recordsContiguous = !layout.isRecord || strideBytes === layout.blockBytes;
  // Runs span `count[split]` along axis `split` and the whole of every later axis.
  let split = rank - 1;
  while (
    split > 0 &&
    start[split] === 0 &&
    count[split] === variable.shape[split] &&
    (split > 1 || recordsContiguous)
  ) {
    split--;
  }
  // A 1-D record variable whose records are apart: one element per record.
  const outerAxes = split === 0 && !recordsContiguous ? 1 : split;
  const runBytes = outerAxes > split ? layout.elementBytes : count[split] * strides[split];
  const runOffsetBytes = outerAxes > split ? 0 : start[split] * strides[split];
  const index = start.slice(0, outerAxes);
  while (true) {
    let fileByte = layout.beginByte + runOffsetBytes;
    for (let axis = 0; axis < outerAxes; axis++) fileByte += index[axis] * strides[axis];
    yield [fileByte, runBytes];
    let axis = outerAxes - 1;
    while (axis >= 0 && ++index[axis] === start[axis] + count[axis]) {
      index[axis] = start[axis];
      axis--;
    }
    if (axis < 0) return;
  }
}

/**
 * Reads a hyperslab into a typed array in C order, converting from big-endian in place.
 * @param {Source} source
 * @param {import("./types.js").Variable} variable
 * @param {Layout} layout
 * @param {number} strideBytes
 * @param {number[]} start
 * @param {number[]} count
 */
async function readSlab(source, variable, layout, strideBytes, start, count) {
  const totalBytes = count.reduce((product, n) => product * n, layout.elementBytes);
  const output = Buffer.from(new ArrayBuffer(totalBytes));
  let written = 0;
  /** @type {[number, number][]} */
  let batch = [];
  const flush = async () => {
    written += await readBatch(source, batch, output, written);
    batch = [];
  };
  for (const run of slabRuns(variable, layout, strideBytes, start, count)) {
    const last = batch[batch.length - 1];
    if (last && run[0] - (last[0] + last[1]) > MAX_GAP_BYTES) await flush();
    batch.push(run);
  }
  await flush();
  if (layout.elementBytes === 2) output.swap16();
  else if (layout.elementBytes === 4) output.swap32();
  else if (layout.elementBytes === 8) output.swap64();
  return new ARRAY_TYPES[variable.type](output.buffer);
}

/**
 * Reads runs that lie close together with one read covering them all, then copies each run to
 * the output. Returns the bytes added to the output.
 * @param {Source} source
 * @param {[number, number][]} runs ascending, non-overlapping
 * @param {Buffer} output
 * @param {number} outputByte
 */
async function readBatch(source, runs, output, outputByte) {
  if (runs.length === 0) return 0;
  const firstByte = runs[0][0];
  const last = runs[runs.length - 1];
  const spanBytes = last[0] + last[1] - firstByte;
  if (runs.length === 1) {
    await readFully(source, output, outputByte, spanBytes, firstByte);
    return spanBytes;
  }
  const span = Buffer.allocUnsafe(spanBytes);
  await readFully(source, span, 0, spanBytes, firstByte);
  let at = outputByte;
  for (const [fileByte, byteLength] of runs) {
    span.copy(output, at, fileByte - firstByte, fileByte - firstByte + byteLength);
    at += byteLength;
  }
  return at - outputByte;
}

/**
 * One `read` returns at most about 2 GiB on Linux; loop until the range is filled.
 * @param {Source} source
 * @param {Buffer} target
 * @param {number} targetByte
 * @param {number} byteLength
 * @param {number} fileByte
 */
async function readFully(source, target, targetByte, byteLength, fileByte) {
  let done = 0;
  while (done < byteLength) {
    const { bytesRead } = await source.handle.read(target, targetByte + done, byteLength - done, fileByte + done);
    if (bytesRead === 0)
      throw new DataError(source.path, `ends at byte ${fileByte + done}; was it cut while being read?`);
    done += bytesRead;
  }
}
