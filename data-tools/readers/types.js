// @ts-check
// The one shape every NetCDF reader returns, whatever the format on disk.
// Types only: this module exports no values.

/**
 * The stored element type of a variable, in netCDF's names.
 * @typedef {"byte" | "ubyte" | "char" | "short" | "ushort" | "int" | "uint" | "int64" | "uint64" | "float" | "double" | "string"} NetCDFType
 */

/**
 * An attribute value: text, one number, or a vector of numbers (64-bit integers are converted to
 * numbers, exact up to 2^53).
 * @typedef {string | number | number[]} AttributeValue
 */

/**
 * @typedef {object} Dimension
 * @property {string} name
 * @property {number} size current length (for an unlimited dimension, the number of records written)
 * @property {boolean} unlimited
 */

/**
 * @typedef {object} Variable
 * @property {string} name
 * @property {string[]} dimensions dimension names, slowest-varying first
 * @property {number[]} shape the size of each dimension; `[]` for a scalar
 * @property {NetCDFType} type
 * @property {Record<string, AttributeValue>} attributes
 */

/**
 * Any typed array a raw read can return.
 * @typedef {Int8Array | Uint8Array | Int16Array | Uint16Array | Int32Array | Uint32Array | BigInt64Array | BigUint64Array | Float32Array | Float64Array} TypedArray
 */

/**
 * What a format back end provides: the metadata and raw hyperslab reads. `start`/`count` reach it
 * already checked against the variable's shape.
 * @typedef {object} RawFile
 * @property {string} path
 * @property {"netcdf3-classic" | "netcdf3-64bit-offset" | "netcdf3-64bit-data" | "netcdf4" | "zarr-v2" | "zarr-v3" | "grib2"} format
 * @property {Dimension[]} dimensions
 * @property {Record<string, AttributeValue>} globalAttributes
 * @property {Variable[]} variables
 * @property {(variable: Variable, start: number[], count: number[]) => Promise<TypedArray>} readSlab
 * @property {() => Promise<void>} close
 */

/**
 * An open NetCDF file (NetCDF3 classic, 64-bit offset, CDF5 or NetCDF4/HDF5).
 *
 * Reads take a hyperslab: `start` and `count` have one entry per dimension of the variable and the
 * values come back in C order (last dimension fastest). Omitting both reads the whole variable.
 * Memory is bounded by the slab asked for.
 *
 * @typedef {object} NetCDFFile
 * @property {string} path as the caller named it
 * @property {RawFile["format"]} format
 * @property {Dimension[]} dimensions
 * @property {Record<string, AttributeValue>} globalAttributes
 * @property {Variable[]} variables
 * @property {(name: string, start?: number[], count?: number[]) => Promise<TypedArray>} readRaw
 *   the stored values, undecoded
 * @property {(name: string, start?: number[], count?: number[]) => Promise<Float32Array>} read
 *   CF-decoded values: fill, missing and out-of-valid-range values become NaN, then packing
 *   (`scale_factor`, `add_offset`) is applied
 * @property {(name: string) => Promise<Float64Array>} readCoordinate
 *   a whole 1-D variable, packed values decoded, in float64 (int64 seconds stay exact)
 * @property {() => number} [bytesRead] for a Zarr store, the chunk and metadata bytes read so far
 *   (a NetCDF file's input is its size)
 * @property {() => Promise<void>} close
 */

export {};
