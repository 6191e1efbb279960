// @ts-check
// The Blosc codec (zarr-python 2's default compressor, common in stores written by xarray) decoded in JavaScript for its
// common inner compressors, LZ4 and zlib (Node's native zlib), with byte shuffle: as the bytes arrive, straight
// into one output buffer, or block by block to a sink that keeps only what it needs (zarr.js: a crop of a 154 MB
// chunk costs one block).
// Other inner compressors (zstd, blosclz, snappy) and bit shuffle go to numcodecs' WebAssembly
// build of c-blosc, which is correct but keeps a heap of both sizes for the rest of the run.
// The frame is c-blosc 1.x's (README_HEADER.rst): a 16-byte header, block offsets, then each block
// as one stream or, where the compressor split it, one stream per byte of the element type.
import { inflateSync } from "node:zlib";
import { giveBack, takeBuffer } from "./buffer-pool.js";
import { decompressLz4Block } from "./lz4-block.js";

const FLAG_SHUFFLE = 0x01;
const FLAG_MEMCPYED = 0x02;
const FLAG_BITSHUFFLE = 0x04;
const FLAG_DONT_SPLIT = 0x10;
const FORMAT_LZ4 = 1;
const FORMAT_ZLIB = 3;
const HEADER_BYTES = 16;
/** c-blosc splits a block into one stream per byte of the type only for types up to this size... */
const MAX_SPLITS = 16;
/** ...and blocks of at least this many elements. */
const MIN_SPLIT_ELEMENTS = 128;
const LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

/**
 * Bytes of a frame by absolute offset, asked for in increasing order only, so that a stream need not be held
 * whole.
 * @typedef {{ read: (from: number, to: number) => Promise<Uint8Array> }} FrameSource
 */

/**
 * Decodes a whole Blosc frame, or returns null where its compressor or filter is not one decoded here.
 * @param {Uint8Array} frame
 * @param {(length: number) => Uint8Array} [allocate] where the decoded bytes go
 * @returns {Promise<Uint8Array | null>}
 * @throws {Error} for a corrupted frame
 */
export function decodeBloscFrame(frame, allocate) {
  return decodeBlosc(
    {
      read: async (from, to) => {
        if (to > frame.length) throw new Error(`Blosc frame ends at byte ${frame.length}, before ${to}`);
        return frame.subarray(from, to);
      },
    },
    allocate,
  );
}

/**
 * Decodes a Blosc frame arriving in parts (a file or HTTP body stream), holding one block's compressed
 * bytes at a time; null where its compressor or filter is not one decoded here (the parts are then unread).
 * @param {AsyncIterable<Uint8Array>} parts
 * @param {(length: number) => Uint8Array} [allocate]
 * @returns {Promise<Uint8Array | null>}
 */
export function decodeBloscStream(parts, allocate) {
  return decodeBlosc(streamSource(parts), allocate);
}

/**
 * Decodes a Blosc frame arriving in parts block by block, handing each decoded block to `onBlock` (its first byte's
 * offset in the decoded data, its bytes, valid only during the call) instead of building the whole: a reader that
 * needs part of a chunk holds one block, not the chunk. `begin` is told the decoded size first; a block for which
 * `wants(start, size)` is false is passed over undecoded. False where the frame's compressor or filter is not one
 * decoded here (the parts are then unread).
 * @param {AsyncIterable<Uint8Array>} parts
 * @param {(nbytes: number) => void} begin
 * @param {(start: number, bytes: Uint8Array) => void} onBlock
 * @param {(start: number, size: number) => boolean} [wants]
 * @returns {Promise<boolean>}
 */
export async function decodeBloscStreamBlocks(parts, begin, onBlock, wants = () => true) {
  const decoded = await decodeBlosc(streamSource(parts), undefined, { begin, onBlock, wants });
  return decoded !== null;
}

/**
 * @typedef {{
 *   begin: (nbytes: number) => void,
 *   onBlock: (start: number, bytes: Uint8Array) => void,
 *   wants: (start: number, size: number) => boolean,
 * }} BlockSink
 */

/**
 * @param {FrameSource} source
 * @param {(length: number) => Uint8Array} [allocate]
 * @param {BlockSink} [sink] where the decoded blocks go instead of one output (then an empty array is returned)
 * @returns {Promise<Uint8Array | null>}
 */
async function decodeBlosc(source, allocate = (length) => new Uint8Array(length), sink) {
  const header = await source.read(0, HEADER_BYTES);
  const view = new DataView(header.buffer, header.byteOffset, header.byteLength);
  const flags = header[2];
  const typesize = header[3];
  const nbytes = view.getUint32(4, true);
  const blocksize = view.getUint32(8, true);
  const cbytes = view.getUint32(12, true);
  const format = flags >>> 5;
  const copied = (flags & FLAG_MEMCPYED) !== 0;
  if (!copied && ((format !== FORMAT_LZ4 && format !== FORMAT_ZLIB) || flags & FLAG_BITSHUFFLE)) return null;
  sink?.begin(nbytes);
  if (copied) {
    if (cbytes < HEADER_BYTES + nbytes) throw new Error("Blosc frame ends inside its copied data");
    const bytes = await source.read(HEADER_BYTES, HEADER_BYTES + nbytes);
    if (sink) {
      sink.onBlock(0, bytes);
      return new Uint8Array(0);
    }
    const out = allocate(nbytes);
    out.set(bytes);
    return out;
  }
  if (nbytes === 0) return sink ? new Uint8Array(0) : allocate(0);
  if (blocksize === 0 || typesize === 0) throw new Error("Blosc frame has a zero block or type size");
  const blocks = Math.ceil(nbytes / blocksize);
  const firstBlockByte = HEADER_BYTES + 4 * blocks;
  if (firstBlockByte > cbytes) throw new Error("Blosc frame ends inside its block offsets");
  const offsetBytes = await source.read(HEADER_BYTES, firstBlockByte);
  const offsets = new DataView(offsetBytes.buffer, offsetBytes.byteOffset, offsetBytes.byteLength);
  // Threads may have written the blocks out of order: visit them by position in the frame.
  const order = Array.from({ length: blocks }, (_, block) => ({ block, at: offsets.getInt32(4 * block, true) }));
  order.sort((a, b) => a.at - b.at);
  // With a sink, each block is decoded (and unshuffled) into a block of scratch and handed over.
  const out = sink ? new Uint8Array(blocksize) : allocate(nbytes);
  const shuffled = (flags & FLAG_SHUFFLE) !== 0 && typesize > 1;
  const scratch = shuffled ? new Uint8Array(blocksize) : out;
  for (let index = 0; index < blocks; index++) {
    const { block, at } = order[index];
    const end = index + 1 < blocks ? order[index + 1].at : cbytes;
    if (at < firstBlockByte || end > cbytes || end <= at)
      throw new Error(`Blosc block ${block} starts outside the frame`);
    const bytes = await source.read(at, end);
    const start = block * blocksize;
    const size = Math.min(blocksize, nbytes - start);
    if (sink && !sink.wants(start, size)) continue;
    const outStart = sink ? 0 : start;
    const target = shuffled ? scratch.subarray(0, size) : out.subarray(outStart, outStart + size);
    const splits =
      !(flags & FLAG_DONT_SPLIT) &&
      typesize <= MAX_SPLITS &&
      size / typesize >= MIN_SPLIT_ELEMENTS &&
      size === blocksize
        ? typesize
        : 1;
    decodeBlock(bytes, block, format, splits, target);
    if (shuffled) unshuffleInto(target, typesize, out, outStart);
    sink?.onBlock(start, out.subarray(0, size));
  }
  return sink ? new Uint8Array(0) : out;
}

/**
 * One block: `splits` streams, each a 32-bit compressed length and that many bytes (stored as is where
 * compression did not pay), decoded into consecutive parts of `target`.
 * @param {Uint8Array} bytes the block's bytes in the frame
 * @param {number} block its index, for messages
 * @param {number} format
 * @param {number} splits
 * @param {Uint8Array} target
 */
function decodeBlock(bytes, block, format, splits, target) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const splitSize = target.length / splits;
  let ip = 0;
  for (let split = 0; split < splits; split++) {
    if (ip + 4 > bytes.length) throw new Error(`Blosc block ${block} ends inside a stream length`);
    const streamBytes = view.getInt32(ip, true);
    ip += 4;
    if (streamBytes < 0 || ip + streamBytes > bytes.length) throw new Error(`Blosc block ${block} runs past the frame`);
    const outStart = split * splitSize;
    if (streamBytes === splitSize) {
      target.set(bytes.subarray(ip, ip + streamBytes), outStart);
    } else if (format === FORMAT_LZ4) {
      decompressLz4Block(bytes, ip, ip + streamBytes, target, outStart, outStart + splitSize);
    } else {
      const inflated = inflateSync(bytes.subarray(ip, ip + streamBytes));
      if (inflated.length !== splitSize) throw new Error(`Blosc block ${block} inflates to the wrong size`);
      target.set(inflated, outStart);
    }
    ip += streamBytes;
  }
}

/**
 * A forward-only FrameSource over stream parts: parts are kept only until the bytes asked for have passed them.
 * @param {AsyncIterable<Uint8Array>} parts
 * @returns {FrameSource}
 */
function streamSource(parts) {
  const iterator = parts[Symbol.asyncIterator]();
  /** @type {Uint8Array[]} */
  let held = [];
  let heldStart = 0;
  let heldEnd = 0;
  return {
    async read(from, to) {
      if (from < heldStart) throw new Error("Blosc frame read backwards");
      while (heldEnd < to) {
        const next = await iterator.next();
        if (next.done) throw new Error(`Blosc frame ends at byte ${heldEnd}, before ${to}`);
        held.push(next.value);
        heldEnd += next.value.length;
      }
      // Drop what lies wholly before `from`.
      while (held.length > 0 && heldStart + held[0].length <= from)
        heldStart += /** @type {Uint8Array} */ (held.shift()).length;
      const first = held[0];
      let bytes;
      if (from - heldStart + (to - from) <= first.length) {
        bytes = first.subarray(from - heldStart, to - heldStart);
      } else {
        bytes = new Uint8Array(to - from);
        let position = heldStart;
        for (const part of held) {
          const low = Math.max(from, position);
          const high = Math.min(to, position + part.length);
          if (high > low) bytes.set(part.subarray(low - position, high - position), low - from);
          position += part.length;
        }
      }
      return bytes;
    },
  };
}

/**
 * Undoes Blosc's byte shuffle of one block (byte b of every element stored together): element i's
 * byte b is at b·(elements) + i. Trailing bytes of a partial element were not shuffled.
 * @param {Uint8Array} block
 * @param {number} typesize
 * @param {Uint8Array} out
 * @param {number} offset where the block goes in `out`
 */
function unshuffleInto(block, typesize, out, offset) {
  const elements = Math.floor(block.length / typesize);
  if (typesize === 4 && LITTLE_ENDIAN && (out.byteOffset + offset) % 4 === 0) {
    // float32, the common case: one 32-bit store per element instead of four byte stores.
    const words = new Uint32Array(out.buffer, out.byteOffset + offset, elements);
    const [b1, b2, b3] = [elements, 2 * elements, 3 * elements];
    for (let element = 0; element < elements; element++) {
      words[element] =
        block[element] | (block[b1 + element] << 8) | (block[b2 + element] << 16) | (block[b3 + element] << 24);
    }
    out.set(block.subarray(elements * 4), offset + elements * 4);
    return;
  }
  for (let byte = 0; byte < typesize; byte++) {
    const from = byte * elements;
    for (let element = 0, to = offset + byte; element < elements; element++, to += typesize) {
      out[to] = block[from + element];
    }
  }
  const tail = elements * typesize;
  out.set(block.subarray(tail), offset + tail);
}

/**
 * A zarrita bytes-to-bytes codec for "blosc" that decodes here where it can and hands the rest to
 * numcodecs. Registered by zarr.js in place of zarrita's default.
 */
export class BloscCodec {
  kind = /** @type {const} */ ("bytes_to_bytes");

  /** @param {Record<string, unknown>} config */
  constructor(config) {
    this.config = config;
    /** @type {Promise<{ decode: (bytes: Uint8Array) => Promise<ArrayBufferView> }> | undefined} */
    this.fallback = undefined;
  }

  /** @param {Record<string, unknown>} config */
  static fromConfig(config) {
    return new BloscCodec(config);
  }

  /** @returns {Promise<Uint8Array>} */
  async encode() {
    throw new Error("typhoon-tiles reads Zarr stores; it does not write them");
  }

  /** @param {Uint8Array} bytes */
  async decode(bytes) {
    let decoded = await decodeBloscFrame(bytes, takeBuffer);
    if (!decoded) {
      this.fallback ??= import("numcodecs/blosc").then((module) =>
        /** @type {any} */ (module.default).fromConfig(this.config),
      );
      const codec = await this.fallback;
      // A copy: numcodecs may return a view into its WebAssembly heap.
      decoded = new Uint8Array(/** @type {Uint8Array} */ (await codec.decode(bytes)));
    }
    // The compressed bytes have no reader after this one.
    giveBack(bytes);
    return decoded;
  }
}
