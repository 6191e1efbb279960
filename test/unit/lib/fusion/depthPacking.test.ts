// The 24-bit depth packing's TypeScript twin (lib/fusion/depthPacking.ts): every 24-bit value survives the round
// trip, a dense sweep of depths comes back within one step, and the ends and out-of-range depths are exact.
// The GLSL chunk is held to this twin on the GPU by test/render/shaders/depth-packing.test.js.
import { DEPTH_PACKING_MAX, packDepth24, unpackDepth24 } from "../../../../lib/fusion/depthPacking";

const texel = new Uint8Array(4);
// Read once: Math lookups inside jest's sandbox are slow enough to matter over millions of iterations.
const { abs, fround, max, SQRT2 } = Math;

test("every 24-bit value comes back as itself: bytes -> depth -> bytes", () => {
  let mismatches = 0;
  for (let n = 0; n <= DEPTH_PACKING_MAX; n++) {
    texel[0] = n >>> 16;
    texel[1] = (n >>> 8) & 255;
    texel[2] = n & 255;
    packDepth24(unpackDepth24(texel), texel);
    if (texel[0] * 65536 + texel[1] * 256 + texel[2] !== n) mismatches++;
  }
  expect(mismatches).toBe(0);
});

test("a dense sweep of float32 depths comes back within one step of 1 / (2^24 - 1)", () => {
  const step = 1 / DEPTH_PACKING_MAX;
  let worst = 0;
  let alphaOk = true;
  const samples = 1 << 22;
  for (let i = 0; i <= samples; i++) {
    // An irrational stride, so the sweep does not sit on the 24-bit grid.
    const depth = fround(((i * SQRT2) % samples) / samples);
    worst = max(worst, abs(unpackDepth24(packDepth24(depth, texel)) - depth));
    alphaOk &&= texel[3] === 255;
  }
  expect(alphaOk).toBe(true);
  expect(worst).toBeGreaterThan(0);
  expect(worst).toBeLessThan(step);
});

test("0 and 1 are exact; depths outside [0, 1] are clamped", () => {
  expect([...packDepth24(0, texel)]).toEqual([0, 0, 0, 255]);
  expect(unpackDepth24(texel)).toBe(0);
  expect([...packDepth24(1, texel)]).toEqual([255, 255, 255, 255]);
  expect(unpackDepth24(texel)).toBe(1);
  expect([...packDepth24(-0.25, texel)]).toEqual([0, 0, 0, 255]);
  expect([...packDepth24(1.5, texel)]).toEqual([255, 255, 255, 255]);
});

test("the high byte is in r: one step below 1 and one step above 0", () => {
  expect([...packDepth24(unpackDepth24([255, 255, 254]), texel)]).toEqual([255, 255, 254, 255]);
  expect([...packDepth24(unpackDepth24([0, 0, 1]), texel)]).toEqual([0, 0, 1, 255]);
  expect([...packDepth24(0.5, texel)]).toEqual([127, 255, 255, 255]);
});
