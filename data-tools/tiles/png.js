// @ts-check
// The one PNG codec of the tile format: greyscale, 8 or 16 bits, no alpha,
// no palette, no transparency or colour chunks. Browsers premultiply alpha
// and colour-manage RGB, either of which would change the codes.
import { decode, encode } from "fast-png";
import { DataError } from "../errors.js";

/**
 * @typedef {{ width: number, height: number, bits: 8 | 16, codes: Uint8Array | Uint16Array }} TileImage
 *   codes in image order, index column + width × row, row 0 the first stored row
 */

/**
 * Encodes a greyscale atlas. The bit depth follows the code array: Uint16Array → 16 bits, Uint8Array → 8 bits.
 * @param {{ width: number, height: number, codes: Uint8Array | Uint16Array }} image
 * @returns {Uint8Array} the PNG file
 */
export function encodeTilePng(image) {
  const depth = image.codes instanceof Uint16Array ? 16 : 8;
  if (image.codes.length !== image.width * image.height) {
    throw new RangeError(`encodeTilePng: ${image.codes.length} codes for a ${image.width} × ${image.height} image`);
  }
  // zlib level 6: tiles are written once and fetched many times; past 6 the gain is small and slow.
  return encode(
    { width: image.width, height: image.height, data: image.codes, depth, channels: 1 },
    { zlib: { level: 6 } },
  );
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
