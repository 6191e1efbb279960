// @ts-check
// The CCSDS 121.0-B adaptive entropy decoder (as libaec implements it) for GRIB2 template 5.42, the
// packing of ECMWF open data. Decodes the unsigned samples X of one field.
import { BitReader } from "./grib2-bits.js";
import { GribProblem } from "./grib2-sections.js";

/** libaec's option flags, as template 5.42 stores them. */
const AEC_DATA_SIGNED = 1;
const AEC_DATA_PREPROCESS = 8;
const AEC_RESTRICTED = 16;
const AEC_PAD_RSI = 32;
/** A zero-block code word of this value means "zeros to the end of the segment" (ROS). */
const ROS = 5;

/**
 * The second-extension option codes a pair (a, b) as m = (a + b)(a + b + 1)/2 + b; this inverts it.
 * @param {number} m
 */
function secondExtensionPair(m) {
  const sum = Math.floor((Math.sqrt(8 * m + 1) - 1) / 2);
  const second = m - (sum * (sum + 1)) / 2;
  return [sum - second, second];
}

/**
 * @param {Uint8Array} bytes section 7's data
 * @param {number} count samples to decode
 * @param {{ bits: number, flags: number, blockSize: number, rsi: number }} options
 * @returns {Float64Array}
 */
export function decodeCcsds(bytes, count, { bits, flags, blockSize, rsi }) {
  if (flags & AEC_DATA_SIGNED) throw new GribProblem("CCSDS packing with signed samples");
  if (![8, 16, 32, 64].includes(blockSize) || rsi < 1 || rsi > 4096 || bits > 32) {
    throw new GribProblem(`CCSDS packing with block size ${blockSize}, interval ${rsi}, ${bits} bits`);
  }
  const restricted = (flags & AEC_RESTRICTED) !== 0 && bits <= 4;
  const idLength = bits > 16 ? 5 : bits > 8 ? 4 : restricted ? (bits <= 2 ? 1 : 2) : 3;
  const uncompressedId = (1 << idLength) - 1;
  const preprocessed = (flags & AEC_DATA_PREPROCESS) !== 0;
  const xmax = 2 ** bits - 1;
  const reader = new BitReader(bytes);
  // Samples of one reference sample interval (rsi blocks): the decoder's unit, like libaec's buffer.
  const segment = new Float64Array(rsi * blockSize);
  const out = new Float64Array(count);
  let written = 0;
  let last = 0;
  while (written < count) {
    let filled = 0;
    let reference = preprocessed ? 1 : 0;
    for (let block = 0; block < rsi && written + filled < count; block++) {
      const id = reader.read(idLength);
      if (id === 0) {
        const secondExtension = reader.read(1) === 1;
        if (reference) segment[filled++] = reader.read(bits);
        if (secondExtension) {
          for (let i = reference; i < blockSize;) {
            const m = reader.readUnary();
            if (m > 90) throw new GribProblem("a CCSDS second-extension code is out of range");
            const [first, second] = secondExtensionPair(m);
            if ((i & 1) === 0) {
              segment[filled++] = first;
              i++;
            }
            segment[filled++] = second;
            i++;
          }
        } else {
          let zeroBlocks = reader.readUnary() + 1;
          if (zeroBlocks === ROS) zeroBlocks = Math.min(rsi - block, 64 - (block % 64));
          else if (zeroBlocks > ROS) zeroBlocks--;
          const zeros = zeroBlocks * blockSize - reference;
          if (filled + zeros > segment.length) throw new GribProblem("a CCSDS zero run overflows its interval");
          segment.fill(0, filled, filled + zeros);
          filled += zeros;
          block += zeroBlocks - 1;
        }
      } else if (id === uncompressedId) {
        reader.require(blockSize * bits);
        for (let i = 0; i < blockSize; i++) segment[filled++] = reader.read(bits);
      } else {
        const k = id - 1;
        if (reference) segment[filled++] = reader.read(bits);
        const first = filled;
        for (let i = reference; i < blockSize; i++) segment[filled++] = reader.readUnary() * 2 ** k;
        reader.require((filled - first) * k);
        for (let i = first; i < filled; i++) segment[i] += reader.read(k);
      }
      reference = 0;
    }
    const take = Math.min(filled, count - written);
    for (let i = 0; i < take; i++) {
      if (!preprocessed) out[written + i] = segment[i];
      else if (i === 0) out[written] = last = segment[0];
      else out[written + i] = last = unmap(segment[i], last, xmax);
    }
    written += take;
    if (flags & AEC_PAD_RSI) reader.align();
  }
  return out;
}

/**
 * Inverts the unit-delay predictor's mapping of a prediction error onto a non-negative integer.
 * @param {number} d mapped residual
 * @param {number} previous the previous sample
 * @param {number} xmax
 */
function unmap(d, previous, xmax) {
  const high = previous > xmax / 2;
  const theta = high ? xmax - previous : previous;
  if (Math.ceil(d / 2) <= theta) return previous + (d % 2 === 0 ? d / 2 : -(d + 1) / 2);
  return high ? xmax - d : d;
}
