// The pool that keeps a reader's peak memory near one chunk: large buffers handed back are reused by the next
// take that fits, small ones and foreign ones are never pooled, and the free memory is capped.
import { emptyPool, freeBufferSizes, giveBack, takeBuffer } from "../../../../data-tools/readers/buffer-pool.js";

const MB = 1024 * 1024;
afterEach(emptyPool);

test("a large buffer handed back is reused by the next take that fits; the smallest that fits is chosen", () => {
  const compressed = takeBuffer(100 * MB);
  const decoded = takeBuffer(150 * MB);
  expect(compressed.length).toBe(100 * MB);
  giveBack(compressed);
  giveBack(decoded);
  expect(freeBufferSizes()).toEqual([152 * MB, 104 * MB]);
  const next = takeBuffer(101 * MB);
  expect(next.buffer).toBe(compressed.buffer);
  expect(next.length).toBe(101 * MB);
  expect(takeBuffer(120 * MB).buffer).toBe(decoded.buffer);
  expect(freeBufferSizes()).toEqual([]);
});

test("small buffers and buffers the pool did not lend are never pooled; a buffer is pooled once", () => {
  giveBack(takeBuffer(MB));
  giveBack(new Uint8Array(64 * MB));
  expect(freeBufferSizes()).toEqual([]);
  const large = takeBuffer(32 * MB);
  giveBack(large);
  giveBack(large);
  expect(freeBufferSizes()).toEqual([32 * MB]);
});

test("free memory is capped at 320 MB, dropping the smallest first", () => {
  const buffers = [200, 100, 50].map((size) => takeBuffer(size * MB));
  for (const buffer of buffers) giveBack(buffer);
  expect(freeBufferSizes()).toEqual([200 * MB, 104 * MB]);
});
