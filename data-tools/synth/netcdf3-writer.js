// @ts-check
// A streaming writer of NetCDF classic files (CDF-1, or CDF-2 with 64-bit
// offsets): the header, the fixed-size variables, then one record (one step of
// the UNLIMITED dimension) at a time, so memory stays one record. It writes to
// a temporary file beside the target and renames it only when complete.
import { open, rename, rm } from "node:fs/promises";
import { basename, dirname, join } from "node:path";
import { encodeHeader, encodeValues } from "./netcdf3-header.js";

/**
 * @typedef {import("./netcdf-schema.js").NcSchema} NcSchema
 * @typedef {import("./netcdf-schema.js").NcData} NcData
 * @typedef {import("./netcdf-schema.js").NcContent} NcContent
 * @typedef {import("./netcdf3-header.js").VariableLayout} VariableLayout
 */

/** The two classic formats: CDF-1 (32-bit offsets) and CDF-2 (64-bit offsets). */
/** @typedef {"classic" | "64bit-offset"} Netcdf3Format */

/**
 * A temporary name in the target's folder, so the final rename never crosses file systems.
 * @param {string} path
 */
export function temporaryPathFor(path) {
  return join(dirname(path), `.${basename(path)}.${process.pid}.partial`);
}

/** An open NetCDF3 file being written; create it with `Netcdf3Writer.create`. */
export class Netcdf3Writer {
  /**
   * @param {string} path
   * @param {import("node:fs/promises").FileHandle} handle
   * @param {ReturnType<typeof encodeHeader>} header
   */
  constructor(path, handle, header) {
    /** @readonly the final file name */
    this.path = path;
    /** @private */
    this.handle = handle;
    /** @private */
    this.layout = header.layout;
    /** @private */
    this.recordSizeBytes = header.recordSizeBytes;
    /** @private */
    this.numrecsOffset = header.numrecsOffset;
    /** Records written so far. */
    this.recordCount = 0;
  }

  /**
   * Opens the temporary file and writes the header.
   * @param {string} path target file; replaced on `close()` if it exists
   * @param {NcSchema} schema
   * @param {{ format?: Netcdf3Format }} [options] default "classic"
   * @returns {Promise<Netcdf3Writer>}
   */
  static async create(path, schema, options = {}) {
    const header = encodeHeader(schema, options.format ?? "classic");
    const handle = await open(temporaryPathFor(path), "w");
    const writer = new Netcdf3Writer(path, handle, header);
    try {
      await handle.write(header.bytes, 0, header.bytes.length, 0);
    } catch (error) {
      await writer.abort();
      throw error;
    }
    return writer;
  }

  /**
   * Writes a fixed-size (non-record) variable, in any order.
   * @param {string} name
   * @param {NcData} data all its values, row-major, as many as its shape holds
   */
  async writeVariable(name, data) {
    const layout = this.variableLayout(name);
    if (layout.isRecord) throw new Error(`${name} is a record variable; write it with appendRecord`);
    await this.writeAt(layout, data, layout.beginBytes);
  }

  /**
   * Appends one record: one value slab for every record variable.
   * @param {Record<string, NcData>} values keyed by variable name
   */
  async appendRecord(values) {
    const recordVariables = this.layout.filter((layout) => layout.isRecord);
    for (const name of Object.keys(values)) {
      if (!recordVariables.some((layout) => layout.name === name)) throw new Error(`${name} is not a record variable`);
    }
    for (const layout of recordVariables) {
      const data = values[layout.name];
      if (data === undefined) throw new Error(`record ${this.recordCount} lacks variable ${layout.name}`);
      await this.writeAt(layout, data, layout.beginBytes + this.recordCount * this.recordSizeBytes);
    }
    this.recordCount++;
  }

  /** Writes the record count into the header and moves the file to its name. */
  async close() {
    const numrecs = Buffer.alloc(4);
    numrecs.writeInt32BE(this.recordCount);
    try {
      await this.handle.write(numrecs, 0, 4, this.numrecsOffset);
      await this.handle.close();
    } catch (error) {
      await this.abort();
      throw error;
    }
    await rename(temporaryPathFor(this.path), this.path);
  }

  /** Drops the temporary file; the target is left as it was. */
  async abort() {
    await this.handle.close().catch(() => undefined);
    await rm(temporaryPathFor(this.path), { force: true });
  }

  /**
   * @private
   * @param {string} name
   */
  variableLayout(name) {
    const layout = this.layout.find((candidate) => candidate.name === name);
    if (!layout) throw new Error(`no variable ${name} in the schema`);
    return layout;
  }

  /**
   * @private
   * @param {VariableLayout} layout
   * @param {NcData} data
   * @param {number} positionBytes
   */
  async writeAt(layout, data, positionBytes) {
    const bytes = encodeValues(layout.type, data, layout.valueCount, layout.name);
    const padded = layout.slabBytes === bytes.length ? bytes : Buffer.concat([bytes], layout.slabBytes);
    await this.handle.write(padded, 0, padded.length, positionBytes);
  }
}

/**
 * Writes a whole NetCDF3 file from a schema, its fixed variables and an
 * iterable of records, pulled one at a time (a generator may reuse its arrays
 * between records). On any failure the partial file is removed and the target
 * is untouched.
 * @example await writeNetcdf3("x.nc", schema, { fixed: { x: new Float32Array([1, 2]) }, records: [] })
 * @param {string} path
 * @param {NcSchema} schema
 * @param {NcContent} content
 * @param {{ format?: Netcdf3Format }} [options]
 * @returns {Promise<{ recordCount: number }>}
 */
export async function writeNetcdf3(path, schema, content, options = {}) {
  const writer = await Netcdf3Writer.create(path, schema, options);
  try {
    for (const [name, data] of Object.entries(content.fixed)) await writer.writeVariable(name, data);
    for (const record of content.records) await writer.appendRecord(record);
  } catch (error) {
    await writer.abort();
    throw error;
  }
  await writer.close();
  return { recordCount: writer.recordCount };
}
