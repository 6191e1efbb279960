/**
 * Motion-compensated blending in time (issue 18; docs/field.md, "Blending in time"): the CPU side of
 * glsl/common/stormMotion.chunk.glsl. Between two steps whose storm centres c0 and c1 the tile set's track gives,
 * a point p at time weight f reads the earlier step at p − f·g·Δ and the later at p + (1 − f)·g·Δ, Δ = c1 − c0,
 * then blends the two values linearly (paper Eq. 13). So the eye of each step lands where the eye is at f, and a
 * scrubbed clock shows one eye moving instead of two half-eyes fading.
 *
 * g falls from 1 within `innerKm` of the storm's centre at f, c0 + f·Δ, to 0 at `outerKm` (smoothstep), so the
 * environment far from the storm is blended exactly as linear blending does. outerKm − innerKm is at least
 * 3·|Δ|: the shift's gradient then stays under ½ (1.5·|Δ| / width, smoothstep's steepest slope), so the shifted
 * positions never fold over each other however far the storm moves in one step.
 *
 * The motion is written in the units of whoever samples: degrees of longitude and latitude for the particles and
 * `TyphoonField.sample`, the level texture's coordinates for the volume ({@link motionInTextureUnitsInto}).
 */
import type { ManifestTrack } from "../data/manifestTypes";
import { EARTH_RADIUS_M } from "../particles/integrators";

/** How the field blends the two time steps around a time. */
export type TimeBlending = "motion" | "linear";

/** Kilometres per degree of latitude on the sphere of the metric conversion (EARTH_RADIUS_M). */
export const KM_PER_DEGREE = (EARTH_RADIUS_M / 1000) * (Math.PI / 180);

/**
 * A storm moving faster than this between two steps is taken for a broken track (a centre found on another storm,
 * a wrong file) and that pair is blended linearly: typhoons translate at 5–10 m/s, and 25–30 m/s only late in
 * extratropical transition.
 */
export const MAXIMUM_STORM_SPEED_MPS = 40;

/** The shift of one pair of time steps, in the sampler's units (x east, y north). Reused per pair, no allocation. */
export interface StormMotion {
  /** False: blend linearly (no track, a step of the pair without a centre, an implausible move, or "linear"). */
  active: boolean;
  /** The storm's centre at the earlier step. */
  x0: number;
  y0: number;
  /** The centre's move from the earlier to the later step (x the short way round a periodic axis). */
  moveX: number;
  moveY: number;
  /** Kilometres per unit of x (at the pair's mean latitude) and of y. */
  kmPerX: number;
  kmPerY: number;
  /** Units of x in a whole turn of longitude (360 in degrees), so distances wrap round the globe. */
  periodX: number;
  /** Full shift within innerKm of the centre, none beyond outerKm. */
  innerKm: number;
  outerKm: number;
}

/** A motion that shifts nothing. */
export function createStormMotion(): StormMotion {
  return {
    active: false,
    x0: 0,
    y0: 0,
    moveX: 0,
    moveY: 0,
    kmPerX: KM_PER_DEGREE,
    kmPerY: KM_PER_DEGREE,
    periodX: 360,
    innerKm: 0,
    outerKm: 1,
  };
}

function clearMotion(out: StormMotion): false {
  out.active = false;
  out.moveX = 0;
  out.moveY = 0;
  return false;
}

/**
 * The motion between time steps `index0` and `index1` of a tile set, in degrees, into `out`; false (and `out`
 * inactive, shifting nothing) where the pair blends linearly: `blending` "linear", no track, the same step twice,
 * a step without a centre, or a move faster than {@link MAXIMUM_STORM_SPEED_MPS}.
 *
 * @param innerKm - Radius of full shift around the centre, km.
 * Performance: O(1), no allocation.
 */
export function stormMotionInto(
  track: ManifestTrack | undefined,
  timesMs: Float64Array,
  index0: number,
  index1: number,
  blending: TimeBlending,
  innerKm: number,
  out: StormMotion,
): boolean {
  if (blending === "linear" || track === undefined || index1 === index0) return clearMotion(out);
  const c0 = track.points[index0];
  const c1 = track.points[index1];
  if (c0 === null || c1 === null || c0 === undefined || c1 === undefined) return clearMotion(out);
  const moveX = c1.longitude - c0.longitude - 360 * Math.round((c1.longitude - c0.longitude) / 360);
  const moveY = c1.latitude - c0.latitude;
  const kmPerX = KM_PER_DEGREE * Math.cos(((c0.latitude + 0.5 * moveY) * Math.PI) / 180);
  const moveKm = Math.hypot(moveX * kmPerX, moveY * KM_PER_DEGREE);
  const spanS = Math.abs(timesMs[index1] - timesMs[index0]) / 1000;
  if (!(moveKm * 1000 <= MAXIMUM_STORM_SPEED_MPS * spanS)) return clearMotion(out);
  out.active = true;
  out.x0 = c0.longitude;
  out.y0 = c0.latitude;
  out.moveX = moveX;
  out.moveY = moveY;
  out.kmPerX = kmPerX;
  out.kmPerY = KM_PER_DEGREE;
  out.periodX = 360;
  out.innerKm = innerKm;
  out.outerKm = innerKm + Math.max(innerKm, 3 * moveKm);
  return true;
}

/**
 * `motion` (in degrees) in the coordinates of a level texture over `bounds` (x = (lon − west) / width, y =
 * (lat − south) / height), into `out`. Performance: no allocation.
 */
export function motionInTextureUnitsInto(
  motion: StormMotion,
  bounds: { readonly west: number; readonly south: number; readonly east: number; readonly north: number },
  out: StormMotion,
): StormMotion {
  const width = bounds.east - bounds.west;
  const height = bounds.north - bounds.south;
  out.active = motion.active;
  out.x0 = (motion.x0 - bounds.west) / width;
  out.y0 = (motion.y0 - bounds.south) / height;
  out.moveX = motion.moveX / width;
  out.moveY = motion.moveY / height;
  out.kmPerX = motion.kmPerX * width;
  out.kmPerY = motion.kmPerY * height;
  out.periodX = motion.periodX / width;
  out.innerKm = motion.innerKm;
  out.outerKm = motion.outerKm;
  return out;
}

/** g at (x, y) and time weight f: 1 within innerKm of the centre at f, 0 beyond outerKm, smoothstep between. */
export function motionShiftWeight(motion: StormMotion, x: number, y: number, f: number): number {
  if (!motion.active) return 0;
  let dx = x - (motion.x0 + f * motion.moveX);
  dx -= motion.periodX * Math.round(dx / motion.periodX);
  const dy = y - (motion.y0 + f * motion.moveY);
  const distanceKm = Math.hypot(dx * motion.kmPerX, dy * motion.kmPerY);
  const s = Math.min(1, Math.max(0, (distanceKm - motion.innerKm) / (motion.outerKm - motion.innerKm)));
  return 1 - s * s * (3 - 2 * s);
}

/**
 * Where (x, y) reads each step at time weight f: [x0, y0, x1, y1] into `out` (x not wrapped). Inactive motion
 * gives (x, y) twice. Performance: no allocation.
 */
export function motionPositionsInto(
  motion: StormMotion,
  x: number,
  y: number,
  f: number,
  out: Float64Array | number[],
): void {
  const g = motionShiftWeight(motion, x, y, f);
  out[0] = x - f * g * motion.moveX;
  out[1] = y - f * g * motion.moveY;
  out[2] = x + (1 - f) * g * motion.moveX;
  out[3] = y + (1 - f) * g * motion.moveY;
}
