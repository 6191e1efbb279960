import { DeveloperError } from "cesium";
import type { TyphoonField } from "../field/TyphoonField";
import { DEFAULT_HEIGHT_EXAGGERATION } from "../fusion/drawnHeight";
import type { ParticleVolumeFusion } from "../fusion/ParticleVolumeFusion";

/** How a particle's position is advanced over one step (see docs/particles.md for cost and error). */
export type ParticleIntegrator = "euler" | "rk2" | "rk4";

/** The integrators, in order of cost. */
export const PARTICLE_INTEGRATORS: readonly ParticleIntegrator[] = ["euler", "rk2", "rk4"];

/** A colour stop of the speed ramp: `speedMps` and a CSS colour string. */
export interface SpeedColorStop {
  readonly speedMps: number;
  readonly color: string;
}

/** Options of {@link WindParticlePrimitive}; every one is optional, see {@link PARTICLE_DEFAULTS}. */
export interface WindParticleOptions {
  /** The field the particles move through; it must hold variables with roles "u" and "v". */
  readonly field: TyphoonField;
  readonly show?: boolean;
  readonly particleCount?: number;
  readonly speedFactor?: number;
  readonly clockDriven?: boolean;
  readonly maximumStepS?: number;
  readonly lifetimeRangeS?: readonly [number, number];
  readonly dropRatePerHour?: number;
  readonly levels?: readonly number[];
  readonly verticalMotion?: boolean;
  readonly heightExaggeration?: number;
  readonly integrator?: ParticleIntegrator;
  readonly seed?: number;
  readonly trailLength?: number;
  readonly trailIntervalS?: number;
  readonly widthPx?: number;
  readonly headLengthPx?: number;
  readonly smoothTrails?: boolean;
  readonly colorRamp?: readonly SpeedColorStop[];
  readonly opacity?: number;
  readonly requestRenderWhileAnimating?: boolean;
  /** The wall clock the paused-clock steps are timed by, milliseconds (default `performance.now`; tests fix it). */
  readonly wallClockMs?: () => number;
  /** The shared depth framebuffer to fuse through; default: the one of the scene's context, which volumes join too. */
  readonly fusionGroup?: ParticleVolumeFusion;
}

/** Resolved options, as the primitive keeps them. */
export type ResolvedParticleOptions = Required<Omit<WindParticleOptions, "field" | "fusionGroup">>;

/**
 * The defaults of {@link WindParticleOptions}: one place, mirrored in docs/particles.md.
 * "Simulated" time is the time of the wind field; "rendered" time is wall-clock time on screen.
 */
export const PARTICLE_DEFAULTS: Readonly<ResolvedParticleOptions> = Object.freeze({
  /** Draw and advance the particles. While false nothing is simulated or drawn. */
  show: true,
  /** Number of particles. Changing it reallocates the state textures and respawns every particle. */
  particleCount: 4096,
  /**
   * Simulated seconds per rendered second, used while the clock stands still (or `clockDriven` is false):
   * a step advances `speedFactor × wall-clock seconds since the last frame`, so motion does not depend on the
   * frame rate or the zoom.
   */
  speedFactor: 1800,
  /** While the clock moves, advance by the clock's own delta (true pathlines in the evolving field). */
  clockDriven: true,
  /** Longest step, simulated seconds; a longer frame delta is clamped to it (a slow frame or a clock jump). */
  maximumStepS: 3600,
  /** A new particle lives a time drawn uniformly from this range, simulated seconds. */
  lifetimeRangeS: Object.freeze([7200, 21600]) as readonly [number, number],
  /** Chance per simulated hour that a particle is respawned before its lifetime ends (breaks up clumps). */
  dropRatePerHour: 0.05,
  /** Height levels particles start on: indices into `field.grid.heights`, spread evenly over the particles. */
  levels: Object.freeze([0]) as readonly number[],
  /** Integrate the field's vertical wind `w` (m/s) where it has one; otherwise particles keep their height. */
  verticalMotion: false,
  /** Drawn height = height above the ellipsoid × this; use the volume's exaggeration so the two line up. */
  heightExaggeration: DEFAULT_HEIGHT_EXAGGERATION,
  /**
   * "euler" (the paper), "rk2" (midpoint) or "rk4". Changing it rebuilds the update shader. RK4: as cheap as the
   * others at this count (the draw dominates) and, in the typhoon's core, 4–20 times closer to the true path at the
   * steps slow frames give (docs/accuracy.md).
   */
  integrator: "rk4" as ParticleIntegrator,
  /** Seed of the particles' random numbers (spawn places, lifetimes, drops); same seed and steps, same run. */
  seed: 1,
  /** Stored earlier positions per particle (the trail's points); 2 to 64. Reallocates the trail texture. */
  trailLength: 12,
  /** Simulated seconds between stored trail points, so a trail's length does not depend on the frame rate. */
  trailIntervalS: 120,
  /** Trail width, CSS pixels (times the device pixel ratio on the canvas). */
  widthPx: 1.5,
  /** Length of the head quad along the motion, CSS pixels. */
  headLengthPx: 3,
  /** Draw each trail as piecewise quadratic Bézier curves through its stored points (Eq. 11). Rebuilds the draw shader. */
  smoothTrails: false,
  /** Colour by speed: stops in ascending `speedMps`, linear in between, clamped outside. */
  colorRamp: Object.freeze([
    { speedMps: 0, color: "#3288bd" },
    { speedMps: 10, color: "#66c2a5" },
    { speedMps: 20, color: "#e6f598" },
    { speedMps: 30, color: "#fdae61" },
    { speedMps: 45, color: "#d53e4f" },
    { speedMps: 60, color: "#9e0142" },
  ]) as readonly SpeedColorStop[],
  /** Opacity of the heads; trails fade from it to 0 with the age of their points. */
  opacity: 0.9,
  /** With `scene.requestRenderMode`, ask for the next frame while the particles move. */
  requestRenderWhileAnimating: true,
  /** Wall clock in ms; tests pass a fake one for deterministic frames. */
  wallClockMs: () => performance.now(),
});

/** Upper bounds that keep the textures and the draw within WebGL limits. */
export const PARTICLE_LIMITS = Object.freeze({
  maximumCount: 1 << 20,
  minimumTrailLength: 2,
  maximumTrailLength: 64,
  /** Spawn levels are passed as a uniform array of this size. */
  maximumLevels: 16,
});

function fail(name: string, expected: string, value: unknown): never {
  const shown = typeof value === "function" ? "a function" : JSON.stringify(value);
  throw new DeveloperError(`WindParticlePrimitive: ${name} must be ${expected}, got ${shown}.`);
}

function checkNumber(name: string, value: unknown, min: number, max: number, integer = false): void {
  if (typeof value !== "number" || !Number.isFinite(value) || value < min || value > max) {
    fail(name, `a ${integer ? "whole " : ""}number in [${min}, ${max}]`, value);
  }
  if (integer && !Number.isInteger(value)) fail(name, `a whole number in [${min}, ${max}]`, value);
}

/**
 * Checks one option by name and returns it; throws a DeveloperError naming the option, what was expected and
 * what came. `heightCount` is the field's number of height levels.
 */
export function checkOption<K extends keyof ResolvedParticleOptions>(
  name: K,
  value: ResolvedParticleOptions[K],
  heightCount: number,
): ResolvedParticleOptions[K] {
  const v: unknown = value;
  switch (name) {
    case "show":
    case "clockDriven":
    case "verticalMotion":
    case "smoothTrails":
    case "requestRenderWhileAnimating":
      if (typeof v !== "boolean") fail(name, "true or false", v);
      break;
    case "particleCount":
      checkNumber(name, v, 1, PARTICLE_LIMITS.maximumCount, true);
      break;
    case "speedFactor":
      checkNumber(name, v, 0, 1e7);
      break;
    case "maximumStepS":
      checkNumber(name, v, 1e-3, 1e6);
      break;
    case "dropRatePerHour":
      checkNumber(name, v, 0, 3600);
      break;
    case "heightExaggeration":
      checkNumber(name, v, 0, 1e4);
      break;
    case "seed":
      checkNumber(name, v, 0, 2 ** 24 - 1, true);
      break;
    case "trailLength":
      checkNumber(name, v, PARTICLE_LIMITS.minimumTrailLength, PARTICLE_LIMITS.maximumTrailLength, true);
      break;
    case "trailIntervalS":
      checkNumber(name, v, 0, 1e6);
      break;
    case "widthPx":
    case "headLengthPx":
      checkNumber(name, v, 0, 256);
      break;
    case "opacity":
      checkNumber(name, v, 0, 1);
      break;
    case "integrator":
      if (!PARTICLE_INTEGRATORS.includes(v as ParticleIntegrator)) fail(name, '"euler", "rk2" or "rk4"', v);
      break;
    case "wallClockMs":
      if (typeof v !== "function") fail(name, "a function returning milliseconds", v);
      break;
    case "lifetimeRangeS":
      checkLifetime(v);
      break;
    case "levels":
      checkLevels(v, heightCount);
      break;
    case "colorRamp":
      checkRamp(v);
      break;
    default:
      fail(String(name), "a known option", v);
  }
  return value;
}

function checkLifetime(v: unknown): void {
  const ok =
    Array.isArray(v) &&
    v.length === 2 &&
    v.every((x) => typeof x === "number" && Number.isFinite(x)) &&
    v[0] > 0 &&
    v[1] >= v[0];
  if (!ok) fail("lifetimeRangeS", "[minimum, maximum] simulated seconds with 0 < minimum ≤ maximum", v);
}

function checkLevels(v: unknown, heightCount: number): void {
  const ok =
    Array.isArray(v) &&
    v.length >= 1 &&
    v.length <= PARTICLE_LIMITS.maximumLevels &&
    v.every((k) => Number.isInteger(k) && k >= 0 && k < heightCount);
  if (!ok) {
    fail(
      "levels",
      `1 to ${PARTICLE_LIMITS.maximumLevels} height indices in [0, ${heightCount - 1}] (field.grid.heights)`,
      v,
    );
  }
}

function checkRamp(v: unknown): void {
  const ok =
    Array.isArray(v) &&
    v.length >= 1 &&
    v.every(
      (s, i) =>
        typeof s === "object" &&
        s !== null &&
        typeof s.speedMps === "number" &&
        Number.isFinite(s.speedMps) &&
        typeof s.color === "string" &&
        (i === 0 || s.speedMps > v[i - 1].speedMps),
    );
  if (!ok) fail("colorRamp", "one or more { speedMps, color } stops with speedMps ascending", v);
}

/** Resolves every option against {@link PARTICLE_DEFAULTS}, checking each. */
export function resolveOptions(options: WindParticleOptions, heightCount: number): ResolvedParticleOptions {
  const resolved = { ...PARTICLE_DEFAULTS } as Record<string, unknown>;
  for (const key of Object.keys(options)) {
    if (key === "field" || key === "fusionGroup") continue;
    const name = key as keyof ResolvedParticleOptions;
    const value = (options as unknown as Record<string, unknown>)[key];
    if (value === undefined) continue;
    resolved[key] = checkOption(name, value as never, heightCount);
  }
  return resolved as ResolvedParticleOptions;
}
