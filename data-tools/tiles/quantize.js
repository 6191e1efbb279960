// @ts-check
// Linear quantization of one variable at one time step to 8- or 16-bit codes.
// The largest code (2^bits − 1) is kept for missing data so that a decoder
// needs no second channel (and no alpha, which browsers premultiply).

/**
 * @typedef {8 | 16} Bits
 * @typedef {{ offset: number, scale: number, min: number, max: number, validCount: number }} Quantization
 *   value = offset + scale × code; min/max over the valid (non-NaN) values; validCount = their number.
 */

/**
 * The code that stands for missing data: 2^bits − 1.
 * @param {Bits} bits
 * @returns {number}
 */
export function missingCodeFor(bits) {
  return bits === 16 ? 65535 : 255;
}

/**
 * The quantization of one time step: offset = min, scale = (max − min)/(2^bits − 2), scale = 1 when max = min.
 * With no valid value at all, min/max/offset are NaN and validCount is 0; the caller decides whether that is an error.
 * O(n), one pass.
 * @param {Float32Array} values NaN = missing
 * @param {Bits} bits
 * @returns {Quantization}
 */
export function quantizationFor(values, bits) {
  let min = Infinity;
  let max = -Infinity;
  let validCount = 0;
  for (let i = 0; i < values.length; i++) {
    const value = values[i];
    if (Number.isNaN(value)) continue;
    validCount++;
    if (value < min) min = value;
    if (value > max) max = value;
  }
  if (validCount === 0) return { offset: NaN, scale: 1, min: NaN, max: NaN, validCount };
  const scale = max > min ? (max - min) / (missingCodeFor(bits) - 1) : 1;
  return { offset: min, scale, min, max, validCount };
}

/**
 * Codes for the values: round((value − offset)/scale), clamped to [0, 2^bits − 2]; NaN → the missing code.
 * The clamp only absorbs float rounding (values from another step's range are not expected).
 * @param {Float32Array} values
 * @param {Pick<Quantization, "offset" | "scale">} q
 * @param {Bits} bits
 * @returns {Uint8Array | Uint16Array}
 */
export function encodeCodes(values, q, bits) {
  return encodeMeasured(values, q, bits).codes;
}

/**
 * {@link encodeCodes} and, in the same pass, the worst |decoded − value| over the valid values, decoded exactly as a
 * reader does (into float32): never more than scale/2 plus one float32 rounding; 0 when no value is valid.
 * @param {Float32Array} values
 * @param {Pick<Quantization, "offset" | "scale">} q
 * @param {Bits} bits
 * @returns {{ codes: Uint8Array | Uint16Array, maxError: number }}
 */
export function encodeMeasured(values, q, bits) {
  const missing = missingCodeFor(bits);
  const largest = missing - 1;
  const codes = bits === 16 ? new Uint16Array(values.length) : new Uint8Array(values.length);
  const inverseScale = 1 / q.scale;
  let maxError = 0;
  for (let i = 0; i < values.length; i++) {
    const value = values[i];
    if (Number.isNaN(value)) {
      codes[i] = missing;
      continue;
    }
    const code = codeOf(value, q.offset, inverseScale, largest);
    codes[i] = code;
    const error = Math.abs(Math.fround(q.offset + q.scale * code) - value);
    if (error > maxError) maxError = error;
  }
  return { codes, maxError };
}

/**
 * @param {number} value not NaN
 * @param {number} offset
 * @param {number} inverseScale
 * @param {number} largest the largest valid code
 */
function codeOf(value, offset, inverseScale, largest) {
  const code = Math.round((value - offset) * inverseScale);
  return code < 0 ? 0 : code > largest ? largest : code;
}

/**
 * Values for the codes: offset + scale × code; the missing code → NaN.
 * @param {Uint8Array | Uint16Array | ArrayLike<number>} codes
 * @param {Pick<Quantization, "offset" | "scale">} q
 * @param {Bits} bits
 * @returns {Float32Array}
 */
export function decodeCodes(codes, q, bits) {
  const missing = missingCodeFor(bits);
  const values = new Float32Array(codes.length);
  for (let i = 0; i < codes.length; i++) {
    const code = codes[i];
    values[i] = code === missing ? NaN : q.offset + q.scale * code;
  }
  return values;
}

/**
 * The worst |decoded − value| over the valid values (see {@link encodeMeasured}). 0 when there is no valid value.
 * @param {Float32Array} values
 * @param {Pick<Quantization, "offset" | "scale">} q
 * @param {Bits} bits
 * @returns {number}
 */
export function maxErrorOf(values, q, bits) {
  return encodeMeasured(values, q, bits).maxError;
}
