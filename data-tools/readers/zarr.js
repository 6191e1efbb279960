// @ts-check
// Zarr v2 and v3 stores (a folder or an http(s) URL) as the same RawFile the NetCDF readers return,
// read through zarrita. A slab is read chunk by chunk: only the chunks it intersects are fetched,
// a few at a time (as many as fit a budget of decoded bytes), and each is copied into the slab and
// dropped. The chunks of the previous slab are kept while they fit the budget, because the next
// read often needs them again (the second longitude run of a crop across 180°). A chunk too large to
// keep, of plain Blosc frames, is never held whole: its blocks inside the slab go straight into it.
import * as zarr from "zarrita";
import { DataError } from "../errors.js";
import { ARRAY_TYPES, cOrderStrides } from "./array-types.js";
import { emptyPool, giveBack, takeBuffer } from "./buffer-pool.js";
import { BloscCodec, decodeBloscStream, decodeBloscStreamBlocks } from "./zarr-blosc.js";
import { zarrVariables } from "./zarr-metadata.js";
import { openZarrStore } from "./zarr-store.js";

zarr.registry.set("blosc", async () => /** @type {any} */ (BloscCodec));

/** Decoded chunk bytes in flight at most, unless one chunk alone is larger (then one at a time). */
const DECODED_BUDGET_BYTES = 192 * 1024 * 1024;
/**
 * Chunks up to this size are kept for the next read. A larger one (ARCO-ERA5's are 154 MB) is released as
 * soon as it is copied: holding it while the next is fetched and decoded would double the peak memory.
 */
const KEEP_CHUNK_BYTES = 16 * 1024 * 1024;
/** The largest hyperslab one read returns (a global 0.25° 37-level float32 field is 0.15 GB). */
const MAX_SLAB_BYTES = 2e9;
/** Chunk reads in flight at most, for stores with small chunks. */
const CHUNKS_IN_FLIGHT = 8;

/**
 * @typedef {import("./types.js").RawFile & { stats: import("./zarr-store.js").StoreStats }} ZarrFile
 */

/**
 * Opens a Zarr store: reads its metadata (consolidated where the store has it, else array by
 * array) and returns a reader of hyperslabs.
 * @param {string} location a folder or an http(s) URL
 * @param {import("./zarr-store.js").HttpOptions} [options]
 * @returns {Promise<ZarrFile>}
 * @throws {DataError} for a store that is missing, not Zarr, or whose metadata is broken
 */
export async function openZarr(location, options = {}) {
  const store = openZarrStore(location, options);
  const { format, arrays, globalAttributes } = await zarrVariables(store);
  const dimensions = dimensionsOf(location, arrays);
  /** @type {Map<string, { key: string, chunk: import("zarrita").Chunk<any> }>} */
  let kept = new Map();

  /** @type {import("./types.js").RawFile["readSlab"]} */
  const readSlab = async (variable, start, count) => {
    const found = /** @type {(typeof arrays)[number]} */ (arrays.find((entry) => entry.variable === variable));
    const { array } = found;
    const chunkShape = array.chunks;
    const firsts = start.map((first, axis) => Math.floor(first / chunkShape[axis]));
    const lasts = start.map((first, axis) => Math.floor((first + Math.max(count[axis], 1) - 1) / chunkShape[axis]));
    const wanted = count.some((length) => length === 0) ? [] : chunkCoordinates(firsts, lasts);
    const chunkBytes = chunkShape.reduce((a, b) => a * b, 1) * elementBytes(variable);
    const inBudget = Math.max(1, Math.floor(DECODED_BUDGET_BYTES / chunkBytes));
    const keepable = chunkBytes <= KEEP_CHUNK_BYTES ? inBudget : 0;
    // Drop what this read does not need before fetching, so that decoded chunks never exceed the budget.
    const id = (/** @type {number[]} */ coords) => `${variable.name}:${coords.join(",")}`;
    const needed = new Set(wanted.map(id));
    kept = new Map([...kept].filter(([name]) => needed.has(name)));
    const Type = ARRAY_TYPES[variable.type];
    const values = count.reduce((a, b) => a * b, 1);
    // Metadata can claim any shape; a read too large to hold is refused before anything is allocated.
    if (values * Type.BYTES_PER_ELEMENT > MAX_SLAB_BYTES) {
      throw new DataError(
        location,
        `variable "${variable.name}": a read of [${count}] is ${((values * Type.BYTES_PER_ELEMENT) / 1e9).toFixed(1)} GB, ` +
          `more than the ${MAX_SLAB_BYTES / 1e9} GB read at once (crop it: --bbox, --levels, --time)`,
      );
    }
    const out = new Type(values);
    /** @type {Map<string, { key: string, chunk: import("zarrita").Chunk<any> }>} */
    const fetched = new Map();
    const inFlight = Math.max(1, Math.min(CHUNKS_IN_FLIGHT, inBudget - kept.size));
    let next = 0;
    const worker = async () => {
      while (next < wanted.length) {
        const coords = wanted[next++];
        // A chunk too large to keep, read as a stream, goes block by block straight into the slab.
        if (keepable === 0 && (await streamedIntoSlab(location, store, found, coords, start, count, out))) continue;
        const held = kept.get(id(coords));
        const entry = held ?? (await fetchChunk(location, store, found, coords));
        copyIntersection(entry.chunk, coords, chunkShape, start, count, out);
        if (held) continue;
        if (fetched.size + kept.size < keepable) fetched.set(id(coords), entry);
        else giveBack(/** @type {ArrayBufferView} */ (entry.chunk.data));
      }
    };
    await Promise.all(Array.from({ length: Math.min(inFlight, wanted.length) }, worker));
    kept = new Map([...kept, ...fetched]);
    return out;
  };

  return {
    path: location,
    format,
    dimensions,
    globalAttributes,
    variables: arrays.map((entry) => entry.variable),
    readSlab,
    close: async () => {
      kept = new Map();
      emptyPool();
    },
    stats: store.stats,
  };
}

/**
 * One chunk, decoded and checked, or an error naming its key.
 * @param {string} location
 * @param {import("./zarr-store.js").ZarrStore} store
 * @param {import("./zarr-metadata.js").ZarrArrayEntry} entry
 * @param {number[]} coords
 */
async function fetchChunk(location, store, entry, coords) {
  const { array, variable } = entry;
  /** @type {import("./zarr-store.js").ReadContext} */
  const context = {};
  let chunk;
  try {
    chunk =
      (entry.streamedKey && (await streamedChunk(store, entry, coords, context))) ||
      (await array.getChunk(coords, context));
  } catch (error) {
    if (error instanceof DataError) throw error;
    const key = context.key ?? `${variable.name} chunk ${coords.join(".")}`;
    const problem = error instanceof Error ? error.message : String(error);
    throw new DataError(location, `chunk "${key}" cannot be decoded (${problem})`);
  }
  const expected = array.chunks.reduce((a, b) => a * b, 1);
  if (chunk.data.length !== expected) {
    throw new DataError(
      location,
      `chunk "${context.key}" cannot be decoded (it gives ${chunk.data.length} values; its shape [${array.chunks}] holds ${expected})`,
    );
  }
  return { key: context.key ?? "", chunk };
}

/**
 * The store key of a chunk read as a stream.
 * @param {import("./zarr-metadata.js").ZarrArrayEntry} entry
 * @param {number[]} coords
 */
function streamKeyOf(entry, coords) {
  return `/${entry.variable.name}/${/** @type {(coords: number[]) => string} */ (entry.streamedKey)(coords)}`;
}

/**
 * A chunk of plain Blosc frames read as a stream and decoded block by block into a pooled buffer, so that its
 * compressed bytes are never held whole; null where the frame's inner compressor is one only numcodecs decodes
 * (the array is then read through zarrita from here on).
 * @param {import("./zarr-store.js").ZarrStore} store
 * @param {import("./zarr-metadata.js").ZarrArrayEntry} entry
 * @param {number[]} coords
 * @param {import("./zarr-store.js").ReadContext} context
 * @returns {Promise<import("zarrita").Chunk<any> | null>}
 */
async function streamedChunk(store, entry, coords, context) {
  const key = streamKeyOf(entry, coords);
  const bytes = await store.stream(key, (parts) => decodeBloscStream(parts, takeBuffer), context);
  if (bytes === null) {
    entry.streamedKey = undefined;
    return null;
  }
  const Type = ARRAY_TYPES[entry.variable.type];
  if (bytes.byteLength % Type.BYTES_PER_ELEMENT !== 0) {
    throw new Error(`${bytes.byteLength} bytes are not a whole number of ${entry.variable.type} values`);
  }
  const data = new Type(
    /** @type {ArrayBuffer} */ (bytes.buffer),
    bytes.byteOffset,
    bytes.byteLength / Type.BYTES_PER_ELEMENT,
  );
  return { data, shape: entry.array.chunks, stride: cOrderStrides(entry.array.chunks) };
}

/**
 * Reads a chunk of plain Blosc frames as a stream and copies each decoded block's part inside the slab (start,
 * count) into the slab, so that neither its compressed nor its decoded bytes are held whole (an ARCO-ERA5 chunk is
 * 154 MB decoded; Hato's crop of it 1.8 MB); false where the frame's inner compressor is one only numcodecs decodes
 * (the array is then read through zarrita from here on).
 * @param {string} location
 * @param {import("./zarr-store.js").ZarrStore} store
 * @param {import("./zarr-metadata.js").ZarrArrayEntry} entry
 * @param {number[]} coords
 * @param {number[]} start
 * @param {number[]} count
 * @param {import("./types.js").TypedArray} out
 * @returns {Promise<boolean>}
 */
async function streamedIntoSlab(location, store, entry, coords, start, count, out) {
  if (!entry.streamedKey) return false;
  const key = streamKeyOf(entry, coords);
  const chunkShape = entry.array.chunks;
  const Type = ARRAY_TYPES[entry.variable.type];
  const expected = chunkShape.reduce((a, b) => a * b, 1) * Type.BYTES_PER_ELEMENT;
  /** @type {import("./zarr-store.js").ReadContext} */
  const context = {};
  const begin = (/** @type {number} */ nbytes) => {
    if (nbytes !== expected) {
      const values = nbytes / Type.BYTES_PER_ELEMENT;
      throw new DataError(
        location,
        `chunk "${context.key}" cannot be decoded (it gives ${values} values; its shape [${chunkShape}] holds ${expected / Type.BYTES_PER_ELEMENT})`,
      );
    }
  };
  const onBlock = (/** @type {number} */ byteStart, /** @type {Uint8Array} */ bytes) => {
    if (byteStart % Type.BYTES_PER_ELEMENT !== 0 || bytes.byteLength % Type.BYTES_PER_ELEMENT !== 0) {
      throw new Error(
        `a block of ${bytes.byteLength} bytes at byte ${byteStart} splits a ${entry.variable.type} value`,
      );
    }
    const values = new Type(
      /** @type {ArrayBuffer} */ (bytes.buffer),
      bytes.byteOffset,
      bytes.byteLength / Type.BYTES_PER_ELEMENT,
    );
    copyRunIntersection(values, byteStart / Type.BYTES_PER_ELEMENT, coords, chunkShape, start, count, out);
  };
  const elementBytes = Type.BYTES_PER_ELEMENT;
  // Blocks with nothing in the slab are not decoded (most of a global chunk, for a crop).
  const wants = (/** @type {number} */ byteStart, /** @type {number} */ size) =>
    runMeetsSlab(byteStart / elementBytes, Math.ceil(size / elementBytes), coords, chunkShape, start, count);
  let decoded;
  try {
    decoded = await store.stream(key, (parts) => decodeBloscStreamBlocks(parts, begin, onBlock, wants), context);
  } catch (error) {
    if (error instanceof DataError) throw error;
    const problem = error instanceof Error ? error.message : String(error);
    throw new DataError(location, `chunk "${context.key ?? key}" cannot be decoded (${problem})`);
  }
  if (!decoded) entry.streamedKey = undefined;
  return decoded;
}

/**
 * Visits the rows (along the last axis) of a run of a chunk's elements, `length` of them from the chunk's element
 * `first` on in C order, that lie in the slab (start, count), each cut to the slab: `visit(from, until, to)` gets the
 * run's part [from, until) in chunk elements and where it goes in the slab; true from it stops the visit.
 * @param {number} first
 * @param {number} length
 * @param {number[]} coords the chunk's grid coordinates
 * @param {number[]} chunkShape
 * @param {number[]} start
 * @param {number[]} count
 * @param {(from: number, until: number, to: number) => boolean | void} visit
 */
function forEachRowInSlab(first, length, coords, chunkShape, start, count, visit) {
  const inner = chunkShape.length - 1;
  const rowLength = chunkShape[inner];
  const outStrides = cOrderStrides(count);
  // The slab's columns along the last axis, in the chunk's own column numbers.
  const columnLow = Math.max(0, start[inner] - coords[inner] * rowLength);
  const columnHigh = Math.min(rowLength, start[inner] + count[inner] - coords[inner] * rowLength);
  if (columnHigh <= columnLow) return;
  const end = first + length;
  for (let row = Math.floor(first / rowLength); row * rowLength < end; row++) {
    // The row's index along the other axes, in the slab: outside it on any axis, the row is passed over.
    let to = 0;
    let rest = row;
    let inside = true;
    for (let axis = inner - 1; axis >= 0; axis--) {
      const local = rest % chunkShape[axis];
      rest = (rest - local) / chunkShape[axis];
      const offset = coords[axis] * chunkShape[axis] + local - start[axis];
      if (offset < 0 || offset >= count[axis]) {
        inside = false;
        break;
      }
      to += offset * outStrides[axis];
    }
    if (!inside) continue;
    const rowStart = row * rowLength;
    const from = Math.max(rowStart + columnLow, first);
    const until = Math.min(rowStart + columnHigh, end);
    if (until <= from) continue;
    to += (coords[inner] * rowLength + from - rowStart - start[inner]) * outStrides[inner];
    if (visit(from, until, to)) return;
  }
}

/**
 * Copies the part inside the slab (start, count) of a run of a chunk's values, `values` from the chunk's element
 * `first` on in C order, into the slab.
 * @param {import("./types.js").TypedArray} values
 * @param {number} first
 * @param {number[]} coords the chunk's grid coordinates
 * @param {number[]} chunkShape
 * @param {number[]} start
 * @param {number[]} count
 * @param {import("./types.js").TypedArray} out
 */
export function copyRunIntersection(values, first, coords, chunkShape, start, count, out) {
  if (chunkShape.length === 0) {
    if (values.length > 0) /** @type {any} */ (out)[0] = values[0];
    return;
  }
  forEachRowInSlab(first, values.length, coords, chunkShape, start, count, (from, until, to) => {
    /** @type {any} */ (out).set(values.subarray(from - first, until - first), to);
  });
}

/**
 * Whether any of a run of a chunk's elements (`length` from element `first` on, C order) lies in the slab.
 * @param {number} first
 * @param {number} length
 * @param {number[]} coords
 * @param {number[]} chunkShape
 * @param {number[]} start
 * @param {number[]} count
 */
export function runMeetsSlab(first, length, coords, chunkShape, start, count) {
  if (chunkShape.length === 0) return length > 0;
  let meets = false;
  forEachRowInSlab(first, length, coords, chunkShape, start, count, () => (meets = true));
  return meets;
}

/**
 * Copies the part of a chunk inside the slab (start, count) into the slab, in C order.
 * @param {import("zarrita").Chunk<any>} chunk
 * @param {number[]} coords the chunk's grid coordinates
 * @param {number[]} chunkShape
 * @param {number[]} start
 * @param {number[]} count
 * @param {import("./types.js").TypedArray} out
 */
function copyIntersection(chunk, coords, chunkShape, start, count, out) {
  const rank = start.length;
  const data = /** @type {any} */ (chunk.data);
  if (rank === 0) {
    /** @type {any} */ (out)[0] = data[0];
    return;
  }
  const low = coords.map((coord, axis) => Math.max(start[axis], coord * chunkShape[axis]));
  const high = coords.map((coord, axis) => Math.min(start[axis] + count[axis], (coord + 1) * chunkShape[axis]));
  const outStrides = cOrderStrides(count);
  const inner = rank - 1;
  const runLength = high[inner] - low[inner];
  const index = low.slice();
  for (;;) {
    let from = 0;
    let to = 0;
    for (let axis = 0; axis < rank; axis++) {
      from += (index[axis] - coords[axis] * chunkShape[axis]) * chunk.stride[axis];
      to += (index[axis] - start[axis]) * outStrides[axis];
    }
    if (chunk.stride[inner] === 1) {
      /** @type {any} */ (out).set(data.subarray(from, from + runLength), to);
    } else {
      for (let i = 0; i < runLength; i++) /** @type {any} */ (out)[to + i] = data[from + i * chunk.stride[inner]];
    }
    let axis = inner - 1;
    for (; axis >= 0; axis--) {
      index[axis] += 1;
      if (index[axis] < high[axis]) break;
      index[axis] = low[axis];
    }
    if (axis < 0) return;
  }
}

/**
 * Every chunk grid coordinate from `firsts` to `lasts` inclusive, in C order.
 * @param {number[]} firsts
 * @param {number[]} lasts
 */
function chunkCoordinates(firsts, lasts) {
  /** @type {number[][]} */
  let all = [[]];
  for (let axis = 0; axis < firsts.length; axis++) {
    /** @type {number[][]} */
    const longer = [];
    for (const prefix of all)
      for (let coord = firsts[axis]; coord <= lasts[axis]; coord++) longer.push([...prefix, coord]);
    all = longer;
  }
  return all;
}

/** @param {import("./types.js").Variable} variable */
function elementBytes(variable) {
  return ARRAY_TYPES[variable.type]?.BYTES_PER_ELEMENT ?? 8;
}

/**
 * The dimensions of the store, from the arrays' dimension names; one name with two sizes is an error.
 * @param {string} location
 * @param {{ variable: import("./types.js").Variable }[]} arrays
 * @returns {import("./types.js").Dimension[]}
 */
function dimensionsOf(location, arrays) {
  /** @type {Map<string, { size: number, array: string }>} */
  const sizes = new Map();
  for (const { variable } of arrays) {
    variable.dimensions.forEach((name, axis) => {
      const known = sizes.get(name);
      if (known && known.size !== variable.shape[axis]) {
        throw new DataError(
          location,
          `dimension "${name}" is ${known.size} long in "${known.array}" but ${variable.shape[axis]} in "${variable.name}"`,
        );
      }
      if (!known) sizes.set(name, { size: variable.shape[axis], array: variable.name });
    });
  }
  return [...sizes].map(([name, { size }]) => ({ name, size, unlimited: false }));
}
