/**
 * A position as two float32 halves for drawing relative to the eye, split as Cesium splits the camera's
 * (czm_encodedCameraPositionMCHigh / Low): the high half a multiple of 65,536 m, the low half the rest. The GPU then
 * computes (high − camera high) + (low − camera low), both differences exact in float32, so a point far from the
 * Earth's centre keeps sub-centimetre precision near the camera. Written here, not taken from Cesium's
 * EncodedCartesian3: that class is not exported by every release (`@cesium/engine` 26.6 dropped it).
 */
import type { Cartesian3 } from "cesium";

const HIGH_STEP_M = 65536;

function highOf(value: number): number {
  return value >= 0 ? Math.floor(value / HIGH_STEP_M) * HIGH_STEP_M : -Math.floor(-value / HIGH_STEP_M) * HIGH_STEP_M;
}

/** Writes the high and low halves of `position` into `high` and `low` (high + low = position exactly). */
export function encodePosition(position: Cartesian3, high: Cartesian3, low: Cartesian3): void {
  high.x = highOf(position.x);
  high.y = highOf(position.y);
  high.z = highOf(position.z);
  low.x = position.x - high.x;
  low.y = position.y - high.y;
  low.z = position.z - high.z;
}
