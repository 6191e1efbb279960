/**
 * The options of `TyphoonField.fromUrl`: one table (default and check per option) resolved once, before any fetch,
 * and the exported {@link FIELD_DEFAULTS} read off it (lib/options/optionTable.ts holds the pattern).
 */
import type { TimeMode } from "../data/timeline";
import {
  booleanOption,
  checkInteger,
  checkNumber,
  defaultsOf,
  enumOption,
  fail,
  resolveIn,
  type OptionSpec,
  type OptionTable,
} from "../options/optionTable";
import type { TyphoonFieldOptions } from "./fieldTypes";
import type { TimeBlending } from "./stormMotion";

const WHO = "TyphoonField.fromUrl";

/** The options as the field holds them once checked (`fetch` is resolved by fromUrl itself). */
export type ResolvedFieldOptions = Required<
  Omit<TyphoonFieldOptions, "fetch" | "decodeWorkers" | "decodeWorkerMinimumBytes">
> & {
  /** Undefined: the decoder's default (hardware threads − 1, 1 to 4). */
  readonly decodeWorkers: number | undefined;
  /** Undefined: the decoder's default (256 KiB). */
  readonly decodeWorkerMinimumBytes: number | undefined;
};

/** A number > 0 (infinity included: no limit). */
function positiveOption(defaultValue: number): OptionSpec<number, unknown> {
  return {
    default: defaultValue,
    check: (value, name, who) => {
      if (!(typeof value === "number" && value > 0)) fail(who, name, "a number > 0", value);
      return value as number;
    },
  };
}

/**
 * Every option of {@link TyphoonFieldOptions} but `fetch`: its default and its accepted values. docs/field.md
 * mirrors it. Option names appear in errors as `options.<name>`.
 */
export const FIELD_OPTIONS: OptionTable<ResolvedFieldOptions> = Object.freeze({
  /** GPU bytes the 3D textures may take, > 0; levels that do not fit are replaced by coarser ones. 256 MiB. */
  gpuMemoryBudgetBytes: positiveOption(256 * 1024 * 1024),
  /** CPU bytes of decoded tiles kept for uploads and `sample`, > 0. 256 MiB. */
  cpuMemoryBudgetBytes: positiveOption(256 * 1024 * 1024),
  /** Times outside the tile set: "clamp" shows the first / last step, "hide" shows nothing. */
  timeMode: enumOption<TimeMode>("clamp", ["clamp", "hide"]),
  /** Accept tile URLs outside the manifest's folder or origin. */
  allowCrossOriginTiles: booleanOption(false),
  /** Largest cell size on screen before a finer level is used, pixels, > 0 (as in 3D Tiles). */
  maximumScreenSpaceError: positiveOption(16),
  /** Store values as R32F where the GPU filters FLOAT textures (OES_texture_float_linear), else R16F. */
  preferFloatTextures: booleanOption(false),
  /** Web Workers decoding large tiles, an integer in [0, 16]; undefined: the decoder's default. */
  decodeWorkers: {
    default: undefined,
    check: (value, name, who) => checkInteger(who, name, value, 0, 16),
  },
  /** Tiles at least this large go to the workers, bytes, ≥ 0; undefined: the decoder's default. */
  decodeWorkerMinimumBytes: {
    default: undefined,
    check: (value, name, who) => {
      if (!(typeof value === "number" && value >= 0)) fail(who, name, "a number ≥ 0", value);
      return value as number;
    },
  },
  /** A tile request that has not delivered its bytes by then is aborted and retried, ms, > 0. */
  tileTimeoutMs: positiveOption(20000),
  /** Wait before the first retry of a failed tile, ms, > 0; doubles per retry. */
  tileRetryDelayMs: positiveOption(500),
  /** "motion" shifts the steps along the storm track before blending (without a track: "linear"), or "linear". */
  timeBlending: enumOption<TimeBlending>("motion", ["motion", "linear"]),
  /** Radius that moves with the storm in "motion" blending, km, in (0, 5000]. */
  stormMotionRadiusKm: {
    default: 300,
    check: (value, name, who) => checkNumber(who, name, value, 0, 5000, "(]"),
  },
});

/** The defaults of {@link TyphoonFieldOptions}, read off {@link FIELD_OPTIONS}, and the residency the budget assumes. */
export const FIELD_DEFAULTS = Object.freeze({
  ...defaultsOf(FIELD_OPTIONS),
  /**
   * Brick pyramids (one variable at one time step, lib/field/BrickPyramid.ts) the budget must hold per variable in
   * use: the pair on screen and a new pair streaming in behind it (after a jump in time).
   */
  pyramidsPerVariable: 4,
});

/** Checks every option (naming it as `options.<name>`) and fills the rest from the table's defaults. */
export function resolveFieldOptions(options: TyphoonFieldOptions): ResolvedFieldOptions {
  return resolveIn(FIELD_OPTIONS, WHO, defaultsOf(FIELD_OPTIONS), options, undefined, ["fetch"], "options.");
}
