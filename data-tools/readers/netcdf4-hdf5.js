// @ts-check
// NetCDF4 reader on top of h5wasm (the HDF5 C library compiled to WebAssembly, reading the file
// on disk in place). netCDF-C stores each dimension as an HDF5 dimension scale; this module turns
// those scales back into netCDF dimensions and hides the attributes that implement them.
// It runs inside the worker thread of netcdf4-worker.js: HDF5 can loop forever on some corrupted
// files, and only a worker can be stopped then (see netcdf4.js).
import { open } from "node:fs/promises";
import h5wasm from "h5wasm/node";
import { DataError } from "../errors.js";
import { ARRAY_TYPES } from "./array-types.js";

/** Attributes netCDF-C writes to implement its data model on HDF5; not user metadata. */
const INTERNAL_ATTRIBUTES = new Set([
  "DIMENSION_LIST",
  "REFERENCE_LIST",
  "CLASS",
  "NAME",
  "_Netcdf4Dimid",
  "_Netcdf4Coordinates",
  "_NCProperties",
  "_nc3_strict",
]);

/** The NAME netCDF-C gives a dimension scale that holds no coordinate values. */
const DIMENSION_ONLY_PREFIX = "This is a netCDF dimension but not a netCDF variable";

/** HDF5 type classes in h5wasm's metadata. */
const H5T_INTEGER = 0;
const H5T_FLOAT = 1;
const H5T_STRING = 3;

/**
 * @param {import("h5wasm").Metadata} metadata
 * @returns {import("./types.js").NetCDFType | null} null for HDF5 types netCDF4 classic readers
 *   cannot use (compound, enum, opaque, vlen of numbers)
 */
function netcdfType(metadata) {
  if (metadata.type === H5T_INTEGER) {
    const names = metadata.signed ? ["byte", "short", "int", "int64"] : ["ubyte", "ushort", "uint", "uint64"];
    const name = names[Math.log2(metadata.size)];
    return /** @type {import("./types.js").NetCDFType | undefined} */ (name) ?? null;
  }
  if (metadata.type === H5T_FLOAT) return metadata.size === 4 ? "float" : metadata.size === 8 ? "double" : null;
  // netCDF-C stores NC_CHAR as one-byte fixed strings and NC_STRING as variable-length strings.
  if (metadata.type === H5T_STRING) return metadata.vlen || metadata.size > 1 ? "string" : "char";
  return null;
}

/**
 * @param {unknown} value an attribute value as h5wasm returns it
 * @returns {import("./types.js").AttributeValue}
 */
function attributeValue(value) {
  if (typeof value === "string" || typeof value === "number") return value;
  if (typeof value === "bigint") return Number(value);
  if (ArrayBuffer.isView(value) || Array.isArray(value)) {
    const items = Array.from(/** @type {ArrayLike<unknown>} */ (value));
    if (items.every((item) => typeof item === "string")) return items.join(", ");
    const numbers = items.map(Number);
    return numbers.length === 1 ? numbers[0] : numbers;
  }
  return String(value);
}

/**
 * @param {import("h5wasm").Dataset | import("h5wasm").File} entity
 * @returns {Record<string, import("./types.js").AttributeValue>}
 */
function userAttributes(entity) {
  /** @type {Record<string, import("./types.js").AttributeValue>} */
  const attributes = {};
  for (const [name, attribute] of Object.entries(entity.attrs)) {
    if (!INTERNAL_ATTRIBUTES.has(name)) attributes[name] = attributeValue(attribute.value);
  }
  return attributes;
}

/**
 * @param {import("h5wasm").Dataset} dataset
 * @param {string} name
 */
function numberAttribute(dataset, name) {
  if (!(name in dataset.attrs)) return undefined;
  const value = attributeValue(dataset.attrs[name].value);
  return typeof value === "number" ? [value] : Array.isArray(value) ? value : undefined;
}

/**
 * The dimensions of the file, in netCDF dimension-id order: every dimension scale in the root group.
 * @param {[string, import("h5wasm").Dataset][]} datasets
 */
function scaleDimensions(datasets) {
  const scales = datasets.filter(([, dataset]) => dataset.attrs.CLASS?.value === "DIMENSION_SCALE");
  return scales
    .map(([name, dataset], order) => {
      const shape = dataset.shape ?? [0];
      const maxshape = dataset.metadata.maxshape ?? shape;
      return {
        name,
        size: shape[0],
        unlimited: maxshape[0] === null || maxshape[0] > shape[0],
        id: numberAttribute(dataset, "_Netcdf4Dimid")?.[0] ?? order,
        isVariable: !String(dataset.attrs.NAME?.value ?? "").startsWith(DIMENSION_ONLY_PREFIX),
      };
    })
    .sort((a, b) => a.id - b.id);
}

/**
 * Names the dimensions of one dataset: attached scales first, then netCDF-C's dimension ids,
 * then the dataset itself when it is a 1-D coordinate variable.
 * @param {string} name
 * @param {import("h5wasm").Dataset} dataset
 * @param {{ name: string, id: number }[]} dimensions
 */
function datasetDimensionNames(name, dataset, dimensions) {
  const shape = dataset.shape ?? [];
  const ids = numberAttribute(dataset, "_Netcdf4Coordinates");
  return shape.map((_, axis) => {
    const attached = "DIMENSION_LIST" in dataset.attrs ? dataset.get_attached_scales(axis) : [];
    if (attached.length > 0) return attached[0].replace(/^\//, "");
    const byId = ids && dimensions.find((dimension) => dimension.id === ids[axis]);
    if (byId) return byId.name;
    if (shape.length === 1 && dimensions.some((dimension) => dimension.name === name)) return name;
    // A plain HDF5 dataset without scales: name the axis by its size, as netCDF-C does.
    return `phony_dim_${shape[axis]}`;
  });
}

/**
 * The end-of-file address the HDF5 superblock records (format spec §II.A), so a cut download is
 * is named as truncated, which HDF5 alone would report only as a failed read.
 * @param {Uint8Array} head the file's first bytes
 * @returns {number | null} null for superblock versions this check does not know
 */
function superblockEndByte(head) {
  const view = new DataView(head.buffer, head.byteOffset, head.byteLength);
  const version = head[8];
  if (version > 3) return null;
  // The end-of-file address is the third address in every version; what precedes the addresses differs.
  const [offsetSizeAt, addressesAt] = version <= 1 ? [13, version === 0 ? 24 : 28] : [9, 12];
  const offsetBytes = head[offsetSizeAt];
  if (offsetBytes !== 4 && offsetBytes !== 8) return null;
  const at = addressesAt + 2 * offsetBytes;
  if (at + offsetBytes > head.byteLength) return null;
  return offsetBytes === 8 ? Number(view.getBigUint64(at, true)) : view.getUint32(at, true);
}

/**
 * @param {string} path
 */
async function checkNotTruncated(path) {
  const handle = await open(path, "r");
  try {
    const fileBytes = (await handle.stat()).size;
    const head = new Uint8Array(Math.min(96, fileBytes));
    await handle.read(head, 0, head.length, 0);
    const endByte = superblockEndByte(head);
    if (endByte !== null && endByte > fileBytes) {
      throw new DataError(
        path,
        `truncated: the HDF5 superblock records ${endByte} bytes but the file has ${fileBytes}`,
      );
    }
  } finally {
    await handle.close();
  }
}

/**
 * Opens a NetCDF4 (HDF5) file. Only the root group is read; NetCDF4 files from ERA5, NCEP and
 * netCDF-C's classic model keep everything there.
 * @param {string} path
 * @returns {Promise<import("./types.js").RawFile>}
 */
export async function openNetCDF4InThisThread(path) {
  await checkNotTruncated(path);
  await h5wasm.ready;
  const file = new h5wasm.File(path, "r");
  // h5wasm does not throw when HDF5 fails to open a file; it hands back a negative id.
  if (file.file_id < 0n) throw new DataError(path, "HDF5 could not open it: not a readable HDF5/NetCDF4 file");
  try {
    return describe(path, file);
  } catch (error) {
    file.close();
    throw asDataError(path, error);
  }
}

/**
 * HDF5 (through h5wasm) throws plain errors on a corrupted file; they are the file's fault, not a bug of the tool.
 * @param {string} path
 * @param {unknown} error
 */
function asDataError(path, error) {
  if (error instanceof DataError) return error;
  const message = error instanceof Error ? error.message.replace(/^error - /, "") : String(error);
  return new DataError(path, `corrupted NetCDF4/HDF5 file (HDF5: ${message})`, { cause: error });
}

/**
 * @param {string} path
 * @param {import("h5wasm").File} file
 * @returns {import("./types.js").RawFile}
 */
function describe(path, file) {
  /** @type {[string, import("h5wasm").Dataset][]} */
  const datasets = [];
  for (const name of file.keys()) {
    const entity = file.get(name);
    if (entity instanceof h5wasm.Dataset) datasets.push([name, entity]);
  }
  const scales = scaleDimensions(datasets);
  const dimensionOnly = new Set(scales.filter((scale) => !scale.isVariable).map((scale) => scale.name));
  /** @type {Map<string, import("./types.js").Dimension>} */
  const dimensions = new Map(scales.map((s) => [s.name, { name: s.name, size: s.size, unlimited: s.unlimited }]));
  /** @type {import("./types.js").Variable[]} */
  const variables = [];
  /** @type {Map<string, import("h5wasm").Dataset>} */
  const byName = new Map();
  for (const [name, dataset] of datasets) {
    const type = netcdfType(dataset.metadata);
    // Compound, enum and opaque types have no place in the gridded data this tool reads.
    if (dimensionOnly.has(name) || type === null) continue;
    const shape = dataset.shape ?? [];
    const names = datasetDimensionNames(name, dataset, scales);
    names.forEach((dimensionName, axis) => {
      const known = dimensions.get(dimensionName);
      // An unlimited dimension's scale can lag behind the variables that grew along it.
      if (!known) dimensions.set(dimensionName, { name: dimensionName, size: shape[axis], unlimited: false });
      else known.size = Math.max(known.size, shape[axis]);
    });
    variables.push({ name, dimensions: names, shape, type, attributes: userAttributes(dataset) });
    byName.set(name, dataset);
  }
  return {
    path,
    format: "netcdf4",
    dimensions: [...dimensions.values()],
    globalAttributes: userAttributes(file),
    variables,
    readSlab: async (variable, start, count) => {
      try {
        return readSlab(/** @type {import("h5wasm").Dataset} */ (byName.get(variable.name)), variable, start, count);
      } catch (error) {
        throw asDataError(path, error);
      }
    },
    close: async () => {
      file.close();
    },
  };
}

/**
 * @param {import("h5wasm").Dataset} dataset
 * @param {import("./types.js").Variable} variable
 * @param {number[]} start
 * @param {number[]} count
 * @returns {import("./types.js").TypedArray}
 */
function readSlab(dataset, variable, start, count) {
  const ArrayType = ARRAY_TYPES[variable.type];
  if (count.some((n) => n === 0)) return new ArrayType(0);
  // HDF5 refuses a hyperslab selection on a scalar dataspace; read the one value instead.
  const data = variable.shape.length === 0 ? dataset.value : dataset.slice(start.map((s, i) => [s, s + count[i]]));
  if (ArrayBuffer.isView(data)) return /** @type {import("./types.js").TypedArray} */ (data);
  // NC_CHAR arrives as one-character strings.
  if (Array.isArray(data)) return new TextEncoder().encode(data.join(""));
  const out = new ArrayType(1);
  const isBig = out instanceof BigInt64Array || out instanceof BigUint64Array;
  out[0] = isBig ? (typeof data === "bigint" ? data : BigInt(Number(data))) : Number(data);
  return out;
}
