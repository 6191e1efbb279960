// @ts-check
// LZ4 block decompression (the raw block format, no frame), as Blosc stores each compressed
// stream. Written out here because the WebAssembly decoder holds its input and output in a heap that
// never shrinks; this one writes straight into the caller's buffer.

/**
 * Decompresses one LZ4 block into `out[outStart, outEnd)`, which it must fill exactly.
 * @param {Uint8Array} src
 * @param {number} srcStart
 * @param {number} srcEnd
 * @param {Uint8Array} out
 * @param {number} outStart
 * @param {number} outEnd
 * @throws {Error} when the block is corrupted (a length or offset outside the buffers)
 */
export function decompressLz4Block(src, srcStart, srcEnd, out, outStart, outEnd) {
  let ip = srcStart;
  let op = outStart;
  for (;;) {
    if (ip >= srcEnd) throw new Error("LZ4 block ends early");
    const token = src[ip++];
    let literals = token >>> 4;
    if (literals === 15) {
      let byte;
      do {
        if (ip >= srcEnd) throw new Error("LZ4 block ends inside a literal length");
        byte = src[ip++];
        literals += byte;
      } while (byte === 255);
    }
    if (ip + literals > srcEnd || op + literals > outEnd) throw new Error("LZ4 literals run past the buffer");
    out.set(src.subarray(ip, ip + literals), op);
    ip += literals;
    op += literals;
    // The last sequence has literals only.
    if (ip === srcEnd) break;
    if (ip + 2 > srcEnd) throw new Error("LZ4 block ends inside a match offset");
    const offset = src[ip] | (src[ip + 1] << 8);
    ip += 2;
    let length = token & 15;
    if (length === 15) {
      let byte;
      do {
        if (ip >= srcEnd) throw new Error("LZ4 block ends inside a match length");
        byte = src[ip++];
        length += byte;
      } while (byte === 255);
    }
    length += 4;
    let from = op - offset;
    if (offset === 0 || from < outStart || op + length > outEnd) throw new Error("LZ4 match outside the buffer");
    if (offset >= length) {
      out.copyWithin(op, from, from + length);
      op += length;
    } else {
      // An overlapping match repeats the last `offset` bytes: copy byte by byte.
      for (const end = op + length; op < end;) out[op++] = out[from++];
    }
  }
  if (op !== outEnd) throw new Error(`LZ4 block gives ${op - outStart} bytes, ${outEnd - outStart} expected`);
}
