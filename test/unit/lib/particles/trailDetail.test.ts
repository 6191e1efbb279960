// The ribbon's level of detail without a GPU: the fastest drawn wind a field allows, the map's stretch, and the
// stride chosen from a segment's length on screen (powers of two, bounded by the trail and by trailDetailPx, with
// hysteresis so a camera at a boundary does not switch shaders every frame).
import type { FieldVariable } from "../../../../lib/field/fieldTypes";
import { ribbonVertexCount } from "../../../../lib/particles/ParticleDraw";
import {
  drawnSegments,
  fastestDrawnSpeedMps,
  fastestWindsOf,
  mapStretch,
  MAXIMUM_POINT_STRIDE,
  trailPointStride,
} from "../../../../lib/particles/trailDetail";

const variable = (role: FieldVariable["role"], min: number, max: number): FieldVariable => ({
  units: "m s**-1",
  role,
  longName: role,
  min,
  max,
  bits: 16,
  maxError: 0.001,
});

test("the fastest wind is the speed variable's maximum, else the hypotenuse of the largest |u| and |v|", () => {
  const names = { u: "u", v: "v", w: "w" };
  const uv = { u: variable("u", -30, 40), v: variable("v", -30, 20) };
  expect(fastestDrawnSpeedMps(fastestWindsOf(uv, names), undefined)).toBeCloseTo(50, 9);
  expect(fastestDrawnSpeedMps(fastestWindsOf({ ...uv, speed: variable("speed", 0, 45) }, names), undefined)).toBe(45);
  // With vertical motion, w counts as drawn: times the height exaggeration.
  const withW = { ...uv, w: variable("w", -0.5, 1) };
  expect(fastestDrawnSpeedMps(fastestWindsOf(withW, names), 30)).toBeCloseTo(Math.hypot(50, 30), 9);
  expect(fastestDrawnSpeedMps(fastestWindsOf(withW, { u: "u", v: "v", w: undefined }), 30)).toBeCloseTo(50, 9);
  expect(fastestDrawnSpeedMps(fastestWindsOf(withW, names), undefined)).toBeCloseTo(50, 9);
});

test("the map stretches ground distances by 1 / cos(latitude), held at 85°; the globe does not", () => {
  expect(mapStretch(false, 60)).toBe(1);
  expect(mapStretch(true, 60)).toBeCloseTo(2, 9);
  expect(mapStretch(true, -60)).toBeCloseTo(2, 9);
  expect(mapStretch(true, 90)).toBeCloseTo(1 / Math.cos((85 * Math.PI) / 180), 9);
});

test("the stride keeps every drawn segment within trailDetailPx, as long as a power of two allows", () => {
  // Segments of 0.5 px, detail 3 px: 4 points a drawn segment (2 px), 8 would be 4 px.
  expect(trailPointStride(1, 0.5, 3, 32)).toBe(4);
  expect(trailPointStride(1, 0.1, 3, 32)).toBe(16);
  // Long segments, or detail off: every point.
  expect(trailPointStride(8, 3.5, 3, 32)).toBe(1);
  expect(trailPointStride(8, 0.1, 0, 32)).toBe(1);
  // Bounded by the trail (the largest power of two not over it) and by MAXIMUM_POINT_STRIDE.
  expect(trailPointStride(1, 0.001, 3, 12)).toBe(8);
  expect(trailPointStride(1, 0.001, 3, 2)).toBe(2);
  expect(trailPointStride(1, 0.001, 3, 64)).toBe(MAXIMUM_POINT_STRIDE);
  // No camera yet, or a morph's NaN: every point.
  for (const bad of [0, Number.NaN, Number.POSITIVE_INFINITY, -1]) expect(trailPointStride(4, bad, 3, 32)).toBe(1);
  for (const segmentPx of [0.01, 0.2, 0.37, 0.5, 0.9, 1.4, 2.9]) {
    const stride = trailPointStride(1, segmentPx, 3, 64);
    expect(stride * segmentPx).toBeLessThanOrEqual(3);
    expect(Math.log2(stride) % 1).toBe(0);
  }
});

test("a stride changes only past its dead band: kept from 0.8× to 1× of trailDetailPx", () => {
  // Stride 4 at 0.7 px draws 2.8 px: within 3, and 8 would draw 5.6: kept.
  expect(trailPointStride(4, 0.7, 3, 32)).toBe(4);
  // Stride 4 at 0.3 px draws 1.2; 8 would draw 2.4, at most 0.8 × 3: lengthened. At 0.35 px 8 would draw 2.8: kept.
  expect(trailPointStride(4, 0.3, 3, 32)).toBe(8);
  expect(trailPointStride(4, 0.35, 3, 32)).toBe(4);
  // From 1 the same segment length gives 4, so where the camera stops decides between neighbours, not frame parity.
  expect(trailPointStride(1, 0.35, 3, 32)).toBe(4);
  expect(trailPointStride(8, 0.35, 3, 32)).toBe(8);
  // Past trailDetailPx it shortens at once.
  expect(trailPointStride(8, 0.4, 3, 32)).toBe(4);
});

test("a strided strip has the head's tip and two vertices per drawn point, the oldest point always drawn", () => {
  expect(drawnSegments(32, 1)).toBe(32);
  expect(drawnSegments(32, 4)).toBe(8);
  // 12 points every 8th: points 8 and 12 end the two drawn segments.
  expect(drawnSegments(12, 8)).toBe(2);
  expect(ribbonVertexCount(32, 1, 4)).toBe(1 + 2 * (1 + 8));
  expect(ribbonVertexCount(32, 1)).toBe(ribbonVertexCount(32, 1, 1));
  expect(ribbonVertexCount(12, 4, 8)).toBe(1 + 2 * (1 + 2 * 4));
});
