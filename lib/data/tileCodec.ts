import { decode } from "fast-png";
import { DataUsageError, TileDataError } from "./errors";
import type { VariableMeta } from "./manifestTypes";

/** The size a tile must have: columns, rows, vertical levels. */
export interface TileSize {
  readonly width: number;
  readonly height: number;
  readonly depth: number;
}

/**
 * Decodes one tile PNG to real values in 3D-texture order
 * (index = x + width·(y + height·k), y counted from the south, k from the lowest height).
 *
 * Uses fast-png, not the browser's image decoders, which reduce 16-bit PNGs to
 * 8 bits and premultiply alpha.
 *
 * @param pngBytes - The PNG file.
 * @param variable - Its variable's metadata (bit depth, missing code, quantization).
 * @param timeIndex - Selects the quantization entry.
 * @param expected - The tile's size from the manifest; the PNG must be width × (height·depth).
 * @param tileUrl - Named in errors.
 * @returns width·height·depth values in the variable's units; the missing code decodes to NaN.
 * @throws TileDataError naming `tileUrl` for a corrupted PNG, colour or bit depth other than the variable's, or a wrong size.
 * Performance: O(width·height·depth) time and one Float32Array of that length (plus fast-png's own buffer).
 */
export function decodeTile(
  pngBytes: Uint8Array,
  variable: VariableMeta,
  timeIndex: number,
  expected: TileSize,
  tileUrl: string,
): Float32Array {
  const quantization = variable.quantization[timeIndex];
  if (quantization === undefined) {
    throw new DataUsageError(
      `decodeTile: timeIndex must be an integer in [0, ${variable.quantization.length - 1}], got ${timeIndex}.`,
    );
  }
  let png: ReturnType<typeof decode>;
  try {
    png = decode(pngBytes);
  } catch (error) {
    throw new TileDataError(`Tile ${tileUrl} is not a readable PNG (${(error as Error).message}).`, tileUrl);
  }
  if (png.channels !== 1 || png.palette !== undefined || png.transparency !== undefined) {
    const kind = png.palette !== undefined ? "a palette" : `${png.channels} channel(s)`;
    throw new TileDataError(`Tile ${tileUrl} must be a greyscale PNG without alpha or palette, got ${kind}.`, tileUrl);
  }
  if (png.depth !== variable.bits) {
    throw new TileDataError(`Tile ${tileUrl} must have bit depth ${variable.bits}, got ${png.depth}.`, tileUrl);
  }
  const expectedHeight = expected.height * expected.depth;
  if (png.width !== expected.width || png.height !== expectedHeight) {
    throw new TileDataError(
      `Tile ${tileUrl} must be ${expected.width} × ${expectedHeight} pixels (${expected.height} rows × ${expected.depth} levels), ` +
        `got ${png.width} × ${png.height}.`,
      tileUrl,
    );
  }
  const codes = png.data;
  const values = new Float32Array(codes.length);
  const { offset, scale } = quantization;
  const missing = variable.missingCode;
  for (let i = 0; i < codes.length; i++) {
    const code = codes[i];
    values[i] = code === missing ? NaN : offset + scale * code;
  }
  return values;
}
