// @ts-check
// The one PNG codec of the tile format: greyscale, 8 or 16 bits, no alpha,
// no palette, no transparency or colour chunks. Browsers premultiply alpha
// and colour-manage RGB, either of which would change the codes.
import { promisify } from "node:util";
import * as zlib from "node:zlib";
import { decode } from "fast-png";
import { DataError } from "../errors.js";

/**
 * @typedef {{ width: number, height: number, bits: 8 | 16, codes: Uint8Array | Uint16Array }} TileImage
 *   codes in image order, index column + width × row, row 0 the first stored row
 * @typedef {{ width: number, height: number, codes: Uint8Array | Uint16Array }} TileCodes
 */

// zlib level 6: tiles are written once and fetched many times; past 6 the gain is small and slow.
const ZLIB_OPTIONS = { level: 6 };
const deflateAsync = promisify(zlib.deflate);
/** Node's own CRC-32 where it has one (20.15 and later), else the table below. */
const nativeCrc32 = /** @type {((data: Uint8Array) => number) | undefined} */ (
  /** @type {Record<string, unknown>} */ (zlib).crc32
);
const SIGNATURE = Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a);

/**
 * The image's rows as PNG stores them before compression: each row a filter byte (0, none: the codes of smooth
 * fields gain little from PNG's filters, measured by fast-png's encoder too) then its samples, 16-bit big-endian.
 * @param {TileCodes} image
 * @returns {{ depth: 8 | 16, rows: Uint8Array }}
 */
function filteredRows(image) {
  const depth = image.codes instanceof Uint16Array ? 16 : 8;
  if (image.codes.length !== image.width * image.height) {
    throw new RangeError(`encodeTilePng: ${image.codes.length} codes for a ${image.width} × ${image.height} image`);
  }
  const rowBytes = 1 + (image.width * depth) / 8;
  const rows = new Uint8Array(rowBytes * image.height);
  for (let y = 0; y < image.height; y++) {
    let at = y * rowBytes + 1;
    const from = y * image.width;
    if (depth === 8) {
      rows.set(image.codes.subarray(from, from + image.width), at);
      continue;
    }
    for (let x = 0; x < image.width; x++) {
      const code = image.codes[from + x];
      rows[at++] = code >>> 8;
      rows[at++] = code & 0xff;
    }
  }
  return { depth, rows };
}

/** CRC-32 of PNG chunks (ISO 3309), table-driven. */
const CRC_TABLE = Uint32Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});

/** @param {Uint8Array} bytes @param {number} start @param {number} end */
function crc32(bytes, start, end) {
  if (nativeCrc32) return nativeCrc32(bytes.subarray(start, end));
  let c = 0xffffffff;
  for (let i = start; i < end; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/**
 * The PNG file: signature, IHDR (greyscale, `depth` bits, no interlace), one IDAT of `compressed`, IEND.
 * @param {number} width @param {number} height @param {8 | 16} depth @param {Uint8Array} compressed
 */
function pngFile(width, height, depth, compressed) {
  const chunks = [
    { type: "IHDR", data: new Uint8Array(13) },
    { type: "IDAT", data: compressed },
    { type: "IEND", data: new Uint8Array(0) },
  ];
  const header = new DataView(chunks[0].data.buffer);
  header.setUint32(0, width);
  header.setUint32(4, height);
  header.setUint8(8, depth);
  // Colour type 0 (greyscale), compression 0, filter method 0, interlace 0.
  const file = new Uint8Array(SIGNATURE.length + chunks.reduce((sum, chunk) => sum + 12 + chunk.data.length, 0));
  const view = new DataView(file.buffer);
  file.set(SIGNATURE, 0);
  let at = SIGNATURE.length;
  for (const chunk of chunks) {
    view.setUint32(at, chunk.data.length);
    for (let i = 0; i < 4; i++) file[at + 4 + i] = chunk.type.charCodeAt(i);
    file.set(chunk.data, at + 8);
    view.setUint32(at + 8 + chunk.data.length, crc32(file, at + 4, at + 8 + chunk.data.length));
    at += 12 + chunk.data.length;
  }
  return file;
}

/**
 * Encodes a greyscale atlas. The bit depth follows the code array: Uint16Array → 16 bits, Uint8Array → 8 bits.
 * @param {TileCodes} image
 * @returns {Uint8Array} the PNG file
 */
export function encodeTilePng(image) {
  const { depth, rows } = filteredRows(image);
  return pngFile(image.width, image.height, depth, zlib.deflateSync(rows, ZLIB_OPTIONS));
}

/**
 * {@link encodeTilePng} with the compression (most of the work) on libuv's thread pool, so several tiles compress at
 * once while the caller cuts the next ones: the same bytes.
 * @param {TileCodes} image
 * @returns {Promise<Uint8Array>}
 */
export async function encodeTilePngAsync(image) {
  const { depth, rows } = filteredRows(image);
  // One output buffer that holds the whole result: zlib's default of 16 KiB sends the work back to the main thread
  // after each 16 KiB of output to be queued again, so a busy main thread (cutting the next tiles) held up the pool.
  const chunkSize = Math.max(MINIMUM_CHUNK_BYTES, zlibBound(rows.length));
  return pngFile(image.width, image.height, depth, await deflateAsync(rows, { ...ZLIB_OPTIONS, chunkSize }));
}

/** zlib's own minimum output buffer. */
const MINIMUM_CHUNK_BYTES = 64;

/**
 * An upper bound of deflate's output for `bytes` of input (zlib's deflateBound for the default window and memory).
 * @param {number} bytes
 */
function zlibBound(bytes) {
  return bytes + (bytes >>> 12) + (bytes >>> 14) + (bytes >>> 25) + 13 + 6;
}

/**
 * Decodes a tile PNG and checks it is one this format allows.
 * @param {Uint8Array} bytes the PNG file
 * @param {string} where the file name for error messages
 * @returns {TileImage}
 * @throws {DataError} when the file is not a PNG, or not greyscale 8/16-bit without alpha or transparency
 */
export function decodeTilePng(bytes, where) {
  /** @type {ReturnType<typeof decode>} */
  let png;
  try {
    png = decode(bytes);
  } catch (error) {
    throw new DataError(where, `not a readable PNG (${error instanceof Error ? error.message : String(error)})`, {
      cause: error,
    });
  }
  if (png.channels !== 1 || png.palette) {
    const kind = png.palette ? "a palette image" : `${png.channels} channels`;
    throw new DataError(where, `tile PNGs are greyscale with one channel, this one has ${kind}`);
  }
  if (png.depth !== 8 && png.depth !== 16)
    throw new DataError(where, `tile PNGs are 8 or 16 bits, this one is ${png.depth}`);
  if (png.transparency) throw new DataError(where, "tile PNGs have no transparency (tRNS) chunk, this one has one");
  const codes = png.depth === 16 ? new Uint16Array(png.data) : new Uint8Array(png.data);
  return { width: png.width, height: png.height, bits: png.depth, codes };
}
