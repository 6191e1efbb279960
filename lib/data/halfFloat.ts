/**
 * IEEE 754 binary16 ("half float") encoding for R16F textures.
 *
 * Missing data stays NaN (a quiet NaN, 0x7E00 with the sign kept): the
 * shaders test `isnan()` on the filtered value, since linear filtering spreads
 * a NaN texel to every sample that touches it. Values beyond ±65504 become ±Infinity.
 */

const float32 = new Float32Array(1);
const bits32 = new Uint32Array(float32.buffer);

/** Largest finite half float. */
export const HALF_FLOAT_MAX = 65504;

/**
 * The binary16 bits nearest to `value` (round half to even, via float32).
 *
 * Performance: no allocation.
 */
export function toHalfBits(value: number): number {
  float32[0] = value;
  const x = bits32[0];
  const sign = (x >>> 16) & 0x8000;
  const exponent = (x >>> 23) & 0xff;
  const mantissa = x & 0x7fffff;
  if (exponent === 0xff) return sign | 0x7c00 | (mantissa === 0 ? 0 : 0x200 | (mantissa >>> 13));
  const halfExponent = exponent - 127 + 15;
  if (halfExponent >= 0x1f) return sign | 0x7c00;
  if (halfExponent <= 0) {
    // Subnormal half: the implicit bit joins the mantissa, shifted past the exponent deficit.
    if (halfExponent < -10) return sign;
    const full = mantissa | 0x800000;
    const shift = 14 - halfExponent;
    return sign | roundShifted(full, shift);
  }
  // A carry out of the mantissa correctly bumps the exponent (up to Infinity).
  return sign | ((halfExponent << 10) + roundShifted(mantissa, 13));
}

/** `value >> shift`, rounded half to even. */
function roundShifted(value: number, shift: number): number {
  const truncated = value >>> shift;
  const remainder = value & ((1 << shift) - 1);
  const half = 1 << (shift - 1);
  return remainder > half || (remainder === half && (truncated & 1) === 1) ? truncated + 1 : truncated;
}

/** The number binary16 `bits` stand for. Performance: no allocation. */
export function fromHalfBits(bits: number): number {
  const sign = bits & 0x8000 ? -1 : 1;
  const exponent = (bits >>> 10) & 0x1f;
  const mantissa = bits & 0x3ff;
  if (exponent === 0) return sign * mantissa * 2 ** -24;
  if (exponent === 0x1f) return mantissa === 0 ? sign * Infinity : NaN;
  return sign * (1 + mantissa / 1024) * 2 ** (exponent - 15);
}

/**
 * Encodes `source` into `target` (same length) as binary16 bits.
 *
 * Performance: O(n), no allocation; returns `target`.
 */
export function encodeHalfFloats(source: ArrayLike<number>, target: Uint16Array): Uint16Array {
  for (let i = 0; i < source.length; i++) target[i] = toHalfBits(source[i]);
  return target;
}
