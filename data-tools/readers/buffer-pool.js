// @ts-check
// Large buffers reused from one chunk to the next. V8 frees a dead ArrayBuffer only at a later
// garbage collection, so a reader that allocates a fresh 128 MB compressed and 154 MB decoded buffer
// for every ARCO-ERA5 chunk holds two or three generations of them at its peak. A buffer handed back
// here is reused by the next chunk that fits in it instead, and the peak stays near one chunk's.
// Only a buffer's last user may hand it back; buffers this pool did not lend are ignored.

/** Buffers under this size are left to the allocator (small chunks, metadata). */
const POOLED_BYTES = 16 * 1024 * 1024;
/** Capacities are rounded up to this, so that chunks of slightly different compressed size share buffers. */
const CAPACITY_STEP = 8 * 1024 * 1024;
/** The pool keeps at most this much memory free (an ARCO-ERA5 chunk, compressed and decoded). */
const MAX_FREE_BYTES = 320 * 1024 * 1024;

/** @type {ArrayBuffer[]} largest first */
const free = [];
/** @type {WeakSet<ArrayBuffer>} */
const lent = new WeakSet();

/**
 * A buffer of `length` bytes, new or reused (its contents are undefined: the caller writes all of it).
 * @param {number} length
 * @returns {Uint8Array}
 */
export function takeBuffer(length) {
  if (length < POOLED_BYTES) return new Uint8Array(length);
  // The smallest free buffer that is large enough (free is sorted largest first).
  let index = free.length - 1;
  while (index >= 0 && free[index].byteLength < length) index--;
  const buffer =
    index === -1 ? new ArrayBuffer(Math.ceil(length / CAPACITY_STEP) * CAPACITY_STEP) : free.splice(index, 1)[0];
  lent.add(buffer);
  return new Uint8Array(buffer, 0, length);
}

/**
 * Hands back the buffer under `view` for reuse, where this pool lent it; nothing may read it afterwards.
 * @param {ArrayBufferView} view
 */
export function giveBack(view) {
  const buffer = /** @type {ArrayBuffer} */ (view.buffer);
  if (!lent.has(buffer)) return;
  lent.delete(buffer);
  free.push(buffer);
  free.sort((a, b) => b.byteLength - a.byteLength);
  // Over the limit the smallest go first: the large ones are the costly ones to allocate and collect.
  let held = free.reduce((sum, entry) => sum + entry.byteLength, 0);
  while (held > MAX_FREE_BYTES) held -= /** @type {ArrayBuffer} */ (free.pop()).byteLength;
}

/** Drops every free buffer (when a reader closes). */
export function emptyPool() {
  free.length = 0;
}

/** The free buffers' sizes, largest first (for tests). */
export function freeBufferSizes() {
  return free.map((buffer) => buffer.byteLength);
}
