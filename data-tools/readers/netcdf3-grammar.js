// @ts-check
// The NetCDF3 file format's grammar (classic CDF-1, 64-bit offset CDF-2, 64-bit data CDF-5), after
// https://docs.unidata.ucar.edu/netcdf-c/current/file_format_specifications.html: the magic and version
// byte, the list tags, the type codes and sizes, the width of counts and offsets, and the 4-byte padding.
// The header reader (readers/netcdf3-header.js) and the sample's writer (synth/netcdf3-header.js) both
// take them from here, so what we write and what we read cannot drift apart.

/** "CDF": the first three bytes of every NetCDF3 file; the fourth is the version. */
export const MAGIC = Object.freeze([0x43, 0x44, 0x46]);

/** The version byte: CDF-1 (32-bit offsets), CDF-2 (64-bit offsets), CDF-5 (64-bit offsets and counts). */
export const VERSION = Object.freeze({ CLASSIC: 1, OFFSET_64BIT: 2, DATA_64BIT: 5 });

/** @typedef {1 | 2 | 5} NetCDF3Version */

/** Where numrecs sits: right after the magic and the version byte. */
export const NUMRECS_OFFSET_BYTES = MAGIC.length + 1;

/** numrecs of a file still being streamed: the reader counts the records from the file's size. */
export const NUMRECS_STREAMING = -1;

/** The tags that open the header's three lists; ABSENT, with a count of 0, stands for an empty list. */
export const TAG = Object.freeze({ ABSENT: 0, DIMENSION: 0x0a, VARIABLE: 0x0b, ATTRIBUTE: 0x0c });

/** The types by nc_type code, which is the index + 1: the first six are the classic ones, the rest CDF-5's. */
export const TYPE_NAMES = /** @type {const} */ ([
  "byte",
  "char",
  "short",
  "int",
  "float",
  "double",
  "ubyte",
  "ushort",
  "uint",
  "int64",
  "uint64",
]);

/** @typedef {typeof TYPE_NAMES[number]} NetCDF3Type */

/** Bytes per value of each type. */
export const TYPE_SIZE_BYTES = /** @type {Readonly<Record<NetCDF3Type, number>>} */ (
  Object.freeze({
    byte: 1,
    char: 1,
    short: 2,
    int: 4,
    float: 4,
    double: 8,
    ubyte: 1,
    ushort: 2,
    uint: 4,
    int64: 8,
    uint64: 8,
  })
);

/**
 * The nc_type code of a type, as the header stores it.
 * @param {NetCDF3Type} type
 * @example typeCode("short") // 3
 */
export function typeCode(type) {
  return TYPE_NAMES.indexOf(type) + 1;
}

/**
 * The type of an nc_type code read from a header.
 * @param {number} code
 * @returns {NetCDF3Type}
 * @throws {Error} naming the code when the format has no such type
 */
export function typeName(code) {
  const name = TYPE_NAMES[code - 1];
  if (name === undefined) throw new Error(`unknown nc_type ${code}`);
  return name;
}

/**
 * Bytes of the count fields (list lengths, name lengths, dimension lengths, ranks, ids, vsize): only CDF-5
 * widens them to 64 bits.
 * @param {NetCDF3Version} version
 */
export function countBytes(version) {
  return version === VERSION.DATA_64BIT ? 8 : 4;
}

/**
 * Bytes of a variable's begin offset: 32 bits in the classic format, 64 in the others.
 * @param {NetCDF3Version} version
 */
export function offsetBytes(version) {
  return version === VERSION.CLASSIC ? 4 : 8;
}

/**
 * vsize, a variable's padded size, is an unsigned 32-bit field even where offsets are 64-bit; a larger variable
 * records this value and readers compute its size from the dimensions.
 */
export const VSIZE_OVERFLOW = 2 ** 32 - 1;

/**
 * Names, attribute values, variables and record slabs are padded with zero bytes to a multiple of this (all but the
 * records of a lone record variable, which netCDF-C packs).
 */
export const ALIGNMENT_BYTES = 4;

/**
 * `byteCount` rounded up to the alignment. Arithmetic, not a bit mask, so that it holds past 2 GiB.
 * @param {number} byteCount a whole number ≥ 0
 * @example padTo4(6) // 8
 */
export function padTo4(byteCount) {
  return byteCount + ((ALIGNMENT_BYTES - (byteCount % ALIGNMENT_BYTES)) % ALIGNMENT_BYTES);
}
