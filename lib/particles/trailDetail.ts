/**
 * The ribbon's level of detail (`trailDetailPx`): where stored trail points lie closer together on screen than the
 * eye can tell apart (a zoomed-out view, trails of many points a step apart), the ribbon draws every second,
 * fourth, … point, so that its vertex work follows the trail's length on screen rather than the points stored.
 * The stride is one per draw (every particle's strip has as many vertices) and is chosen for the fastest wind the
 * field holds, so no particle's drawn segments are longer than `trailDetailPx`; slower ones are shorter.
 */
import type { FieldVariable } from "../field/fieldTypes";
import type { WindVariables } from "./fieldWind";

/** Strides are powers of two up to this: a change of stride compiles one more ribbon shader, so few are used. */
export const MAXIMUM_POINT_STRIDE = 32;

/**
 * A stride is made longer only where twice it would still draw segments this share of `trailDetailPx` long or
 * shorter, and shorter where it draws them longer than `trailDetailPx`: a camera hovering at a boundary does not
 * switch shaders every frame.
 */
const LENGTHEN_BELOW = 0.8;

/** The field's fastest winds, m/s: horizontal and, where it has one, vertical (0 without). */
export interface FastestWinds {
  readonly horizontalMps: number;
  readonly verticalMps: number;
}

/**
 * The field's fastest winds, read once from its variables' ranges: horizontal, its "speed" variable's maximum where
 * it has one, else the hypotenuse of the largest |u| and |v|; vertical, the largest |w|.
 */
export function fastestWindsOf(variables: Readonly<Record<string, FieldVariable>>, names: WindVariables): FastestWinds {
  const largest = (v: FieldVariable | undefined) => (v === undefined ? 0 : Math.max(Math.abs(v.min), Math.abs(v.max)));
  const speed = Object.values(variables).find((v) => v.role === "speed");
  return {
    horizontalMps: speed?.max ?? Math.hypot(largest(variables[names.u]), largest(variables[names.v])),
    verticalMps: names.w === undefined ? 0 : largest(variables[names.w]),
  };
}

/**
 * The fastest a particle can move on screen, m/s of drawn displacement: the fastest horizontal wind, with the
 * vertical wind times the drawn height exaggeration added where particles follow it (`verticalScale` given).
 */
export function fastestDrawnSpeedMps(winds: FastestWinds, verticalScale: number | undefined): number {
  if (verticalScale === undefined) return winds.horizontalMps;
  return Math.hypot(winds.horizontalMps, winds.verticalMps * verticalScale);
}

/**
 * Where the map stretches ground distances, the most it does over a domain reaching `maximumAbsLatitudeDeg`:
 * 1 / cos(latitude) for 2D and Columbus view (geographic and Web Mercator both stretch east–west by it), 1 on the
 * globe. Latitudes past 85° are held there.
 */
export function mapStretch(onMap: boolean, maximumAbsLatitudeDeg: number): number {
  if (!onMap) return 1;
  const latitude = (Math.min(85, Math.abs(maximumAbsLatitudeDeg)) * Math.PI) / 180;
  return 1 / Math.cos(latitude);
}

/**
 * The stride (every how many stored points the ribbon draws one) after `current`, for drawn segments between
 * stored points of `segmentPx` pixels at the fastest wind: the longest power of two, at most
 * {@link MAXIMUM_POINT_STRIDE} and the largest power of two not over `trailLength`, that keeps a drawn segment
 * within `trailDetailPx`, with the hysteresis of {@link LENGTHEN_BELOW}. `trailDetailPx` 0, or a segment length that
 * is not a finite positive number (no camera yet, a morph), gives 1: every point.
 */
export function trailPointStride(
  current: number,
  segmentPx: number,
  trailDetailPx: number,
  trailLength: number,
): number {
  if (!(trailDetailPx > 0) || !(segmentPx > 0) || !Number.isFinite(segmentPx)) return 1;
  let limit = 1;
  while (limit * 2 <= Math.min(trailLength, MAXIMUM_POINT_STRIDE)) limit *= 2;
  let stride = Math.min(Math.max(1, current), limit);
  while (stride > 1 && stride * segmentPx > trailDetailPx) stride /= 2;
  while (stride < limit && 2 * stride * segmentPx <= LENGTHEN_BELOW * trailDetailPx) stride *= 2;
  return stride;
}

/** The ribbon's drawn segments for `trailLength` stored points taken every `stride`-th (the last one always). */
export function drawnSegments(trailLength: number, stride: number): number {
  return Math.ceil(trailLength / stride);
}
