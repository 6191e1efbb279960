/**
 * The CPU twin of the GPU integrators (glsl/particles/*.chunk.glsl), in float64: the same metric conversion,
 * pole guard, longitude wrap and domain test, so tests can compare what the GPU did with what it should do.
 */
import type { ParticleIntegrator } from "./particleOptions";

/** Sphere radius of the metric conversion, metres (injected into the GLSL as the `EARTH_RADIUS_M` define). */
export const EARTH_RADIUS_M = 6371000;

/**
 * cos φ is clamped to at least this (cos 89°) in dλ = u·dt/(R cos φ): poleward of ±89° a particle turns in
 * longitude no faster than at 89°, instead of without bound. Injected into the GLSL as a define of that name.
 */
export const MINIMUM_COS_LATITUDE = Math.cos((89 * Math.PI) / 180);

const DEGREES_PER_RADIAN = 180 / Math.PI;

/**
 * Wind at a point and time: writes (u east, v north, w up) in m/s into `out` and returns true, or returns false
 * where the data is missing or outside the domain.
 */
export type WindSampler = (
  lonDeg: number,
  latDeg: number,
  heightM: number,
  timeS: number,
  out: Float64Array,
) => boolean;

/** The domain a particle lives in: outer edges in degrees (east may exceed 180), heights in metres. */
export interface ParticleDomain {
  readonly west: number;
  readonly south: number;
  readonly east: number;
  readonly north: number;
  readonly minimumHeightM: number;
  readonly maximumHeightM: number;
}

/** Longitude in [west, west + 360), so a domain across the antimeridian is one interval. */
export function wrapLongitude(lonDeg: number, westDeg: number): number {
  const x = (lonDeg - westDeg) % 360;
  return westDeg + (x < 0 ? x + 360 : x);
}

/** True when the domain spans the whole circle of longitude (no east or west edge to leave by). */
export function isPeriodic(domain: ParticleDomain): boolean {
  return domain.east - domain.west >= 359.999;
}

/** True when `position` (lon°, lat°, heightM; lon already wrapped) lies in the domain. */
export function insideDomain(position: ArrayLike<number>, domain: ParticleDomain): boolean {
  const lonOk = isPeriodic(domain) || position[0] <= domain.east;
  const heightOk = position[2] >= domain.minimumHeightM - 1e-3 && position[2] <= domain.maximumHeightM + 1e-3;
  return lonOk && position[1] >= domain.south && position[1] <= domain.north && heightOk;
}

/** d(lon°, lat°, heightM)/dt for `wind` (m/s) at latitude `latDeg`, into `out`; w only with `verticalMotion`. */
export function degreesPerSecondInto(
  latDeg: number,
  wind: ArrayLike<number>,
  verticalMotion: boolean,
  out: Float64Array,
): Float64Array {
  const cosLat = Math.max(Math.cos(latDeg / DEGREES_PER_RADIAN), MINIMUM_COS_LATITUDE);
  out[0] = (wind[0] / (EARTH_RADIUS_M * cosLat)) * DEGREES_PER_RADIAN;
  out[1] = (wind[1] / EARTH_RADIUS_M) * DEGREES_PER_RADIAN;
  out[2] = verticalMotion ? wind[2] : 0;
  return out;
}

/** Scratch for {@link stepParticle}, made once per caller. */
export interface IntegratorScratch {
  readonly wind: Float64Array;
  readonly rate: Float64Array;
  readonly sum: Float64Array;
  readonly probe: Float64Array;
}

/** A fresh {@link IntegratorScratch}. */
export function createIntegratorScratch(): IntegratorScratch {
  return { wind: new Float64Array(3), rate: new Float64Array(3), sum: new Float64Array(3), probe: new Float64Array(3) };
}

/** The rate at `p` and time `timeS` into scratch.rate; false where the wind is missing. */
function rateAt(
  p: ArrayLike<number>,
  timeS: number,
  sampler: WindSampler,
  verticalMotion: boolean,
  s: IntegratorScratch,
): boolean {
  if (!sampler(p[0], p[1], p[2], timeS, s.wind)) return false;
  degreesPerSecondInto(p[1], s.wind, verticalMotion, s.rate);
  return true;
}

/** s.probe = p + h · s.rate. */
function probe(p: ArrayLike<number>, h: number, s: IntegratorScratch): void {
  for (let i = 0; i < 3; i++) s.probe[i] = p[i] + h * s.rate[i];
}

/** Runge–Kutta weights (stage time offsets and sum weights) of each integrator. */
const STAGES: Record<ParticleIntegrator, { offsets: readonly number[]; weights: readonly number[] }> = {
  euler: { offsets: [0], weights: [1] },
  rk2: { offsets: [0, 0.5], weights: [0, 1] },
  rk4: { offsets: [0, 0.5, 0.5, 1], weights: [1 / 6, 1 / 3, 1 / 3, 1 / 6] },
};

/**
 * Advances `position` (lon°, lat°, heightM) in place by one step of `dtS` seconds from time `timeS`, the
 * longitude wrapped into [domain.west, domain.west + 360). Returns false (position unspecified) when a stage
 * samples missing wind or the particle leaves the domain: on the GPU the particle dies there.
 * Performance: `integrator` stages of `sampler`, no allocation.
 */
export function stepParticle(
  integrator: ParticleIntegrator,
  position: Float64Array,
  timeS: number,
  dtS: number,
  sampler: WindSampler,
  domain: ParticleDomain,
  verticalMotion: boolean,
  s: IntegratorScratch,
): boolean {
  const { offsets, weights } = STAGES[integrator];
  s.sum.fill(0);
  for (let stage = 0; stage < offsets.length; stage++) {
    // Each stage probes from the start along the previous stage's rate (classic explicit RK of these tables).
    if (stage === 0) s.probe.set(position);
    else probe(position, offsets[stage] * dtS, s);
    if (!rateAt(s.probe, timeS + offsets[stage] * dtS, sampler, verticalMotion, s)) return false;
    for (let i = 0; i < 3; i++) s.sum[i] += weights[stage] * s.rate[i];
  }
  for (let i = 0; i < 3; i++) position[i] += dtS * s.sum[i];
  position[0] = wrapLongitude(position[0], domain.west);
  return insideDomain(position, domain);
}

/**
 * Tracks one particle for `steps` steps of `dtS` from `timeS`: the pathline through a time-dependent field.
 * Returns the number of steps completed (less than `steps` when it died).
 */
export function trackParticle(
  integrator: ParticleIntegrator,
  position: Float64Array,
  timeS: number,
  dtS: number,
  steps: number,
  sampler: WindSampler,
  domain: ParticleDomain,
  verticalMotion = false,
  scratch: IntegratorScratch = createIntegratorScratch(),
): number {
  for (let k = 0; k < steps; k++) {
    if (!stepParticle(integrator, position, timeS + k * dtS, dtS, sampler, domain, verticalMotion, scratch)) return k;
  }
  return steps;
}
