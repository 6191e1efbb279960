// @ts-check
// Writes a netCDF-4 file (HDF5 with the netCDF-4 conventions) through h5wasm:
// coordinate variables become HDF5 dimension scales carrying `_Netcdf4Dimid`,
// every other variable has them attached (DIMENSION_LIST), and the UNLIMITED
// dimension is an extendible, chunked first axis grown one record at a time.
import { rename, rm } from "node:fs/promises";
import { resolve } from "node:path";
import h5wasm from "h5wasm/node";
import { checkSchema, isRecordVariable, toTypedArray, valuesPerSlab } from "./netcdf-schema.js";
import { temporaryPathFor } from "./netcdf3-writer.js";

/**
 * @typedef {import("./netcdf-schema.js").NcSchema} NcSchema
 * @typedef {import("./netcdf-schema.js").NcVariable} NcVariable
 * @typedef {import("./netcdf-schema.js").NcAttribute} NcAttribute
 * @typedef {import("./netcdf-schema.js").NcContent} NcContent
 * @typedef {import("./netcdf-schema.js").NcData} NcData
 * @typedef {import("h5wasm").Dataset} Dataset
 * @typedef {import("h5wasm").Group} Group
 */

/** HDF5 little-endian type codes of the numeric NetCDF types. */
const DTYPES = { byte: "<b", short: "<h", int: "<i", float: "<f", double: "<d" };
const BYTES_PER_VALUE = { byte: 1, short: 2, int: 4, float: 4, double: 8 };

/**
 * Records per chunk: enough for about 64 KiB, at most 1024 (netCDF-C's choice
 * for 1-D record variables); one when a record alone is larger. Bigger
 * chunks would leave the unwritten part of the last one as dead space.
 */
const CHUNK_TARGET_BYTES = 1 << 16;
const MAX_RECORDS_PER_CHUNK = 1024;

/**
 * @param {Group | Dataset} owner
 * @param {NcAttribute} attribute
 */
function writeAttribute(owner, attribute) {
  const { name, type, value } = attribute;
  if (type === "char") {
    // A fixed-length string is what netCDF-C reads back as a char attribute (a variable-length one becomes NC_STRING).
    const text = /** @type {string} */ (value);
    owner.create_attribute(name, text, null, `S${Math.max(Buffer.byteLength(text, "utf8"), 1)}`);
    return;
  }
  const numbers = typeof value === "number" ? [value] : /** @type {ArrayLike<number>} */ (value);
  owner.create_attribute(name, toTypedArray(type, numbers, numbers.length, name), [numbers.length], DTYPES[type]);
}

/**
 * The dataset of one variable: fixed ones with their values, record ones empty and extendible.
 * @param {Group} file
 * @param {NcSchema} schema
 * @param {NcVariable} variable
 * @param {NcData | undefined} data
 * @param {number} deflateLevel zlib level of the record variables' chunks, 0 for none
 */
function createDataset(file, schema, variable, data, deflateLevel) {
  if (variable.type === "char")
    throw new Error(`${variable.name}: char variables are not supported in netCDF-4 output`);
  const type = variable.type;
  const shape = variable.dimensions.map(
    (name) => schema.dimensions.find((dimension) => dimension.name === name)?.size ?? 0,
  );
  const slabCount = valuesPerSlab(schema, variable);
  if (!isRecordVariable(schema, variable)) {
    if (data === undefined || typeof data === "string")
      throw new Error(`${variable.name}: no values given for a fixed variable`);
    const values = toTypedArray(type, data, slabCount, variable.name);
    return file.create_dataset({ name: variable.name, data: values, shape, dtype: DTYPES[type], track_order: true });
  }
  const slabBytes = slabCount * BYTES_PER_VALUE[type];
  const recordsPerChunk = Math.max(1, Math.min(MAX_RECORDS_PER_CHUNK, Math.floor(CHUNK_TARGET_BYTES / slabBytes)));
  return file.create_dataset({
    name: variable.name,
    data: toTypedArray(type, [], 0, variable.name),
    shape,
    maxshape: [null, ...shape.slice(1)],
    chunks: [recordsPerChunk, ...shape.slice(1)],
    dtype: DTYPES[type],
    track_order: true,
    ...(deflateLevel > 0 ? { compression: deflateLevel } : {}),
  });
}

/**
 * Makes each coordinate variable a dimension scale and attaches the scales to
 * every other variable, which is how netCDF-C finds a variable's dimensions.
 * @param {NcSchema} schema
 * @param {Map<string, Dataset>} datasets
 */
function attachDimensions(schema, datasets) {
  schema.dimensions.forEach((dimension, dimensionId) => {
    const scale = datasets.get(dimension.name);
    const variable = schema.variables.find((candidate) => candidate.name === dimension.name);
    if (!scale || !variable || variable.dimensions.length !== 1 || variable.dimensions[0] !== dimension.name) {
      throw new Error(`netCDF-4 output: dimension ${dimension.name} needs a coordinate variable of that name`);
    }
    scale.make_scale(dimension.name);
    scale.create_attribute("_Netcdf4Dimid", dimensionId, null, "<i");
  });
  for (const variable of schema.variables) {
    if (variable.dimensions.length === 1 && variable.dimensions[0] === variable.name) continue;
    const dataset = /** @type {Dataset} */ (datasets.get(variable.name));
    variable.dimensions.forEach((name, index) => dataset.attach_scale(index, `/${name}`));
  }
}

/**
 * Appends one record to every record variable.
 * @param {NcSchema} schema
 * @param {Map<string, Dataset>} datasets
 * @param {Record<string, NcData>} record
 * @param {number} recordIndex
 */
function appendRecord(schema, datasets, record, recordIndex) {
  const recordVariables = schema.variables.filter((variable) => isRecordVariable(schema, variable));
  for (const name of Object.keys(record)) {
    if (!recordVariables.some((variable) => variable.name === name))
      throw new Error(`${name} is not a record variable`);
  }
  for (const variable of recordVariables) {
    const data = record[variable.name];
    if (data === undefined || typeof data === "string")
      throw new Error(`record ${recordIndex} lacks variable ${variable.name}`);
    const dataset = /** @type {Dataset} */ (datasets.get(variable.name));
    const values = toTypedArray(
      /** @type {keyof typeof DTYPES} */ (variable.type),
      data,
      valuesPerSlab(schema, variable),
      variable.name,
    );
    const shape = /** @type {number[]} */ (dataset.shape);
    dataset.resize([recordIndex + 1, ...shape.slice(1)]);
    dataset.write_slice([[recordIndex, recordIndex + 1], ...shape.slice(1).map(() => /** @type {[]} */ ([]))], values);
  }
}

/**
 * Writes a whole netCDF-4 file from a schema, its fixed variables and an
 * iterable of records pulled one at a time; every dimension needs a
 * coordinate variable. On any failure the partial file is removed and the
 * target is untouched.
 * @example await writeNetcdf4("x.nc", schema, { fixed: { x: new Float32Array([1, 2]) }, records: [] })
 * @param {string} path
 * @param {NcSchema} schema
 * @param {NcContent} content
 * @param {{ deflateLevel?: number }} [options] deflateLevel: zlib level (1–9) of the record variables' chunks, as
 *   netCDF-C's `deflate_level`; 0 or absent, uncompressed. A record whose slab is over 64 KiB is a chunk of its own,
 *   so a global field at one time is one chunk, as ARCO-ERA5 and the CDS chunk theirs.
 * @returns {Promise<{ recordCount: number }>}
 */
export async function writeNetcdf4(path, schema, content, options = {}) {
  checkSchema(schema);
  await h5wasm.ready;
  const temporaryPath = resolve(temporaryPathFor(path));
  const file = new h5wasm.File(temporaryPath, "w", { track_order: true });
  let recordCount = 0;
  try {
    for (const attribute of schema.attributes ?? []) writeAttribute(file, attribute);
    /** @type {Map<string, Dataset>} */
    const datasets = new Map();
    for (const variable of schema.variables) {
      const dataset = createDataset(file, schema, variable, content.fixed[variable.name], options.deflateLevel ?? 0);
      for (const attribute of variable.attributes ?? []) writeAttribute(dataset, attribute);
      datasets.set(variable.name, dataset);
    }
    attachDimensions(schema, datasets);
    for (const record of content.records) appendRecord(schema, datasets, record, recordCount++);
    file.close();
  } catch (error) {
    file.close();
    await rm(temporaryPath, { force: true });
    throw error;
  }
  await rename(temporaryPath, path);
  return { recordCount };
}
