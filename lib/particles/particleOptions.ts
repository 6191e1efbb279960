/**
 * The particles' options: one table (default and check per option) that the constructor, `setOptions` and the
 * exported {@link PARTICLE_DEFAULTS} all read (lib/options/optionTable.ts holds the pattern).
 */
import type { TyphoonField } from "../field/TyphoonField";
import { HEIGHT_EXAGGERATION_OPTION } from "../geometry/drawnHeight";
import {
  booleanOption,
  checkOptionIn,
  defaultsOf,
  enumOption,
  fail,
  integerOption,
  numberOption,
  resolveIn,
  type OptionSpec,
  type OptionTable,
} from "../options/optionTable";
import type { ParticleVolumeFusion } from "../fusion/ParticleVolumeFusion";

/** How a particle's position is advanced over one step (see docs/particles.md for cost and error). */
export type ParticleIntegrator = "euler" | "rk2" | "rk4";

/** The integrators, in order of cost. */
export const PARTICLE_INTEGRATORS: readonly ParticleIntegrator[] = ["euler", "rk2", "rk4"];

/**
 * How particles are drawn: "ribbon", a head and a trail per particle (one triangle strip each), or "head", the head
 * alone (one point sprite each), for dense fields of 262,144 particles and more (docs/particles.md: which at which
 * count).
 */
export type ParticleTrailStyle = "ribbon" | "head";

/** The trail styles, the default first. */
export const PARTICLE_TRAIL_STYLES: readonly ParticleTrailStyle[] = ["ribbon", "head"];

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
  readonly densityRelaxationS?: number;
  readonly levels?: readonly number[];
  readonly verticalMotion?: boolean;
  readonly heightExaggeration?: number;
  readonly integrator?: ParticleIntegrator;
  readonly seed?: number;
  readonly trailStyle?: ParticleTrailStyle;
  readonly trailLength?: number;
  readonly trailIntervalS?: number;
  readonly trailDetailPx?: number;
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

const WHO = "WindParticlePrimitive";

/** Upper bounds that keep the textures and the draw within WebGL limits. */
export const PARTICLE_LIMITS = Object.freeze({
  maximumCount: 1 << 20,
  minimumTrailLength: 1,
  maximumTrailLength: 64,
  /** Spawn levels are passed as a uniform array of this size. */
  maximumLevels: 16,
});

const lifetimeOption: OptionSpec<readonly [number, number], unknown> = {
  default: Object.freeze([7200, 21600]) as readonly [number, number],
  check: (v, name, who) => {
    const ok =
      Array.isArray(v) &&
      v.length === 2 &&
      v.every((x) => typeof x === "number" && Number.isFinite(x)) &&
      v[0] > 0 &&
      v[1] >= v[0];
    if (!ok) fail(who, name, "[minimum, maximum] simulated seconds with 0 < minimum ≤ maximum", v);
    return v as unknown as readonly [number, number];
  },
};

const levelsOption: OptionSpec<readonly number[], number> = {
  default: Object.freeze([0]) as readonly number[],
  check: (v, name, who, heightCount) => {
    const ok =
      Array.isArray(v) &&
      v.length >= 1 &&
      v.length <= PARTICLE_LIMITS.maximumLevels &&
      v.every((k) => Number.isInteger(k) && k >= 0 && k < heightCount);
    if (!ok) {
      const expected = `1 to ${PARTICLE_LIMITS.maximumLevels} height indices in [0, ${heightCount - 1}] (field.grid.heights)`;
      fail(who, name, expected, v);
    }
    return v as readonly number[];
  },
};

const rampOption: OptionSpec<readonly SpeedColorStop[], unknown> = {
  default: Object.freeze([
    { speedMps: 0, color: "#3288bd" },
    { speedMps: 10, color: "#66c2a5" },
    { speedMps: 20, color: "#e6f598" },
    { speedMps: 30, color: "#fdae61" },
    { speedMps: 45, color: "#d53e4f" },
    { speedMps: 60, color: "#9e0142" },
  ]) as readonly SpeedColorStop[],
  check: (v, name, who) => {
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
    if (!ok) fail(who, name, "one or more { speedMps, color } stops with speedMps ascending", v);
    return v as readonly SpeedColorStop[];
  },
};

const clockOption: OptionSpec<() => number, unknown> = {
  default: () => performance.now(),
  check: (v, name, who) => {
    if (typeof v !== "function") fail(who, name, "a function returning milliseconds", v);
    return v as () => number;
  },
};

/**
 * Every option of {@link WindParticleOptions}: its default and its accepted values, in one table that the
 * constructor and `setOptions` check against (the checks' context is the field's number of height levels); docs/particles.md mirrors it. "Simulated" time is the time of the wind
 * field; "rendered" time is wall-clock time on screen.
 */
export const PARTICLE_OPTIONS: OptionTable<ResolvedParticleOptions, number> = Object.freeze({
  /** Draw and advance the particles. While false nothing is simulated or drawn. */
  show: booleanOption(true),
  /** Number of particles, 1 … 2²⁰. Changing it reallocates the state textures and respawns every particle. */
  particleCount: integerOption(4096, 1, PARTICLE_LIMITS.maximumCount),
  /**
   * Simulated seconds per rendered second (0 … 10⁷), used while the clock stands still (or `clockDriven` is false):
   * a step advances `speedFactor × wall-clock seconds since the last frame`, so motion does not depend on the
   * frame rate or the zoom.
   */
  speedFactor: numberOption(1800, 0, 1e7),
  /** While the clock moves, advance by the clock's own delta (true pathlines in the evolving field). */
  clockDriven: booleanOption(true),
  /** Longest step, simulated seconds (0.001 … 10⁶); a longer frame delta is clamped to it (a slow frame or a clock jump). */
  maximumStepS: numberOption(3600, 1e-3, 1e6),
  /** A new particle lives a time drawn uniformly from this range, simulated seconds. */
  lifetimeRangeS: lifetimeOption,
  /** Chance per simulated hour (0 … 3600) that a particle is respawned before its lifetime ends (breaks up clumps). */
  dropRatePerHour: numberOption(0.05, 0, 3600),
  /**
   * Where particles crowd (where the flow converges, as the surface inflow into a typhoon's eye), the surplus fades
   * out and respawns where particles are sparse, within about this many simulated seconds (0 … 10⁷; 0 turns it off,
   * and particles then gather where the air converges). Cells are an 8 × 8 grid over the view; a cell is crowded
   * above an even share plus twice its Poisson noise. Costs a pass over at most 16,384 particles per step; turning
   * it on or off rebuilds the update shader (docs/particles.md).
   */
  densityRelaxationS: numberOption(900, 0, 1e7),
  /** Height levels particles start on: 1 to 16 indices into `field.grid.heights`, spread evenly over the particles. */
  levels: levelsOption,
  /** Integrate the field's vertical wind `w` (m/s) where it has one; otherwise particles keep their height. */
  verticalMotion: booleanOption(false),
  /** Drawn height = height above the ellipsoid × this; the volume's option, one definition (lib/geometry/drawnHeight.ts). */
  heightExaggeration: HEIGHT_EXAGGERATION_OPTION,
  /**
   * "euler" (the paper), "rk2" (midpoint) or "rk4". Changing it rebuilds the update shader. RK4: as cheap as the
   * others at this count (the draw dominates) and, in the typhoon's core, 2.5–50 times closer to the true path at the
   * steps slow frames give (docs/accuracy.md).
   */
  integrator: enumOption<ParticleIntegrator>("rk4", PARTICLE_INTEGRATORS),
  /** Seed of the particles' random numbers (spawn places, lifetimes, drops), an integer < 2²⁴; same seed and steps, same run. */
  seed: integerOption(1, 0, 2 ** 24 - 1),
  /**
   * "ribbon" (head and trail, one triangle strip per particle) or "head" (heads alone, one point sprite per
   * particle: 0.75 to 0.6 of the ribbon's cost at the shortest trail, docs/performance.md). Rebuilds the draw
   * shader; the trail ring buffer is kept, so switching back shows the trails at once.
   */
  trailStyle: enumOption<ParticleTrailStyle>("ribbon", PARTICLE_TRAIL_STYLES),
  /**
   * Stored earlier positions per particle (the trail's points, each one the particle has left, so as many segments
   * behind the head); 1 to 64. Reallocates the trail texture.
   */
  trailLength: integerOption(12, PARTICLE_LIMITS.minimumTrailLength, PARTICLE_LIMITS.maximumTrailLength),
  /** Simulated seconds between stored trail points (0 … 10⁶), so a trail's length does not depend on the frame rate. */
  trailIntervalS: numberOption(120, 0, 1e6),
  /**
   * The ribbon's level of detail, drawing-buffer pixels (0 … 256; 0 draws every stored point): where stored points
   * lie closer on screen than this at the field's fastest wind (zoomed out), every 2nd, 4th, … 32nd point is drawn
   * instead, so no drawn segment of any particle is longer than this and the vertex work follows the trail's
   * length on screen (lib/particles/trailDetail.ts, docs/particles.md). A change of stride compiles the ribbon
   * shader for it once.
   */
  trailDetailPx: numberOption(3, 0, 256),
  /** Trail width, CSS pixels (0 … 256; times the device pixel ratio on the canvas). */
  widthPx: numberOption(1.5, 0, 256),
  /** Length of the head (an arrow's tip ahead of the particle, its base 2 × widthPx wide), CSS pixels (0 … 256). */
  headLengthPx: numberOption(3, 0, 256),
  /** Draw each trail as piecewise quadratic Bézier curves through its stored points (Eq. 11). Rebuilds the draw shader. */
  smoothTrails: booleanOption(false),
  /** Colour by speed: stops in ascending `speedMps`, linear in between, clamped outside. */
  colorRamp: rampOption,
  /** Opacity of the heads, 0 … 1; trails fade from it to 0 with the age of their points. */
  opacity: numberOption(0.9, 0, 1),
  /** With `scene.requestRenderMode`, ask for the next frame while the particles move. */
  requestRenderWhileAnimating: booleanOption(true),
  /** Wall clock in ms; tests pass a fake one for deterministic frames. */
  wallClockMs: clockOption,
});

/** The defaults of {@link WindParticleOptions}, read off {@link PARTICLE_OPTIONS} (meaning and range there). */
export const PARTICLE_DEFAULTS: Readonly<ResolvedParticleOptions> = defaultsOf(PARTICLE_OPTIONS);

/**
 * Checks one option by name and returns it; throws a DeveloperError naming the option, what was expected and
 * what came. `heightCount` is the field's number of height levels.
 */
export function checkOption<K extends keyof ResolvedParticleOptions>(
  name: K,
  value: ResolvedParticleOptions[K],
  heightCount: number,
): ResolvedParticleOptions[K] {
  return checkOptionIn(PARTICLE_OPTIONS, WHO, name, value, heightCount, PARTICLE_DEFAULTS[name]);
}

/**
 * Resolves `options` against `base` ({@link PARTICLE_DEFAULTS} in the constructor, the options in effect in
 * `setOptions`), checking each; `field` and `fusionGroup` are the constructor's to check.
 */
export function resolveOptions(
  options: Partial<WindParticleOptions>,
  heightCount: number,
  base: Readonly<ResolvedParticleOptions> = PARTICLE_DEFAULTS,
): ResolvedParticleOptions {
  return resolveIn(PARTICLE_OPTIONS, WHO, base, options, heightCount, ["field", "fusionGroup"]);
}
