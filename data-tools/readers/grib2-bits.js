// @ts-check
// Big-endian bit reading for GRIB2 data sections, which pack values of any width back to back.
import { GribProblem } from "./grib2-sections.js";

/** Positions are kept in bits in a 32-bit unsigned shift; larger sections are refused up front. */
const MAX_BYTES = 2 ** 28;

export class BitReader {
  /** @param {Uint8Array} bytes */
  constructor(bytes) {
    if (bytes.length >= MAX_BYTES) throw new GribProblem(`a data section of ${bytes.length} bytes is too large`);
    this.bytes = bytes;
    this.position = 0;
    this.limit = bytes.length * 8;
  }

  /** Bits left to read. */
  remaining() {
    return this.limit - this.position;
  }

  /** @param {number} bits how many must still be there */
  require(bits) {
    if (bits > this.remaining()) throw new GribProblem("the data section ends before its values do (cut or corrupt)");
  }

  /**
   * An unsigned integer of `width` bits (0 to 32), kept exact by multiplying rather than shifting.
   * @param {number} width
   */
  read(width) {
    this.require(width);
    let value = 0;
    let left = width;
    while (left > 0) {
      const offset = this.position & 7;
      const take = Math.min(8 - offset, left);
      const byte = this.bytes[this.position >>> 3];
      value = value * (1 << take) + ((byte >>> (8 - offset - take)) & ((1 << take) - 1));
      this.position += take;
      left -= take;
    }
    return value;
  }

  /** A fundamental-sequence code word (CCSDS 121.0): the count of 0 bits before the next 1. */
  readUnary() {
    const start = this.position;
    while (this.position < this.limit) {
      const offset = this.position & 7;
      const rest = (this.bytes[this.position >>> 3] << offset) & 0xff;
      if (rest !== 0) {
        this.position += Math.clz32(rest) - 24 + 1;
        return this.position - 1 - start;
      }
      this.position += 8 - offset;
    }
    throw new GribProblem("the data section ends inside a code word (cut or corrupt)");
  }

  /** Skips to the next byte boundary, where GRIB2 starts each part of a complex-packed section. */
  align() {
    this.position = Math.min(this.limit, (this.position + 7) & ~7);
  }
}
