/**
 * The uniforms of glsl/common/stormMotion.chunk.glsl, filled from a {@link StormMotion} in the sampler's units, for
 * both the volume (level texture coordinates) and the particles (degrees).
 */
import type { Cartesian2, Cartesian4 } from "cesium";
import type { StormMotion } from "../field/stormMotion";

/** u_stormMotion, u_stormMotionMetric and u_stormMotionRadiiKm. */
export interface StormMotionUniforms {
  readonly motion: Cartesian4;
  readonly metric: Cartesian4;
  readonly radiiKm: Cartesian2;
}

/** Writes `motion` into `out` (an inactive motion moves by zero). Performance: no allocation. */
export function stormMotionUniformsInto(motion: StormMotion, out: StormMotionUniforms): void {
  out.motion.x = motion.x0;
  out.motion.y = motion.y0;
  out.motion.z = motion.active ? motion.moveX : 0;
  out.motion.w = motion.active ? motion.moveY : 0;
  out.metric.x = motion.kmPerX;
  out.metric.y = motion.kmPerY;
  out.metric.z = motion.periodX;
  out.metric.w = 0;
  out.radiiKm.x = motion.innerKm;
  out.radiiKm.y = motion.outerKm;
}
