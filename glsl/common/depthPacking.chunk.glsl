// Depth in [0, 1] packed into the rgb bytes of an RGBA8 texel, high byte in r, and back: the nearest particle's
// depth travels this way from the particle draw (glsl/particles/draw.frag.glsl) to the volume's fusion chunk
// (glsl/fusion/fusion.chunk.glsl). 24 bits: the depth is scaled to [0, 2^24 - 1] and truncated, so the round
// trip is off by less than one step of 1 / (2^24 - 1), and every 24-bit value comes back as itself.
// The alpha the caller stores marks "a depth was written"; these functions neither set nor read it.
// TypeScript twin, same arithmetic, with the round-trip tests: lib/fusion/depthPacking.ts.
// Expects nothing defined before it.

// 2^24 - 1: the largest 24-bit value, which depth 1 maps to.
const float DEPTH_PACKING_MAX = 16777215.0;

// rgb: the three bytes of floor(depth * (2^24 - 1)) as unsigned-normalized values; a: 1.
vec4 packDepth24(float depth) {
  float depth24 = floor(clamp(depth, 0.0, 1.0) * DEPTH_PACKING_MAX);
  float high = floor(depth24 / 65536.0);
  float middle = floor((depth24 - high * 65536.0) / 256.0);
  return vec4(high, middle, depth24 - high * 65536.0 - middle * 256.0, 255.0) / 255.0;
}

// The depth packDepth24 stored in rgb, read from an RGBA8 texel.
float unpackDepth24(vec4 texel) {
  vec3 bytes = floor(texel.rgb * 255.0 + 0.5);
  return (bytes.r * 65536.0 + bytes.g * 256.0 + bytes.b) / DEPTH_PACKING_MAX;
}
