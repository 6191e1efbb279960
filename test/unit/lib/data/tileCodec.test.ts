import { decodeTile } from "../../../../lib/data/tileCodec";
import { TileDataError } from "../../../../lib/data/errors";
import type { VariableMeta } from "../../../../lib/data/manifestTypes";
import { encode } from "fast-png";
import { greyPng } from "../support/tileSet";

const URL = "https://example.test/u/1/0/0_0.png";
function meta(bits: 8 | 16): VariableMeta {
  return {
    role: "u",
    units: "m s-1",
    longName: "u",
    bits,
    missingCode: 2 ** bits - 1,
    quantization: [
      { offset: 0, scale: 1 },
      { offset: -5, scale: 0.25 },
    ],
    maxError: 0.125,
    min: -5,
    max: 10,
  };
}

describe("decodeTile", () => {
  test("decodes 16-bit codes with the time step's quantization, the missing code to NaN", () => {
    // 2 columns × 1 row × 2 levels: image rows are the two vertical slices.
    const png = greyPng(new Uint16Array([0, 4, 65534, 65535]), 2, 2, 16);
    const values = decodeTile(png, meta(16), 1, { width: 2, height: 1, depth: 2 }, URL);
    expect(Array.from(values.subarray(0, 3))).toEqual([-5, -4, -5 + 0.25 * 65534]);
    expect(values[3]).toBeNaN();
  });

  test("decodes 8-bit codes", () => {
    const png = greyPng(new Uint8Array([0, 10, 254, 255]), 2, 2, 8);
    const values = decodeTile(png, meta(8), 1, { width: 2, height: 2, depth: 1 }, URL);
    expect(Array.from(values.subarray(0, 3))).toEqual([-5, -2.5, -5 + 0.25 * 254]);
    expect(values[3]).toBeNaN();
  });

  test("refuses a PNG of the wrong size, naming the tile", () => {
    const png = greyPng(new Uint16Array(6), 3, 2, 16);
    expect(() => decodeTile(png, meta(16), 0, { width: 2, height: 1, depth: 2 }, URL)).toThrow(
      `Tile ${URL} must be 2 × 2 pixels (1 rows × 2 levels), got 3 × 2.`,
    );
  });

  test("refuses a bit depth other than the variable's", () => {
    const png = greyPng(new Uint8Array(4), 2, 2, 8);
    expect(() => decodeTile(png, meta(16), 0, { width: 2, height: 2, depth: 1 }, URL)).toThrow(
      /must have bit depth 16, got 8/,
    );
  });

  test("refuses an RGB PNG", () => {
    const png = encode({ width: 2, height: 1, data: new Uint8Array(6), depth: 8, channels: 3 });
    expect(() => decodeTile(png, meta(8), 0, { width: 2, height: 1, depth: 1 }, URL)).toThrow(
      /greyscale PNG .* got 3 channel/,
    );
  });

  test("refuses a corrupted PNG as a TileDataError naming the tile", () => {
    const png = greyPng(new Uint16Array(4), 2, 2, 16).slice(0, 30);
    expect(() => decodeTile(png, meta(16), 0, { width: 2, height: 2, depth: 1 }, URL)).toThrow(TileDataError);
    expect(() => decodeTile(png, meta(16), 0, { width: 2, height: 2, depth: 1 }, URL)).toThrow(
      `Tile ${URL} is not a readable PNG`,
    );
  });
});
