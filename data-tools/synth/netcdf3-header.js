// @ts-check
// The byte layout of a NetCDF classic file (Unidata's "NetCDF Classic Format
// Specification"): the header grammar, where each variable's data begins, and
// the big-endian encoding of values.
import { NC_TYPES, checkSchema, isRecordVariable, toTypedArray, valuesPerSlab } from "./netcdf-schema.js";

/**
 * @typedef {import("./netcdf-schema.js").NcSchema} NcSchema
 * @typedef {import("./netcdf-schema.js").NcType} NcType
 * @typedef {import("./netcdf-schema.js").NcData} NcData
 * @typedef {import("./netcdf-schema.js").NcAttribute} NcAttribute
 */

/**
 * Where one variable lives in the file.
 * @typedef {object} VariableLayout
 * @property {string} name
 * @property {NcType} type
 * @property {boolean} isRecord
 * @property {number} valueCount values per variable (fixed) or per record (record variable)
 * @property {number} slabBytes bytes the values take with their padding
 * @property {number} beginBytes offset of the data (of record 0 for a record variable)
 */

const NC_DIMENSION = 0x0a;
const NC_VARIABLE = 0x0b;
const NC_ATTRIBUTE = 0x0c;
const MAX_INT32 = 2 ** 31 - 1;
/** vsize is an unsigned 32-bit field; larger variables record 2³²−1 and readers compute the size. */
const MAX_VSIZE = 2 ** 32 - 4;
const VSIZE_OVERFLOW = 2 ** 32 - 1;

/** Bytes per value, indexed like NC_TYPES. */
const TYPE_BYTES = [1, 1, 2, 4, 4, 8];

/**
 * Bytes per value of a NetCDF type.
 * @param {NcType} type
 */
function typeSize(type) {
  return TYPE_BYTES[NC_TYPES.indexOf(type)];
}

/** @param {number} bytes */
const padTo4 = (bytes) => (bytes + 3) & ~3;

/**
 * Encodes `count` values of a type big-endian, unpadded.
 * @param {NcType} type
 * @param {NcData} data
 * @param {number} count how many values the slot holds
 * @param {string} name for messages
 * @returns {Buffer}
 */
export function encodeValues(type, data, count, name) {
  if (type === "char") {
    const bytes = typeof data === "string" ? Buffer.from(data, "utf8") : Buffer.from(Uint8Array.from(data));
    if (bytes.length > count) throw new RangeError(`${name}: ${bytes.length} characters do not fit in ${count}`);
    return Buffer.concat([bytes], count);
  }
  if (typeof data === "string") throw new TypeError(`${name}: a ${type} variable takes numbers, not a string`);
  const values = toTypedArray(type, data, count, name);
  const bytes = Buffer.from(values.buffer.slice(values.byteOffset, values.byteOffset + values.byteLength));
  if (values.BYTES_PER_ELEMENT === 2) bytes.swap16();
  else if (values.BYTES_PER_ELEMENT === 4) bytes.swap32();
  else if (values.BYTES_PER_ELEMENT === 8) bytes.swap64();
  return bytes;
}

/** Appends header fields to a growing list of chunks. */
class HeaderBuilder {
  constructor() {
    /** @type {Buffer[]} */
    this.chunks = [];
    this.length = 0;
  }
  /** @param {Buffer} chunk */
  push(chunk) {
    this.chunks.push(chunk);
    this.length += chunk.length;
  }
  /** @param {number} value */
  int32(value) {
    const chunk = Buffer.alloc(4);
    chunk.writeInt32BE(value);
    this.push(chunk);
  }
  /** @param {number} value */
  uint32(value) {
    const chunk = Buffer.alloc(4);
    chunk.writeUInt32BE(value);
    this.push(chunk);
  }
  /** @param {number} value */
  int64(value) {
    const chunk = Buffer.alloc(8);
    chunk.writeBigInt64BE(BigInt(value));
    this.push(chunk);
  }
  /** @param {string} name NFC-normalised, as the specification asks */
  name(name) {
    const bytes = Buffer.from(name.normalize("NFC"), "utf8");
    this.int32(bytes.length);
    this.push(Buffer.concat([bytes], padTo4(bytes.length)));
  }
  /** @param {NcAttribute[] | undefined} attributes */
  attributes(attributes) {
    if (!attributes || attributes.length === 0) return this.absent();
    this.int32(NC_ATTRIBUTE);
    this.int32(attributes.length);
    for (const attribute of attributes) {
      const { type, value } = attribute;
      const data = typeof value === "number" ? [value] : value;
      const count = typeof data === "string" ? Buffer.byteLength(data, "utf8") : data.length;
      const bytes = encodeValues(type, data, count, attribute.name);
      this.name(attribute.name);
      this.int32(NC_TYPES.indexOf(type) + 1);
      this.int32(count);
      this.push(Buffer.concat([bytes], padTo4(bytes.length)));
    }
  }
  absent() {
    this.int32(0);
    this.int32(0);
  }
}

/**
 * Lays out the variables: fixed ones one after another from the end of the
 * header, then the records, each record holding one slab of every record
 * variable. With a single record variable the records are not padded, as
 * netCDF-C does it (the header's vsize stays padded).
 * @param {NcSchema} schema
 * @param {number} headerBytes
 */
function layOut(schema, headerBytes) {
  const recordVariables = schema.variables.filter((variable) => isRecordVariable(schema, variable));
  let offset = headerBytes;
  /** @type {(VariableLayout & { vsize: number })[]} */
  const layout = schema.variables.map((variable) => {
    const valueCount = valuesPerSlab(schema, variable);
    const vsize = padTo4(valueCount * typeSize(variable.type));
    const isRecord = recordVariables.includes(variable);
    const slabBytes = isRecord && recordVariables.length === 1 ? valueCount * typeSize(variable.type) : vsize;
    return { name: variable.name, type: variable.type, isRecord, valueCount, slabBytes, vsize, beginBytes: 0 };
  });
  for (const entry of layout.filter((candidate) => !candidate.isRecord)) {
    entry.beginBytes = offset;
    offset += entry.vsize;
  }
  let recordSizeBytes = 0;
  for (const entry of layout.filter((candidate) => candidate.isRecord)) {
    entry.beginBytes = offset + recordSizeBytes;
    recordSizeBytes += entry.slabBytes;
  }
  return { layout, recordSizeBytes };
}

/**
 * Encodes the header with the number of records set to 0 (the writer patches
 * it when it closes) and returns where every variable's data goes.
 * @param {NcSchema} schema
 * @param {"classic" | "64bit-offset"} format
 * @returns {{ bytes: Buffer, layout: VariableLayout[], recordSizeBytes: number, numrecsOffset: number }}
 */
export function encodeHeader(schema, format) {
  checkSchema(schema);
  const wide = format === "64bit-offset";
  if (!wide && format !== "classic") throw new Error(`unknown NetCDF3 format ${format}`);
  // Every field has a fixed width, so the header's length does not depend on the offsets in it.
  const sizing = buildHeader(schema, wide, null);
  const { layout, recordSizeBytes } = layOut(schema, sizing.length);
  for (const entry of layout) {
    if (!wide && entry.beginBytes > MAX_INT32) {
      throw new RangeError(`${entry.name} starts past 2 GiB, beyond NetCDF3 classic; use the 64-bit offset format`);
    }
  }
  const builder = buildHeader(schema, wide, layout);
  return { bytes: Buffer.concat(builder.chunks), layout, recordSizeBytes, numrecsOffset: 4 };
}

/**
 * @param {NcSchema} schema
 * @param {boolean} wide 64-bit offsets
 * @param {(VariableLayout & { vsize: number })[] | null} layout null while sizing
 */
function buildHeader(schema, wide, layout) {
  const builder = new HeaderBuilder();
  builder.push(Buffer.from([0x43, 0x44, 0x46, wide ? 2 : 1]));
  builder.int32(0);
  if (schema.dimensions.length === 0) builder.absent();
  else {
    builder.int32(NC_DIMENSION);
    builder.int32(schema.dimensions.length);
    for (const dimension of schema.dimensions) {
      builder.name(dimension.name);
      builder.int32(dimension.size ?? 0);
    }
  }
  builder.attributes(schema.attributes);
  if (schema.variables.length === 0) builder.absent();
  else {
    builder.int32(NC_VARIABLE);
    builder.int32(schema.variables.length);
    schema.variables.forEach((variable, index) => {
      builder.name(variable.name);
      builder.int32(variable.dimensions.length);
      for (const name of variable.dimensions) {
        builder.int32(schema.dimensions.findIndex((dimension) => dimension.name === name));
      }
      builder.attributes(variable.attributes);
      builder.int32(NC_TYPES.indexOf(variable.type) + 1);
      const entry = layout?.[index];
      builder.uint32(entry && entry.vsize > MAX_VSIZE ? VSIZE_OVERFLOW : (entry?.vsize ?? 0));
      if (wide) builder.int64(entry?.beginBytes ?? 0);
      else builder.int32(entry?.beginBytes ?? 0);
    });
  }
  return builder;
}
