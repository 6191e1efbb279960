// @ts-check
// Parser for the header of NetCDF3 files (classic CDF-1, 64-bit offset CDF-2, 64-bit data CDF-5),
// following https://docs.unidata.ucar.edu/netcdf-c/current/file_format_specifications.html.
// netcdfjs 4 is not used here because it rejects 64-bit offsets past 4 GiB, decodes NC_BYTE
// attributes as unsigned and does not know CDF-5; the grammar is short enough to own, and lives in
// netcdf3-grammar.js, shared with the sample's writer.
import {
  NUMRECS_OFFSET_BYTES,
  NUMRECS_STREAMING,
  TAG,
  TYPE_SIZE_BYTES,
  VERSION,
  countBytes,
  offsetBytes,
  padTo4,
  typeName,
} from "./netcdf3-grammar.js";

/** @typedef {import("./netcdf3-grammar.js").NetCDF3Type} NetCDF3Type */

/** Thrown when the header runs past the bytes read so far; the caller reads more and retries. */
export class HeaderNeedsMoreBytes extends Error {}

/**
 * @typedef {object} Header3Variable
 * @property {string} name
 * @property {number[]} dimensionIds
 * @property {Record<string, import("./types.js").AttributeValue>} attributes
 * @property {NetCDF3Type} type
 * @property {number} beginByte file offset of the variable's first value
 */

/**
 * @typedef {object} Header3
 * @property {import("./netcdf3-grammar.js").NetCDF3Version} version
 * @property {number | null} recordCount null when the file is being streamed (numrecs = -1)
 * @property {{ name: string, size: number }[]} dimensions size 0 marks the record dimension
 * @property {Record<string, import("./types.js").AttributeValue>} globalAttributes
 * @property {Header3Variable[]} variables
 */

/** Reads big-endian header fields from a prefix of the file. */
class Cursor {
  /**
   * @param {Uint8Array} bytes
   * @param {import("./netcdf3-grammar.js").NetCDF3Version} version
   */
  constructor(bytes, version) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.bytes = bytes;
    this.version = version;
    this.offset = NUMRECS_OFFSET_BYTES;
  }

  /** @param {number} byteCount */
  need(byteCount) {
    if (this.offset + byteCount > this.bytes.byteLength) throw new HeaderNeedsMoreBytes();
  }

  int32() {
    this.need(4);
    const value = this.view.getInt32(this.offset);
    this.offset += 4;
    return value;
  }

  int64() {
    this.need(8);
    const value = this.view.getBigInt64(this.offset);
    this.offset += 8;
    if (value > BigInt(Number.MAX_SAFE_INTEGER)) throw new Error(`a 64-bit header field is too large (${value})`);
    return Number(value);
  }

  /** Element counts and dimension lengths: 32-bit except in CDF-5. */
  count() {
    return countBytes(this.version) === 8 ? this.int64() : this.int32();
  }

  /** Variable offsets: 32-bit only in the classic format. */
  offsetField() {
    return offsetBytes(this.version) === 4 ? this.int32() : this.int64();
  }

  /** @param {number} byteCount */
  take(byteCount) {
    this.need(byteCount);
    const slice = this.bytes.subarray(this.offset, this.offset + byteCount);
    this.offset += padTo4(byteCount);
    return slice;
  }

  name() {
    return new TextDecoder().decode(this.take(this.count()));
  }
}

/**
 * @param {Cursor} cursor
 * @param {number} expectedTag
 * @param {string} what
 */
function listLength(cursor, expectedTag, what) {
  const tag = cursor.int32();
  const length = cursor.count();
  if (tag === TAG.ABSENT && length === 0) return 0;
  if (tag !== expectedTag) throw new Error(`bad tag ${tag} where the ${what} list should start`);
  return length;
}

/**
 * @param {Cursor} cursor
 * @returns {import("./types.js").AttributeValue}
 */
function attributeValue(cursor) {
  const type = typeName(cursor.int32());
  const length = cursor.count();
  const bytes = cursor.take(length * TYPE_SIZE_BYTES[type]);
  if (type === "char") return new TextDecoder().decode(bytes).replace(/\0+$/, "");
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const size = TYPE_SIZE_BYTES[type];
  const getters = {
    byte: (/** @type {number} */ at) => view.getInt8(at),
    ubyte: (/** @type {number} */ at) => view.getUint8(at),
    short: (/** @type {number} */ at) => view.getInt16(at),
    ushort: (/** @type {number} */ at) => view.getUint16(at),
    int: (/** @type {number} */ at) => view.getInt32(at),
    uint: (/** @type {number} */ at) => view.getUint32(at),
    int64: (/** @type {number} */ at) => Number(view.getBigInt64(at)),
    uint64: (/** @type {number} */ at) => Number(view.getBigUint64(at)),
    float: (/** @type {number} */ at) => view.getFloat32(at),
    double: (/** @type {number} */ at) => view.getFloat64(at),
  };
  const values = Array.from({ length }, (_, index) => getters[type](index * size));
  return values.length === 1 ? values[0] : values;
}

/** @param {Cursor} cursor */
function attributeList(cursor) {
  /** @type {Record<string, import("./types.js").AttributeValue>} */
  const attributes = {};
  const length = listLength(cursor, TAG.ATTRIBUTE, "attribute");
  for (let index = 0; index < length; index++) {
    const name = cursor.name();
    attributes[name] = attributeValue(cursor);
  }
  return attributes;
}

/**
 * @param {Cursor} cursor
 * @returns {Header3Variable}
 */
function variable(cursor) {
  const name = cursor.name();
  const rank = cursor.count();
  const dimensionIds = Array.from({ length: rank }, () => cursor.count());
  const attributes = attributeList(cursor);
  const type = typeName(cursor.int32());
  // vsize is ignored: it saturates for variables over 4 GiB, and the reader recomputes it.
  cursor.count();
  const beginByte = cursor.offsetField();
  return { name, dimensionIds, attributes, type, beginByte };
}

/**
 * Parses a NetCDF3 header from the first bytes of the file.
 * @param {Uint8Array} bytes a prefix of the file, long enough to hold the header
 * @returns {Header3}
 * @throws {HeaderNeedsMoreBytes} when `bytes` ends inside the header
 * @throws {Error} with the reason when the header is malformed
 */
export function parseHeader3(bytes) {
  const version = bytes[NUMRECS_OFFSET_BYTES - 1];
  if (version !== VERSION.CLASSIC && version !== VERSION.OFFSET_64BIT && version !== VERSION.DATA_64BIT) {
    throw new Error(`unknown NetCDF3 version byte ${version}`);
  }
  const cursor = new Cursor(bytes, version);
  const numrecs = cursor.count();
  const dimensions = [];
  const dimensionCount = listLength(cursor, TAG.DIMENSION, "dimension");
  for (let index = 0; index < dimensionCount; index++) {
    dimensions.push({ name: cursor.name(), size: cursor.count() });
  }
  const globalAttributes = attributeList(cursor);
  const variables = [];
  const variableCount = listLength(cursor, TAG.VARIABLE, "variable");
  for (let index = 0; index < variableCount; index++) variables.push(variable(cursor));
  for (const entry of variables) {
    const bad = entry.dimensionIds.find((id) => id < 0 || id >= dimensions.length);
    if (bad !== undefined) throw new Error(`variable "${entry.name}" uses dimension id ${bad}, which does not exist`);
  }
  return {
    version,
    recordCount: numrecs === NUMRECS_STREAMING ? null : numrecs,
    dimensions,
    globalAttributes,
    variables,
  };
}
