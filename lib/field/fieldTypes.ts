import type { Texture, Texture3D } from "../cesium/types";
import type { FetchLike } from "../data/loader";
import type { VariableRole } from "../data/manifestTypes";
import type { TimeMode } from "../data/timeline";
import type { StormMotion, TimeBlending } from "./stormMotion";

/** Options of `TyphoonField.fromUrl`; defaults and accepted values in `FIELD_OPTIONS` (fieldOptions.ts). */
export interface TyphoonFieldOptions {
  /** Fetches the manifest and tiles. Default: the page's `fetch`. */
  readonly fetch?: FetchLike;
  /** GPU bytes the field's 3D textures may take; levels that do not fit are replaced by coarser ones. Default 256 MiB. */
  readonly gpuMemoryBudgetBytes?: number;
  /** CPU bytes of decoded tiles kept for uploads and `sample`. Default 256 MiB. */
  readonly cpuMemoryBudgetBytes?: number;
  /** Times outside the tile set: "clamp" shows the first / last step, "hide" shows nothing. Default "clamp". */
  readonly timeMode?: TimeMode;
  /** Accept tile URLs outside the manifest's folder or origin. Default false. */
  readonly allowCrossOriginTiles?: boolean;
  /** Largest cell size on screen before a finer level is used, pixels (as in 3D Tiles). Default 16. */
  readonly maximumScreenSpaceError?: number;
  /** Store values as R32F where the GPU filters FLOAT textures (OES_texture_float_linear), else R16F. Default false. */
  readonly preferFloatTextures?: boolean;
  /**
   * Web Workers that decode large tile PNGs off the main thread, started on first need; 0 decodes every tile on the
   * main thread. Default: `navigator.hardwareConcurrency` − 1, between 1 and 4.
   */
  readonly decodeWorkers?: number;
  /**
   * Tile PNGs at least this large go to the workers, bytes; smaller ones decode on the main thread, where they take
   * less than a worker round trip costs to set up. Default 256 KiB (about 12 ms of decoding, measured).
   */
  readonly decodeWorkerMinimumBytes?: number;
  /** A tile request that has not delivered its bytes by then is aborted and retried, ms. Default 20 000. */
  readonly tileTimeoutMs?: number;
  /** Wait before the first retry of a failed tile, ms; doubles per retry (4 tries, waits capped at 8 s). Default 500. */
  readonly tileRetryDelayMs?: number;
  /**
   * How two time steps are blended: "motion" shifts each along the tile set's storm track before blending, so the
   * eye moves instead of fading between two places (docs/field.md, "Blending in time"); "linear" blends each point
   * in place (paper Eq. 13). "motion" without a track blends linearly. Settable later as `field.timeBlending`.
   * Default "motion".
   */
  readonly timeBlending?: TimeBlending;
  /**
   * Radius around the storm's centre that moves with it in "motion" blending, km; the shift fades out over as
   * much again (at least three times the storm's move in the step) and is nil beyond. Default 300.
   */
  readonly stormMotionRadiusKm?: number;
}

/** A variable as the field exposes it. */
export interface FieldVariable {
  readonly units: string;
  readonly role: VariableRole;
  readonly longName: string;
  /** Minimum over all valid source values, in `units`. */
  readonly min: number;
  /** Maximum over all valid source values, in `units`. */
  readonly max: number;
  /** PNG bit depth of its tiles. */
  readonly bits: 8 | 16;
  /** Worst-case quantization error, in `units`. */
  readonly maxError: number;
}

/** Where a level lies (the drawn level, for the primitives): outer cell edges in degrees, heights of the lowest and highest levels in metres. */
export interface VolumeBounds {
  readonly west: number;
  readonly south: number;
  /** May exceed 180 for a domain across the antimeridian. */
  readonly east: number;
  readonly north: number;
  readonly minimumHeightM: number;
  readonly maximumHeightM: number;
}

/**
 * Two time steps of one variable on the GPU, to blend as value = texel0 + (texel1 − texel0) · weight. Each step is a
 * brick atlas and a page table (lib/field/BrickPyramid.ts; read in GLSL with glsl/common/bricks.chunk.glsl): bricks
 * of several levels, each where the view's screen-space error wants it, mapped from the drawn level `level`.
 */
export interface VolumeTextures {
  /** Earlier step's bricks, R16F or R32F; NaN texels are missing data. */
  atlas0: Texture3D;
  /** Later step's bricks (the same atlas as atlas0 at the ends of the time range). */
  atlas1: Texture3D;
  /**
   * Where each brick of the drawn level finds its values in atlas0, RGBA32F, one texel a brick: (x, y, s, 1) such that
   * a drawn-level texel position t reads the atlas at t · s + (x, y) (s < 1 where a coarser brick draws it); w 0 where
   * none does (missing).
   */
  pageTable0: Texture;
  pageTable1: Texture;
  /** The page tables' levels on the CPU (for CPU twins): the level drawing each drawn-level brick, −1 for none. */
  pageLevels0: Int8Array;
  pageLevels1: Int8Array;
  /** The drawn level's size in texels (columns, rows, heights): the space the page tables map from. */
  size: readonly [number, number, number];
  /**
   * Each step's cell ranges for empty-space skipping (lib/field/cellRanges.ts): RG32F (min, max) per cell of 8 × 8
   * texels × 4 levels of each brick, widened by the one-texel border a trilinear read reaches, at the brick's slot
   * (8 × 8 cells a slot).
   */
  rangeTexture0: Texture3D;
  rangeTexture1: Texture3D;
  /** In [0, 1]. */
  weight: number;
  timeIndex0: number;
  timeIndex1: number;
  /** The drawn level: the finest level the view wants, whose brick grid the page tables cover. */
  level: number;
  /** False when the textures are R32F that the GPU samples NEAREST. */
  linear: boolean;
  bounds: VolumeBounds;
  /** The storm's move between the two steps, degrees: what "motion" blending shifts by (inactive: linear). */
  motion: StormMotion;
}

/** What `errorEvent` reports: a tile that failed every retry, or the WebGL context lost. */
export type TyphoonFieldError = TyphoonFieldTileError | TyphoonFieldContextLostError | TyphoonFieldGpuLimitError;

/** A tile that failed every retry. The field keeps showing the last good data. */
export interface TyphoonFieldTileError {
  readonly kind: "tile";
  readonly message: string;
  readonly url: string;
  readonly variable: string;
  readonly timeIndex: number;
  readonly level: number;
  readonly x: number;
  readonly y: number;
  readonly attempts: number;
}

/**
 * The WebGL context was lost (the GPU was reset, or the browser reclaimed it): the primitives that draw this field
 * stop issuing commands, without throwing, until the page makes a new viewer. Reported once per field.
 */
export interface TyphoonFieldContextLostError {
  readonly kind: "context-lost";
  readonly message: string;
  /** The primitive that noticed first. */
  readonly primitive: string;
}

/**
 * More was asked of this GPU than it allows, and what needs it draws nothing, without throwing, until it fits (the
 * message says what to change): a primitive's options past the maximum texture size (`primitive`
 * "WindParticlePrimitive": a million particles with long trails), or the field's own level 0 past
 * `gpuMemoryBudgetBytes` or the maximum 3D texture size (`primitive` "TyphoonField", reported once). Reported once
 * per primitive and problem.
 */
export interface TyphoonFieldGpuLimitError {
  readonly kind: "gpu-limit";
  readonly message: string;
  /** The primitive that hit the limit. */
  readonly primitive: string;
}
