// Blosc frames written by numcodecs (c-blosc 1.x) decoded by our LZ4 / zlib path, byte for byte, and the
// compressors it leaves to numcodecs' WebAssembly build still decoded through the codec.
import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import {
  BloscCodec,
  decodeBloscFrame,
  decodeBloscStream,
  decodeBloscStreamBlocks,
} from "../../../../data-tools/readers/zarr-blosc.js";
import { fixture } from "./fixture-formulas.js";

const FRAMES = fixture("zarr/blosc");
/** The values make_zarr.py compressed: ((37 i) mod 1000) / 8 − 60, exact in float32. */
const VALUES = Array.from({ length: 3000 }, (_, i) => ((37 * i) % 1000) / 8 - 60);
const expected = (dtype: string) =>
  new Uint8Array((dtype === "float64" ? Float64Array.from(VALUES) : Float32Array.from(VALUES)).buffer);
const frames = readdirSync(FRAMES).map((name) => {
  const [cname, shuffle, dtype] = name.replace(".blosc", "").split("-");
  return { name, cname, shuffle, dtype, bytes: new Uint8Array(readFileSync(join(FRAMES, name))) };
});

test.each(frames.filter((frame) => ["lz4", "lz4hc", "zlib"].includes(frame.cname) && frame.shuffle !== "bitshuffle"))(
  "$name decodes here, byte for byte (one block each; many in zarr-large-chunks.test.ts)",
  async ({ bytes, dtype }) => {
    expect(await decodeBloscFrame(bytes)).toEqual(expected(dtype));
    // The same frame arriving in parts of 1,000 bytes (as from a file or HTTP stream).
    const parts = Array.from({ length: Math.ceil(bytes.length / 1000) }, (_, i) =>
      bytes.subarray(1000 * i, 1000 * i + 1000),
    );
    expect(
      await decodeBloscStream(
        (async function* () {
          yield* parts;
        })(),
      ),
    ).toEqual(expected(dtype));
    // Block by block: each decoded block handed over at its offset, the whole told first.
    const assembled = new Uint8Array(expected(dtype).length);
    const sizes: number[] = [];
    const decoded = await decodeBloscStreamBlocks(
      (async function* () {
        yield* parts;
      })(),
      (nbytes) => sizes.push(nbytes),
      (start, block) => {
        sizes.push(block.length);
        assembled.set(block, start);
      },
    );
    expect(decoded).toBe(true);
    expect(sizes[0]).toBe(assembled.length);
    expect(sizes.slice(1).reduce((a, b) => a + b, 0)).toBe(assembled.length);
    expect(assembled).toEqual(expected(dtype));
  },
);

test.each(frames.filter((frame) => ["zstd", "blosclz"].includes(frame.cname) || frame.shuffle === "bitshuffle"))(
  "$name is left to numcodecs, and the codec still decodes it",
  async ({ bytes, dtype }) => {
    expect(await decodeBloscFrame(bytes)).toBeNull();
    expect(await BloscCodec.fromConfig({ cname: "zstd", clevel: 5, shuffle: 1 }).decode(bytes)).toEqual(
      expected(dtype),
    );
  },
);

test("a corrupted frame is an error, never a wrong buffer", async () => {
  const frame = frames.find((entry) => entry.name === "lz4-shuffle-float32.blosc")!.bytes;
  await expect(decodeBloscFrame(frame.subarray(0, 10))).rejects.toThrow("Blosc frame ends at byte 10, before 16");
  await expect(decodeBloscFrame(frame.subarray(0, frame.length - 9))).rejects.toThrow(/Blosc frame ends at byte \d+/);
  const badOffset = frame.slice();
  new DataView(badOffset.buffer).setInt32(16, 1e6, true);
  await expect(decodeBloscFrame(badOffset)).rejects.toThrow(/Blosc block \d starts outside the frame/);
  const badStream = frame.slice();
  const firstStream = new DataView(badStream.buffer).getInt32(16, true) + 4;
  for (let i = firstStream; i < firstStream + 24; i++) badStream[i] = 0xff;
  await expect(decodeBloscFrame(badStream)).rejects.toThrow(/LZ4/);
});
