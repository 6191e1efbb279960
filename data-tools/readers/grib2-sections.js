// @ts-check
// GRIB2 structure: finds the messages of a file and parses the small sections of each (identification,
// grid, product, data representation), keeping only byte offsets for the bitmap and the data, so that
// opening a file of hundreds of fields reads a few hundred bytes per field and decodes nothing.
import { basename } from "node:path";
import { DataError } from "../errors.js";

/**
 * The one-line conversion for what is not read, with the user's own file name.
 * @param {string} path
 */
export function conversionHint(path) {
  const name = basename(path);
  const stem = name.replace(/\.(grib2?|grb2?)$/i, "");
  return `convert it to NetCDF with "grib_to_netcdf -o ${stem}.nc ${name}" or "cdo -f nc4 copy ${name} ${stem}.nc" (docs/era5-guide.md, "Forecasts in GRIB2")`;
}

/** A malformed or unsupported detail of one message; the caller adds the file and message number. */
export class GribProblem extends Error {}

/** Bytes read ahead of a message's sections, so that most messages cost one read for their headers. */
const HEADER_WINDOW_BYTES = 64 * 1024;
/** Chunk in which garbage between messages is searched for the next "GRIB". */
const SEARCH_CHUNK_BYTES = 64 * 1024;
/** Sections 1, 3, 4 and 5 are read whole; real ones are at most a few kilobytes. */
const MAX_HEADER_SECTION_BYTES = 1024 * 1024;
/** All-ones in an octet field means "missing" in GRIB2. */
const MISSING_U32 = 0xffffffff;

/**
 * @typedef {object} Identification section 1
 * @property {number} centre
 * @property {number} referenceTimeMs the reference (analysis or forecast start) time, ms since 1970 UTC
 *
 * @typedef {object} LatLonGrid section 3 with template 3.0
 * @property {0} template
 * @property {number} points
 * @property {number} ni
 * @property {number} nj
 * @property {number[]} latitudes degrees, in storage order (row j)
 * @property {number[]} longitudes degrees, in storage order (column i), increasing
 * @property {number} scanningMode
 * @property {string} key what two grids must share to be the same grid
 *
 * @typedef {LatLonGrid | { template: number, points: number }} Grid
 *
 * @typedef {object} Product section 4; the level and time only for template 4.0
 * @property {number} template
 * @property {number} category
 * @property {number} number
 * @property {number} [forecastSeconds]
 * @property {string} [timeUnitProblem] why the forecast time cannot be used
 * @property {number} [surfaceType] table 4.5: 100 is an isobaric surface
 * @property {number} [surfaceValue] in the surface's SI unit (Pa for isobaric), NaN when missing
 * @property {number} [secondSurfaceType]
 *
 * @typedef {object} Representation section 5: Y = (R + X·2^E)·10^-D
 * @property {number} template
 * @property {number} values number of values coded in section 7 (points not masked by the bitmap)
 * @property {number} reference R
 * @property {number} binaryScale E
 * @property {number} decimalScale D
 * @property {number} bits bits per packed value
 * @property {Uint8Array} bytes the whole section, for the template-specific fields
 *
 * @typedef {{ byte: number, length: number }} Span
 *
 * @typedef {object} Field one field of a message (a message may hold several)
 * @property {number} message 1-based position of its message in the file
 * @property {number} discipline
 * @property {Identification} identification
 * @property {Grid} grid
 * @property {Product} product
 * @property {Representation} representation
 * @property {Span | null} bitmap where the bitmap bytes are, null without one
 * @property {Span} data where section 7's data bytes are
 */

/** @param {Uint8Array} bytes @param {number} at */
const u16 = (bytes, at) => (bytes[at] << 8) | bytes[at + 1];
/** @param {Uint8Array} bytes @param {number} at */
const u32 = (bytes, at) => ((bytes[at] << 24) | (bytes[at + 1] << 16) | (bytes[at + 2] << 8) | bytes[at + 3]) >>> 0;
/** GRIB2 signed integers are sign and magnitude, not two's complement. @param {Uint8Array} bytes @param {number} at */
const s16 = (bytes, at) => (bytes[at] & 0x80 ? -1 : 1) * (u16(bytes, at) & 0x7fff);
/** @param {Uint8Array} bytes @param {number} at */
const s32 = (bytes, at) => (bytes[at] & 0x80 ? -1 : 1) * (u32(bytes, at) & 0x7fffffff);
/** @param {number} byte */
const s8 = (byte) => (byte & 0x80 ? -1 : 1) * (byte & 0x7f);

/**
 * @param {Uint8Array} section
 * @param {number} needed bytes the template needs
 * @param {string} what
 */
function requireLength(section, needed, what) {
  if (section.length < needed) throw new GribProblem(`${what} is ${section.length} bytes, shorter than its ${needed}`);
}

/** @param {Uint8Array} section @returns {Identification} */
function parseIdentification(section) {
  requireLength(section, 21, "section 1");
  const [year, month, day, hour, minute, second] = [u16(section, 12), ...section.subarray(14, 19)];
  const referenceTimeMs = Date.UTC(year, month - 1, day, hour, minute, second);
  const date = new Date(referenceTimeMs);
  if (month < 1 || date.getUTCDate() !== day || date.getUTCHours() !== hour || minute > 59 || second > 59) {
    throw new GribProblem(`section 1 has an impossible reference time ${year}-${month}-${day} ${hour}:${minute}`);
  }
  return { centre: u16(section, 5), referenceTimeMs };
}

/**
 * Axis values of a regular grid, computed from integer units so that 0.25° steps stay exact decimals.
 * @param {number} first @param {number} step signed @param {number} count @param {number} unit degrees per unit
 */
function axisValues(first, step, count, unit) {
  return Array.from({ length: count }, (_, index) =>
    unit === 1e-6 ? (first + index * step) / 1e6 : (first + index * step) * unit,
  );
}

/** @param {Uint8Array} section @returns {Grid} */
function parseGrid(section) {
  requireLength(section, 14, "section 3");
  const points = u32(section, 6);
  const template = u16(section, 12);
  if (template !== 0) return { template, points };
  requireLength(section, 72, "section 3 (template 3.0)");
  if (section[10] !== 0) throw new GribProblem("the grid lists its points per row (a quasi-regular grid)");
  const [ni, nj] = [u32(section, 30), u32(section, 34)];
  const [basicAngle, subdivisions] = [u32(section, 38), u32(section, 42)];
  const defaultUnits = basicAngle === 0 || basicAngle === MISSING_U32;
  if (!defaultUnits && (subdivisions === 0 || subdivisions === MISSING_U32)) {
    throw new GribProblem("the grid has a basic angle but no subdivisions of it");
  }
  const unit = defaultUnits ? 1e-6 : basicAngle / subdivisions;
  const [la1, lo1, la2, lo2] = [s32(section, 46), s32(section, 50), s32(section, 55), s32(section, 59)];
  const [di, dj, scanningMode] = [u32(section, 63), u32(section, 67), section[71]];
  if (ni < 1 || nj < 1 || ni * nj !== points) {
    throw new GribProblem(`the grid is ${ni} × ${nj} points but section 3 counts ${points}`);
  }
  // Bits 1, 3 and 4: columns east to west, columns stored first, rows alternating in direction.
  if ((scanningMode & 0xb0) !== 0) {
    throw new GribProblem(`scanning mode 0x${scanningMode.toString(16)} (only rows west to east, row after row)`);
  }
  const northward = (scanningMode & 0x40) !== 0;
  const latStep = dj !== MISSING_U32 ? dj : nj > 1 ? Math.abs(la2 - la1) / (nj - 1) : 0;
  const latitudes = axisValues(la1, northward ? latStep : -latStep, nj, unit);
  if (latitudes.some((lat) => !(Math.abs(lat) <= 90 + 1e-6))) {
    throw new GribProblem(`latitudes run from ${latitudes[0]} to ${latitudes[nj - 1]}, outside −90..90`);
  }
  // A grid whose last longitude is below its first wraps (ECMWF open data: 180 → 179.75); start it
  // west of Greenwich so the axis increases, as cfgrib presents it.
  const turn = Math.round(360 / unit);
  const start = lo2 < lo1 ? lo1 - turn : lo1;
  const lonStep = di !== MISSING_U32 ? di : ni > 1 ? (lo2 < lo1 ? lo2 + turn - lo1 : lo2 - lo1) / (ni - 1) : 0;
  if (ni > 1 && !(lonStep > 0)) throw new GribProblem("the longitude increment is zero");
  const longitudes = axisValues(start, lonStep, ni, unit);
  const key = [ni, nj, la1, start, latStep, lonStep, unit, scanningMode].join(",");
  return { template: 0, points, ni, nj, latitudes, longitudes, scanningMode, key };
}

/** Seconds per unit of table 4.4; months and years have no fixed length. */
const SECONDS_PER_TIME_UNIT = new Map([
  [0, 60],
  [1, 3600],
  [2, 86400],
  [10, 3 * 3600],
  [11, 6 * 3600],
  [12, 12 * 3600],
  [13, 1],
]);

/** @param {Uint8Array} section @returns {Product} */
function parseProduct(section) {
  requireLength(section, 11, "section 4");
  const template = u16(section, 7);
  const product = { template, category: section[9], number: section[10] };
  if (template !== 0) return product;
  requireLength(section, 34, "section 4 (template 4.0)");
  const unit = SECONDS_PER_TIME_UNIT.get(section[17]);
  const scale = section[23];
  const scaled = u32(section, 24);
  return {
    ...product,
    forecastSeconds: unit === undefined ? NaN : s32(section, 18) * unit,
    timeUnitProblem: unit === undefined ? `the forecast time is in unit ${section[17]} of table 4.4` : undefined,
    surfaceType: section[22],
    surfaceValue: scale === 0xff || scaled === MISSING_U32 ? NaN : scaledValue(scaled, s8(scale)),
    secondSurfaceType: section[28],
  };
}

/** value·10^-scale, divided rather than multiplied so that 85000 Pa stays exactly 85000. @param {number} value @param {number} scale */
const scaledValue = (value, scale) => (scale >= 0 ? value / 10 ** scale : value * 10 ** -scale);

/** @param {Uint8Array} section @returns {Representation} */
function parseRepresentation(section) {
  requireLength(section, 21, "section 5");
  const view = new DataView(section.buffer, section.byteOffset, section.byteLength);
  return {
    template: u16(section, 9),
    values: u32(section, 5),
    reference: view.getFloat32(11),
    binaryScale: s16(section, 15),
    decimalScale: s16(section, 17),
    bits: section[19],
    bytes: section,
  };
}

/**
 * Reads byte ranges of the file, serving the sections of one message from one read where it can.
 * @param {(byte: number, length: number) => Promise<Uint8Array>} read
 */
function windowed(read) {
  let windowByte = 0;
  /** @type {Uint8Array} */
  let window = new Uint8Array(0);
  /** @param {number} byte @param {number} length @param {number} endByte no read goes past this */
  return async (byte, length, endByte) => {
    if (byte < windowByte || byte + length > windowByte + window.length) {
      windowByte = byte;
      window = await read(byte, Math.max(length, Math.min(HEADER_WINDOW_BYTES, endByte - byte)));
    }
    return window.subarray(byte - windowByte, byte - windowByte + length);
  };
}

/**
 * Parses the sections of one message into its fields. Sections 2 to 7 may repeat (several fields in
 * one message); each section 7 closes a field with the latest grid, product and representation.
 * @param {(byte: number, length: number, endByte: number) => Promise<Uint8Array>} readAt
 * @param {number} messageByte
 * @param {number} messageBytes
 * @param {number} message 1-based
 * @param {number} discipline
 * @returns {Promise<Field[]>}
 */
async function parseMessage(readAt, messageByte, messageBytes, message, discipline) {
  const endByte = messageByte + messageBytes;
  /** @type {Field[]} */
  const fields = [];
  /** @type {Identification | undefined} */
  let identification;
  /** @type {Grid | undefined} */
  let grid;
  /** @type {Product | undefined} */
  let product;
  /** @type {Representation | undefined} */
  let representation;
  /** @type {Span | null | undefined} */
  let bitmap;
  /** @type {Span | null} */
  let lastBitmap = null;
  let previous = 0;
  let at = messageByte + 16;
  while (at < endByte - 4) {
    const head = await readAt(at, 5, endByte);
    const length = u32(head, 0);
    const number = head[4];
    if (length < 5 || at + length > endByte - 4) {
      throw new GribProblem(`section ${number} at byte ${at} claims ${length} bytes, past the end of the message`);
    }
    // Section 1 comes once, first; then 2 (optional) to 7 in order, where 2, 3 or 4 may start the next field.
    const inOrder =
      previous === 0
        ? number === 1
        : number === previous + 1 || (previous === 1 && number === 3) || (previous === 7 && number >= 2 && number <= 4);
    if (!inOrder || number > 7) throw new GribProblem(`section ${number} follows section ${previous}`);
    const small = number === 1 || number === 3 || number === 4 || number === 5;
    if (small && length > MAX_HEADER_SECTION_BYTES) {
      throw new GribProblem(`section ${number} claims ${length} bytes, implausibly many for its kind`);
    }
    const section = small ? await readAt(at, length, endByte) : head;
    if (number === 1) identification = parseIdentification(section);
    else if (number === 3) grid = parseGrid(section);
    else if (number === 4) product = parseProduct(section);
    else if (number === 5) representation = parseRepresentation(section);
    else if (number === 6) {
      if (length < 6) throw new GribProblem("section 6 has no bitmap indicator");
      const indicator = (await readAt(at, 6, endByte))[5];
      if (indicator === 0) lastBitmap = bitmap = { byte: at + 6, length: length - 6 };
      else if (indicator === 254) {
        if (!lastBitmap) throw new GribProblem("section 6 reuses a bitmap, but none came before");
        bitmap = lastBitmap;
      } else if (indicator === 255) bitmap = null;
      else throw new GribProblem(`section 6 refers to predefined bitmap ${indicator}`);
    } else if (number === 7) {
      if (!identification || !grid || !product || !representation || bitmap === undefined) {
        throw new GribProblem("section 7 comes before sections 3 to 6");
      }
      fields.push({
        message,
        discipline,
        identification,
        grid,
        product,
        representation,
        bitmap,
        data: { byte: at + 5, length: length - 5 },
      });
    }
    previous = number;
    at += length;
  }
  const tail = await readAt(endByte - 4, 4, endByte);
  if (at !== endByte - 4 || String.fromCharCode(...tail) !== "7777") {
    throw new GribProblem(`does not end with "7777" after its sections (corrupt or cut)`);
  }
  if (fields.length === 0) throw new GribProblem("holds no data section");
  return fields;
}

/**
 * Finds the next "GRIB" at or after `byte`, or -1. Files may hold padding or garbage between messages.
 * @param {(byte: number, length: number) => Promise<Uint8Array>} read
 * @param {number} byte
 * @param {number} fileBytes
 */
async function findMessage(read, byte, fileBytes) {
  for (let from = byte; from + 4 <= fileBytes; from += SEARCH_CHUNK_BYTES) {
    const chunk = await read(from, Math.min(SEARCH_CHUNK_BYTES + 3, fileBytes - from));
    const found = Buffer.from(chunk.buffer, chunk.byteOffset, chunk.byteLength).indexOf("GRIB");
    if (found !== -1) return from + found;
  }
  return -1;
}

/**
 * Lists every field of a GRIB2 file from its section headers.
 * @param {string} path for messages
 * @param {(byte: number, length: number) => Promise<Uint8Array>} read a byte range, which must exist
 * @param {number} fileBytes
 * @returns {Promise<Field[]>}
 * @throws {DataError} naming the message at fault
 */
export async function indexMessages(path, read, fileBytes) {
  const readAt = windowed(read);
  /** @type {Field[]} */
  const fields = [];
  let message = 0;
  for (let byte = await findMessage(read, 0, fileBytes); byte !== -1; byte = await findMessage(read, byte, fileBytes)) {
    message++;
    const where = `GRIB message ${message} (at byte ${byte})`;
    if (byte + 16 > fileBytes) throw new DataError(path, `truncated: ${where} is cut inside its first section`);
    const indicator = await read(byte, 16);
    const edition = indicator[7];
    if (edition !== 2) {
      throw new DataError(
        path,
        edition === 1
          ? `${where} is GRIB edition 1, which is not read: ${conversionHint(path)}`
          : `${where} claims GRIB edition ${edition}`,
      );
    }
    const messageBytes = Number(new DataView(indicator.buffer, indicator.byteOffset).getBigUint64(8));
    if (messageBytes < 16 + 4 || byte + messageBytes > fileBytes) {
      throw new DataError(
        path,
        `truncated: ${where} claims ${messageBytes} bytes but the file ends at byte ${fileBytes}`,
      );
    }
    try {
      fields.push(...(await parseMessage(readAt, byte, messageBytes, message, indicator[6])));
    } catch (error) {
      if (error instanceof GribProblem) throw new DataError(path, `${where}: ${error.message}`);
      throw error;
    }
    byte += messageBytes;
  }
  if (message === 0) throw new DataError(path, "holds no GRIB message");
  return fields;
}
