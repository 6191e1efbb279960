/**
 * The TypeScript twin of glsl/common/depthPacking.chunk.glsl: a depth in [0, 1] as the three bytes of a 24-bit
 * integer (high byte first, in r, g, b of an RGBA8 texel) and back, with the shader's float32 arithmetic
 * (Math.fround after each operation that rounds on the GPU). The particles' draw packs the nearest particle's
 * depth this way for the volume's fusion chunk; tests hold both to this file.
 */

// Read once: in a sandboxed realm (jest's vm contexts) every `Math.x` lookup in a hot loop costs ~100x the call.
const { floor, fround, max, min } = Math;

/** 2^24 − 1: the largest 24-bit value, which depth 1 maps to. */
export const DEPTH_PACKING_MAX = 16777215;

/**
 * Writes the r, g, b bytes of `depth` (clamped to [0, 1]) and alpha 255 into `out` at `offset`, as the GPU
 * stores `packDepth24(depth)` in an RGBA8 target. `depth` is rounded to float32 first, as a shader holds it.
 */
export function packDepth24(depth: number, out: Uint8Array, offset = 0): Uint8Array {
  const clamped = min(max(fround(depth), 0), 1);
  const depth24 = floor(fround(clamped * DEPTH_PACKING_MAX));
  // Whole numbers below 2^24 and divisions by powers of two: exact in float32, so no rounding below.
  const high = floor(depth24 / 65536);
  const middle = floor((depth24 - high * 65536) / 256);
  out[offset] = high;
  out[offset + 1] = middle;
  out[offset + 2] = depth24 - high * 65536 - middle * 256;
  out[offset + 3] = 255;
  return out;
}

/**
 * The depth `unpackDepth24` reads from the r, g, b bytes of `texel` at `offset` (alpha is not read), in float32.
 * A GPU that divides by multiplying with the reciprocal may differ from this in the last bit.
 */
export function unpackDepth24(texel: ArrayLike<number>, offset = 0): number {
  return fround((texel[offset] * 65536 + texel[offset + 1] * 256 + texel[offset + 2]) / DEPTH_PACKING_MAX);
}
