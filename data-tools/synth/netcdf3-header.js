// @ts-check
// The byte layout of a NetCDF classic file (Unidata's "NetCDF Classic Format
// Specification"): the header grammar, where each variable's data begins, and
// the big-endian encoding of values. The grammar's constants are the reader's
// (readers/netcdf3-grammar.js), so the files we write are the files we read.
import {
  MAGIC,
  NUMRECS_OFFSET_BYTES,
  TAG,
  TYPE_SIZE_BYTES,
  VERSION,
  VSIZE_OVERFLOW,
  offsetBytes,
  padTo4,
  typeCode,
} from "../readers/netcdf3-grammar.js";
import { checkSchema, isRecordVariable, toTypedArray, valuesPerSlab } from "./netcdf-schema.js";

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

/** The classic format's begin offsets are signed 32-bit. */
const MAX_INT32 = 2 ** 31 - 1;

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
    this.int32(TAG.ATTRIBUTE);
    this.int32(attributes.length);
    for (const attribute of attributes) {
      const { type, value } = attribute;
      const data = typeof value === "number" ? [value] : value;
      const count = typeof data === "string" ? Buffer.byteLength(data, "utf8") : data.length;
      const bytes = encodeValues(type, data, count, attribute.name);
      this.name(attribute.name);
      this.int32(typeCode(type));
      this.int32(count);
      this.push(Buffer.concat([bytes], padTo4(bytes.length)));
    }
  }
  absent() {
    this.int32(TAG.ABSENT);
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
    const vsize = padTo4(valueCount * TYPE_SIZE_BYTES[variable.type]);
    const isRecord = recordVariables.includes(variable);
    const slabBytes = isRecord && recordVariables.length === 1 ? valueCount * TYPE_SIZE_BYTES[variable.type] : vsize;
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
  if (format !== "classic" && format !== "64bit-offset") throw new Error(`unknown NetCDF3 format ${format}`);
  const version = format === "classic" ? VERSION.CLASSIC : VERSION.OFFSET_64BIT;
  // Every field has a fixed width, so the header's length does not depend on the offsets in it.
  const sizing = buildHeader(schema, version, null);
  const { layout, recordSizeBytes } = layOut(schema, sizing.length);
  for (const entry of layout) {
    if (offsetBytes(version) === 4 && entry.beginBytes > MAX_INT32) {
      throw new RangeError(`${entry.name} starts past 2 GiB, beyond NetCDF3 classic; use the 64-bit offset format`);
    }
  }
  const builder = buildHeader(schema, version, layout);
  return { bytes: Buffer.concat(builder.chunks), layout, recordSizeBytes, numrecsOffset: NUMRECS_OFFSET_BYTES };
}

/**
 * @param {NcSchema} schema
 * @param {1 | 2} version CDF-1 or CDF-2
 * @param {(VariableLayout & { vsize: number })[] | null} layout null while sizing
 */
function buildHeader(schema, version, layout) {
  const builder = new HeaderBuilder();
  builder.push(Buffer.from([...MAGIC, version]));
  // numrecs: 0 until the writer patches it on close.
  builder.int32(0);
  if (schema.dimensions.length === 0) builder.absent();
  else {
    builder.int32(TAG.DIMENSION);
    builder.int32(schema.dimensions.length);
    for (const dimension of schema.dimensions) {
      builder.name(dimension.name);
      builder.int32(dimension.size ?? 0);
    }
  }
  builder.attributes(schema.attributes);
  if (schema.variables.length === 0) builder.absent();
  else {
    builder.int32(TAG.VARIABLE);
    builder.int32(schema.variables.length);
    schema.variables.forEach((variable, index) => {
      builder.name(variable.name);
      builder.int32(variable.dimensions.length);
      for (const name of variable.dimensions) {
        builder.int32(schema.dimensions.findIndex((dimension) => dimension.name === name));
      }
      builder.attributes(variable.attributes);
      builder.int32(typeCode(variable.type));
      const entry = layout?.[index];
      // vsize is a multiple of 4, so every vsize past the field's range becomes VSIZE_OVERFLOW.
      builder.uint32(Math.min(entry?.vsize ?? 0, VSIZE_OVERFLOW));
      if (offsetBytes(version) === 8) builder.int64(entry?.beginBytes ?? 0);
      else builder.int32(entry?.beginBytes ?? 0);
    });
  }
  return builder;
}
