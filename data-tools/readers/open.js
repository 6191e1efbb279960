// @ts-check
// The one entry point for reading input: recognises the format (a Zarr folder or URL, else the magic bytes),
// hands the input to the matching back end, and adds what every format shares: slab checks and CF decoding.
import { open, stat } from "node:fs/promises";
import { DataError } from "../errors.js";
import { decodeToFloat32, decodeToFloat64, decodingOf } from "./cf.js";
import { conversionHint, openGRIB2 } from "./grib2.js";
import { openNetCDF3 } from "./netcdf3.js";
import { openNetCDF4 } from "./netcdf4.js";
import { openZarr } from "./zarr.js";
import { isRemote } from "./zarr-store.js";

const HDF5_SIGNATURE = [0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a];

/**
 * Names the format from the first 8 bytes of a file.
 * @param {Uint8Array} head
 * @returns {"netcdf3" | "netcdf4" | "grib1" | "grib2" | null}
 */
function sniff(head) {
  const isCDF = head[0] === 0x43 && head[1] === 0x44 && head[2] === 0x46;
  if (isCDF && (head[3] === 1 || head[3] === 2 || head[3] === 5)) return "netcdf3";
  if (HDF5_SIGNATURE.every((byte, index) => head[index] === byte)) return "netcdf4";
  // "GRIB", then the edition number in byte 8.
  if (String.fromCharCode(...head.subarray(0, 4)) === "GRIB" && (head[7] === 1 || head[7] === 2)) {
    return head[7] === 2 ? "grib2" : "grib1";
  }
  return null;
}

/**
 * The first bytes as text a user can recognise ("PK\x03\x04", "<!DOCTYPE").
 * @param {Uint8Array} head
 */
function describeBytes(head) {
  const printable = (/** @type {number} */ byte) => byte >= 0x20 && byte < 0x7f && byte !== 0x22 && byte !== 0x5c;
  const text = Array.from(head, (byte) =>
    printable(byte) ? String.fromCharCode(byte) : `\\x${byte.toString(16).padStart(2, "0")}`,
  );
  return `"${text.join("")}"`;
}

/**
 * @param {string} path
 * @returns {Promise<import("node:fs").Stats>}
 */
async function statInput(path) {
  try {
    return await stat(path);
  } catch (error) {
    const code = error && typeof error === "object" && "code" in error ? error.code : "";
    throw new DataError(path, code === "ENOENT" ? "no such file or folder" : `cannot be read (${code || error})`);
  }
}

/**
 * @param {string} path
 * @param {number} size
 * @returns {Promise<Uint8Array>}
 */
async function readHead(path, size) {
  if (size === 0) throw new DataError(path, "is empty (0 bytes), not a NetCDF file");
  const handle = await open(path, "r");
  try {
    const head = new Uint8Array(Math.min(8, size));
    await handle.read(head, 0, head.length, 0);
    return head;
  } finally {
    await handle.close();
  }
}

/**
 * Checks a hyperslab against a variable's shape and fills in the defaults (the whole variable).
 * @param {string} path
 * @param {import("./types.js").Variable} variable
 * @param {number[] | undefined} start
 * @param {number[] | undefined} count
 * @returns {[number[], number[]]}
 */
function checkSlab(path, variable, start, count) {
  const { shape } = variable;
  const fullStart = start ?? shape.map(() => 0);
  const fullCount = count ?? shape.map((size, axis) => size - fullStart[axis]);
  const fits =
    fullStart.length === shape.length &&
    fullCount.length === shape.length &&
    shape.every((size, axis) => {
      const [first, length] = [fullStart[axis], fullCount[axis]];
      return Number.isInteger(first) && Number.isInteger(length) && first >= 0 && length >= 0 && first + length <= size;
    });
  if (!fits) {
    throw new DataError(
      path,
      `variable "${variable.name}": start [${fullStart}] count [${fullCount}] is outside its shape [${shape}] (${variable.dimensions.join(", ")})`,
    );
  }
  return [fullStart, fullCount];
}

/**
 * Opens a NetCDF file of any supported format: NetCDF3 classic (`CDF\x01`), 64-bit offset
 * (`CDF\x02`), 64-bit data / CDF-5 (`CDF\x05`) and NetCDF4 (HDF5), and Zarr v2 or v3 stores (a folder or
 * an http(s) URL), which read as the NetCDF file xarray would have written. Reads only the header; data is
 * read per hyperslab. Close the file when done.
 *
 * @example
 * const file = await openNetCDF("era5.nc");
 * const u = await file.read("u", [0, 0, 0, 0], [1, 1, 181, 360]); // one level of one time step
 * await file.close();
 *
 * @param {string} path
 * @returns {Promise<import("./types.js").NetCDFFile>}
 * @throws {DataError} when the file is missing, empty, not NetCDF, or its header is broken or truncated
 */
export async function openNetCDF(path) {
  const raw = await openBackEnd(path);
  const byName = new Map(raw.variables.map((variable) => [variable.name, variable]));

  /** @param {string} name */
  const variableNamed = (name) => {
    const variable = byName.get(name);
    if (!variable) {
      throw new DataError(path, `no variable "${name}" (the file has: ${[...byName.keys()].join(", ")})`);
    }
    return variable;
  };
  /** @param {string} name @param {number[]} [start] @param {number[]} [count] */
  const readRaw = async (name, start, count) => {
    const variable = variableNamed(name);
    if (variable.type === "string") {
      throw new DataError(path, `variable "${name}" holds strings, not numbers`);
    }
    const [fullStart, fullCount] = checkSlab(path, variable, start, count);
    return raw.readSlab(variable, fullStart, fullCount);
  };
  /** @param {string} name @param {number[]} [start] @param {number[]} [count] */
  const read = async (name, start, count) => {
    // readRaw returns a fresh array, which decodeToFloat32 may decode in place.
    const values = await readRaw(name, start, count);
    return decodeToFloat32(values, decodingOf(variableNamed(name).attributes));
  };
  /** @param {string} name */
  const readCoordinate = async (name) => {
    const variable = variableNamed(name);
    if (variable.shape.length !== 1) {
      throw new DataError(path, `variable "${name}" has ${variable.shape.length} dimensions; a coordinate has 1`);
    }
    return decodeToFloat64(await readRaw(name), decodingOf(variable.attributes));
  };
  const stats = "stats" in raw ? /** @type {{ bytes: number }} */ (raw.stats) : undefined;
  return {
    path,
    format: raw.format,
    bytesRead: stats && (() => stats.bytes),
    dimensions: raw.dimensions,
    globalAttributes: raw.globalAttributes,
    variables: raw.variables,
    readRaw,
    read,
    readCoordinate,
    close: raw.close,
  };
}

/**
 * The back end for an input: Zarr for a folder or an http(s) URL, else the NetCDF format its first bytes name.
 * @param {string} path
 * @returns {Promise<import("./types.js").RawFile>}
 */
async function openBackEnd(path) {
  if (isRemote(path)) return openZarr(path);
  const info = await statInput(path);
  if (info.isDirectory()) return openZarr(path);
  const head = await readHead(path, info.size);
  const format = sniff(head);
  if (format === null) {
    throw new DataError(path, `not a NetCDF or HDF5 file (starts with ${describeBytes(head)})`);
  }
  if (format === "grib1") throw new DataError(path, `is GRIB edition 1, which is not read: ${conversionHint(path)}`);
  if (format === "grib2") return openGRIB2(path);
  return format === "netcdf3" ? openNetCDF3(path) : openNetCDF4(path);
}
