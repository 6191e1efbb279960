// A chunk too large to keep between reads (ARCO-ERA5's are 154 MB decoded) is read as a stream and copied block by
// block straight into the slab, never held whole: the slabs it gives equal the chunk decoded whole and cut, for a
// crop, a crop across the first and last rows, and the whole chunk; a truncated chunk is an error naming it. The
// store is ARCO-ERA5's layout at 0.5° (a chunk 38 MB decoded, in blocks Blosc chose), written by the bench's writer.
import { mkdtemp, readFile, rm, truncate } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { decodeBloscFrame } from "../../../../data-tools/readers/zarr-blosc.js";
import { copyRunIntersection, openZarr } from "../../../../data-tools/readers/zarr.js";
import { writeArcoStore } from "../../../bench/tiles/arco-store.js";

const NZ = 37;
const NY = 361;
const NX = 720;
const U = "u_component_of_wind";
const U_CHUNK = join(U, "c", "0", "0", "0", "0");

let scratch: string;
let store: string;
let whole: Float32Array;
let blockBytes: number;
beforeAll(async () => {
  scratch = await mkdtemp(join(tmpdir(), "typhoon-zarr-large-"));
  store = join(scratch, "arco-half-degree.zarr");
  await writeArcoStore(store, { firstHour: new Date(Date.UTC(2017, 7, 23)), hours: 1, step: 0.5 });
  const frame = new Uint8Array(await readFile(join(store, U_CHUNK)));
  blockBytes = new DataView(frame.buffer, frame.byteOffset).getUint32(8, true);
  const decoded = await decodeBloscFrame(frame);
  whole = new Float32Array(decoded!.buffer, decoded!.byteOffset, decoded!.byteLength / 4);
}, 120_000);
afterAll(async () => {
  await rm(scratch, { recursive: true, force: true });
});

/** The slab (start, count) of the chunk decoded whole (time axis first, one hour). */
function cut(start: number[], count: number[]): Float32Array {
  const out = new Float32Array(count[1] * count[2] * count[3]);
  let i = 0;
  for (let z = start[1]; z < start[1] + count[1]; z++)
    for (let y = start[2]; y < start[2] + count[2]; y++)
      for (let x = start[3]; x < start[3] + count[3]; x++) out[i++] = whole[x + NX * (y + NY * z)];
  return out;
}

test("the chunk is large and in many blocks: the path under test is the block-by-block one", () => {
  expect(whole.byteLength).toBe(NZ * NY * NX * 4);
  expect(whole.byteLength).toBeGreaterThan(16 * 1024 * 1024);
  expect(whole.byteLength / blockBytes).toBeGreaterThan(10);
});

/** Values of `a` that differ from `b`'s (Jest's toEqual is slow on millions of values). */
function differences(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let n = Math.abs(a.length - b.length);
  for (let i = 0; i < Math.min(a.length, b.length); i++) if (!Object.is(a[i], b[i])) n++;
  return n;
}

test.each([
  ["Hato's crop", [0, 20, 120, 210], [1, 17, 51, 61]],
  ["the first and last rows and columns", [0, 0, 0, 0], [1, 2, NY, 3]],
  ["a run inside one row", [0, 36, 360, 700], [1, 1, 1, 20]],
  ["the whole chunk", [0, 0, 0, 0], [1, NZ, NY, NX]],
])(
  "%s read straight into the slab equals the chunk decoded whole and cut",
  async (_name, start, count) => {
    const file = await openZarr(store);
    const variable = file.variables.find((entry) => entry.name === U)!;
    const slab = await file.readSlab(variable, start, count);
    expect(slab).toBeInstanceOf(Float32Array);
    expect(differences(slab as Float32Array, cut(start, count))).toBe(0);
    await file.close();
  },
  120_000,
);

test("copyRunIntersection copies each run's rows that lie in the slab, cut to it", () => {
  // A 3 × 4 × 5 chunk at grid coordinates (1, 0, 1) of a 6 × 4 × 10 array, values their own global index.
  const shape = [3, 4, 5];
  const coords = [1, 0, 1];
  const chunk = Float64Array.from({ length: 60 }, (_, n) => {
    const x = n % 5;
    const y = Math.floor(n / 5) % 4;
    const z = Math.floor(n / 20);
    return (3 + z) * 1000 + y * 100 + (5 + x);
  });
  const start = [4, 1, 6];
  const count = [2, 2, 3];
  const expected = new Float64Array(12);
  for (let z = 0; z < 2; z++)
    for (let y = 0; y < 2; y++)
      for (let x = 0; x < 3; x++) expected[x + 3 * (y + 2 * z)] = (4 + z) * 1000 + (1 + y) * 100 + (6 + x);
  // Runs of every length from 1 to the whole chunk, each copied into a fresh slab and the results merged.
  for (const runLength of [1, 3, 7, 20, 60]) {
    const out = new Float64Array(12).fill(-1);
    for (let first = 0; first < 60; first += runLength)
      copyRunIntersection(chunk.subarray(first, first + runLength), first, coords, shape, start, count, out);
    expect(Array.from(out)).toEqual(Array.from(expected));
  }
});

test("a truncated chunk read block by block is an error naming it", async () => {
  const broken = join(scratch, "broken.zarr");
  await writeArcoStore(broken, { firstHour: new Date(Date.UTC(2017, 7, 23)), hours: 1, step: 0.5 });
  await truncate(join(broken, U_CHUNK), 1_000_000);
  const file = await openZarr(broken);
  const variable = file.variables.find((entry) => entry.name === U)!;
  await expect(file.readSlab(variable, [0, 20, 120, 210], [1, 17, 51, 61])).rejects.toThrow(
    /chunk "u_component_of_wind\/c\/0\/0\/0\/0" cannot be decoded/,
  );
  await file.close();
}, 120_000);
