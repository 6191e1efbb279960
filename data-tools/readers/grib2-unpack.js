// @ts-check
// GRIB2 data packings: simple (template 5.0), complex (5.2), complex with spatial differencing (5.3)
// and CCSDS (5.42), each giving the packed integers X of one field, scaled to Y = (R + X·2^E)·10^-D
// and spread over the grid by the bitmap (missing points NaN).
import { BitReader } from "./grib2-bits.js";
import { decodeCcsds } from "./grib2-ccsds.js";
import { GribProblem } from "./grib2-sections.js";

/** Packings read, by template number of section 5, with ecCodes' names for messages. */
export const PACKINGS = new Map([
  [0, "simple (grid_simple)"],
  [2, "complex (grid_complex)"],
  [3, "complex with spatial differencing (grid_complex_spatial_differencing)"],
  [42, "CCSDS (grid_ccsds)"],
]);

/** Names of packings that are recognised but not decoded, for the refusal. */
export const UNREAD_PACKINGS = new Map([
  [4, "IEEE floating point (grid_ieee)"],
  [40, "JPEG 2000 (grid_jpeg)"],
  [41, "PNG (grid_png)"],
  [50, "spectral (spectral_simple)"],
  [51, "spectral complex (spectral_complex)"],
  [61, "simple with logarithm preprocessing"],
]);

/** @typedef {import("./grib2-sections.js").Representation} Representation */

/** Section 5's length for each template read: the fields it must hold. */
const TEMPLATE_BYTES = new Map([
  [0, 21],
  [2, 47],
  [3, 49],
  [42, 25],
]);

/**
 * Why a representation cannot be decoded, or undefined. Checked when the file is opened.
 * @param {Representation} representation
 */
export function packingProblem(representation) {
  const { template, bits, bytes } = representation;
  const needed = TEMPLATE_BYTES.get(template);
  if (needed === undefined) {
    return `packing 5.${template}${UNREAD_PACKINGS.has(template) ? ` (${UNREAD_PACKINGS.get(template)})` : ""} is not read`;
  }
  if (bytes.length < needed)
    return `section 5 is ${bytes.length} bytes, shorter than template 5.${template}'s ${needed}`;
  if (bits > 32) return `${bits} bits per value (at most 32 are read)`;
  if (!Number.isFinite(representation.reference)) return "its reference value is not a finite number";
  if (template === 3 && ![1, 2].includes(bytes[47])) return `spatial differencing of order ${bytes[47]}`;
  return undefined;
}

/**
 * The integers of simple packing: `count` values of `bits` bits each.
 * @param {Uint8Array} data @param {number} count @param {number} bits
 */
function unpackSimple(data, count, bits) {
  const reader = new BitReader(data);
  reader.require(count * bits);
  const packed = new Float64Array(count);
  for (let i = 0; i < count; i++) packed[i] = reader.read(bits);
  return packed;
}

/**
 * The integers of complex packing, with NaN where missing-value management marks a value missing
 * (NCEP's way of masking without a bitmap); spatial differencing undone for template 5.3.
 * @param {Uint8Array} data @param {number} count @param {Representation} representation
 */
function unpackComplex(data, count, { template, bits, bytes }) {
  const missingManagement = bytes[22];
  const groups = ((bytes[31] << 24) | (bytes[32] << 16) | (bytes[33] << 8) | bytes[34]) >>> 0;
  const [widthReference, widthBits] = [bytes[35], bytes[36]];
  const lengthReference = ((bytes[37] << 24) | (bytes[38] << 16) | (bytes[39] << 8) | bytes[40]) >>> 0;
  const [lengthIncrement, lastLength, lengthBits] = [
    bytes[41],
    ((bytes[42] << 24) | (bytes[43] << 16) | (bytes[44] << 8) | bytes[45]) >>> 0,
    bytes[46],
  ];
  if (groups > count || (count > 0 && groups === 0)) {
    throw new GribProblem(`complex packing of ${count} values in ${groups} groups`);
  }
  const reader = new BitReader(data);
  const order = template === 3 ? bytes[47] : 0;
  const extraOctets = template === 3 ? bytes[48] : 0;
  const firstValues = [];
  let minimum = 0;
  if (order > 0) {
    if (extraOctets < 1 || extraOctets > 4)
      throw new GribProblem(`${extraOctets} octets per spatial-difference descriptor`);
    const signed = () => {
      const value = reader.read(extraOctets * 8);
      const sign = 2 ** (extraOctets * 8 - 1);
      return value >= sign ? -(value - sign) : value;
    };
    for (let i = 0; i < order; i++) firstValues.push(signed());
    minimum = signed();
  }
  reader.require(groups * (bits + widthBits + lengthBits));
  const references = new Float64Array(groups);
  for (let g = 0; g < groups; g++) references[g] = reader.read(bits);
  reader.align();
  const widths = new Uint8Array(groups);
  for (let g = 0; g < groups; g++) {
    const width = widthReference + reader.read(widthBits);
    if (width > 32) throw new GribProblem(`a group of ${width}-bit values`);
    widths[g] = width;
  }
  reader.align();
  const lengths = new Float64Array(groups);
  let total = 0;
  for (let g = 0; g < groups; g++) {
    // The last group's scaled length is stored too, but its true length comes from section 5.
    const scaled = lengthReference + reader.read(lengthBits) * lengthIncrement;
    lengths[g] = g === groups - 1 ? lastLength : scaled;
    total += lengths[g];
  }
  reader.align();
  if (total !== count) throw new GribProblem(`complex packing groups hold ${total} values, not ${count}`);
  let needed = 0;
  for (let g = 0; g < groups; g++) needed += widths[g] * lengths[g];
  reader.require(needed);
  const packed = new Float64Array(count);
  const allOnes = 2 ** bits - 1;
  let at = 0;
  for (let g = 0; g < groups; g++) {
    const [reference, width, length] = [references[g], widths[g], lengths[g]];
    const groupMissing = 2 ** width - 1;
    for (let i = 0; i < length; i++, at++) {
      if (width === 0) {
        const missing =
          (missingManagement >= 1 && reference === allOnes) || (missingManagement === 2 && reference === allOnes - 1);
        packed[at] = missing ? NaN : reference;
        continue;
      }
      const value = reader.read(width);
      const missing =
        (missingManagement >= 1 && value === groupMissing) || (missingManagement === 2 && value === groupMissing - 1);
      packed[at] = missing ? NaN : reference + value;
    }
  }
  if (order > 0) undoSpatialDifferencing(packed, order, firstValues, minimum);
  return packed;
}

/**
 * Integrates the first- or second-order differences back into values, over the values present only.
 * @param {Float64Array} packed @param {number} order @param {number[]} firstValues @param {number} minimum
 */
function undoSpatialDifferencing(packed, order, firstValues, minimum) {
  let seen = 0;
  let [previous, beforePrevious] = [0, 0];
  for (let i = 0; i < packed.length; i++) {
    if (Number.isNaN(packed[i])) continue;
    let value;
    if (seen < order) value = firstValues[seen];
    else if (order === 1) value = packed[i] + minimum + previous;
    else value = packed[i] + minimum + 2 * previous - beforePrevious;
    beforePrevious = previous;
    previous = value;
    packed[i] = value;
    seen++;
  }
}

/**
 * Decodes one field onto its grid.
 * @param {Representation} representation
 * @param {Uint8Array} data section 7's data bytes
 * @param {Uint8Array | null} bitmap section 6's bitmap bytes, one bit per grid point
 * @param {number} points grid points
 * @returns {Float32Array} in storage order, NaN where the bitmap or the packing marks a point missing
 */
export function unpackField(representation, data, bitmap, points) {
  const { template, values: count, reference, binaryScale, decimalScale, bits, bytes } = representation;
  const present = bitmap ? countBits(bitmap, points) : points;
  if (present !== count) {
    throw new GribProblem(`section 5 codes ${count} values but the ${bitmap ? "bitmap marks" : "grid has"} ${present}`);
  }
  /** @type {Float64Array} */
  let packed;
  if (bits === 0 && template !== 2 && template !== 3) packed = new Float64Array(count);
  else if (template === 0) packed = unpackSimple(data, count, bits);
  else if (template === 42) {
    packed = decodeCcsds(data, count, {
      bits,
      flags: bytes[21],
      blockSize: bytes[22],
      rsi: (bytes[23] << 8) | bytes[24],
    });
  } else packed = unpackComplex(data, count, representation);
  const binary = 2 ** binaryScale;
  const decimal = 10 ** -decimalScale;
  const out = new Float32Array(points);
  let next = 0;
  for (let i = 0; i < points; i++) {
    out[i] = !bitmap || bitmap[i >>> 3] & (0x80 >>> (i & 7)) ? (reference + packed[next++] * binary) * decimal : NaN;
  }
  // Only corrupt scale factors overflow float32; a value the writer packed never does.
  for (let i = 0; i < points; i++) {
    if (Math.abs(out[i]) === Infinity) {
      throw new GribProblem(`the scale factors (E = ${binaryScale}, D = ${decimalScale}) give values beyond float32`);
    }
  }
  return out;
}

/** @param {Uint8Array} bitmap @param {number} points */
function countBits(bitmap, points) {
  if (bitmap.length * 8 < points) throw new GribProblem(`the bitmap covers ${bitmap.length * 8} of ${points} points`);
  let count = 0;
  for (let i = 0; i < points; i++) if (bitmap[i >>> 3] & (0x80 >>> (i & 7))) count++;
  return count;
}
