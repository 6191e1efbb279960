import { PNG } from "pngjs";
import { DataError } from "../../../../data-tools/errors.js";
import { decodeTilePng, encodeTilePng, encodeTilePngAsync } from "../../../../data-tools/tiles/png.js";
import { pngChunkTypes } from "./synthetic.js";

test.each([
  [16, Uint16Array.from({ length: 12 }, (_, i) => i * 5000 + 7)],
  [8, Uint8Array.from({ length: 12 }, (_, i) => i * 21 + 3)],
] as const)("a %i-bit atlas round-trips through encode and decode, and pngjs reads the same codes", (bits, codes) => {
  const bytes = encodeTilePng({ width: 3, height: 4, codes });
  expect(pngChunkTypes(bytes)).toEqual(["IHDR", "IDAT", "IEND"]);
  const decoded = decodeTilePng(bytes, "t.png");
  expect(decoded.bits).toBe(bits);
  expect([decoded.width, decoded.height]).toEqual([3, 4]);
  expect(Array.from(decoded.codes)).toEqual(Array.from(codes));
  const png = PNG.sync.read(Buffer.from(bytes), { skipRescale: true });
  expect(Array.from({ length: 12 }, (_, i) => png.data[4 * i])).toEqual(Array.from(codes));
});

test("the writer's encoder (compressing on the thread pool) writes the same bytes, which pngjs reads (CRCs checked)", async () => {
  const codes = Uint16Array.from({ length: 121 * 270 }, (_, i) => (i * 7919) % 65535);
  const image = { width: 121, height: 270, codes };
  const bytes = await encodeTilePngAsync(image);
  expect(Buffer.from(bytes).equals(Buffer.from(encodeTilePng(image)))).toBe(true);
  const png = PNG.sync.read(Buffer.from(bytes), { skipRescale: true, checkCRC: true } as object);
  expect([png.width, png.height]).toEqual([121, 270]);
  expect(Array.from({ length: 1000 }, (_, i) => png.data[4 * (i * 31)])).toEqual(
    Array.from({ length: 1000 }, (_, i) => codes[i * 31]),
  );
});

test("a code array that does not fill the image is a programming error", () => {
  expect(() => encodeTilePng({ width: 3, height: 4, codes: new Uint16Array(11) })).toThrow(RangeError);
});

function pngjsImage(colorType: 0 | 2 | 4 | 6): Uint8Array {
  const png = new PNG({ width: 2, height: 2, colorType, inputHasAlpha: true });
  // Opaque grey: pngjs blends a translucent input against white when it drops the alpha channel.
  for (let i = 0; i < png.data.length; i++) png.data[i] = i % 4 === 3 ? 255 : 128;
  return PNG.sync.write(png, { colorType });
}

test.each([
  [6, "4 channels"],
  [2, "3 channels"],
  [4, "2 channels"],
] as const)("a PNG of colour type %i is refused (%s)", (colorType, what) => {
  expect(() => decodeTilePng(pngjsImage(colorType), "a.png")).toThrow(
    new DataError("a.png", `tile PNGs are greyscale with one channel, this one has ${what}`),
  );
});

test("pngjs's own greyscale PNG decodes (any encoder may write tiles)", () => {
  expect(Array.from(decodeTilePng(pngjsImage(0), "g.png").codes)).toEqual([128, 128, 128, 128]);
});

test("bytes that are not a PNG are a DataError naming the file", () => {
  expect(() => decodeTilePng(new Uint8Array([1, 2, 3, 4]), "junk.png")).toThrow(/^junk\.png: not a readable PNG/);
});
