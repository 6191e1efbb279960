/**
 * The types of {@link TyphoonVolumePrimitive}'s options and the constants its shaders receive as `#define`s (enum
 * codes, table sizes), so no constant is typed twice. The options' defaults and checks are one table in
 * volumeOptions.ts (`VOLUME_OPTIONS`, `VOLUME_DEFAULTS`); this module holds no values the shaders do not need, so
 * the shader and transfer-function modules can import it without importing the checks.
 */
import type { ParticleVolumeFusion } from "../fusion/ParticleVolumeFusion";

/** How the ray caster reads a value between texel centres. */
export type InterpolationMode = "nearest" | "trilinear" | "trilinear-manual" | "hybrid";

/** Shader codes of {@link InterpolationMode}; injected as `INTERPOLATION_<NAME>` defines. */
export const INTERPOLATION_CODES: Readonly<Record<InterpolationMode, number>> = {
  nearest: 0,
  trilinear: 1,
  "trilinear-manual": 2,
  hybrid: 3,
};

/** A colour stop of the transfer function: `position` in [0, 1] of the value range, `color` CSS or [r, g, b] in [0, 1]. */
export interface ColorStop {
  readonly position: number;
  readonly color: string | readonly [number, number, number];
}

/** An opacity stop: `position` in [0, 1] of the value range; `opacity` in [0, 1] is per voxel of path length. */
export interface OpacityStop {
  readonly position: number;
  readonly opacity: number;
}

/**
 * A section of the domain: degrees and metres of data height (before exaggeration). Any side left out keeps the
 * data's. `east` may exceed 180 for a domain across the antimeridian.
 */
export interface ClipBounds {
  readonly west?: number;
  readonly south?: number;
  readonly east?: number;
  readonly north?: number;
  readonly minimumHeightM?: number;
  readonly maximumHeightM?: number;
}

/** Sobel edge enhancement of the volume's image (paper Eq. 4–7). */
export interface EdgeOptions {
  /** Draw it. */
  readonly enabled: boolean;
  /** Sobel magnitude (Eq. 7) of the image's opacity above which a pixel is an edge, 0–8 (a hard 0→1 step across an axis gives 4). */
  readonly threshold: number;
  /** How far an edge pixel moves towards `color`, 0–1. */
  readonly strength: number;
  /** Edge colour, CSS or [r, g, b] in [0, 1]. */
  readonly color: string | readonly [number, number, number];
}

/** Gradient-based silhouettes: samples whose field gradient is across the view ray get darker and more opaque. */
export interface SilhouetteOptions {
  readonly enabled: boolean;
  /** 0–1: how much a full silhouette darkens and adds opacity. */
  readonly strength: number;
  /** Sharpness of (1 − |ĝ·d|)^exponent; larger is thinner. */
  readonly exponent: number;
}

/** Options of {@link TyphoonVolumePrimitive}. Every one except `field` and `fusionGroup` is an entry of `VOLUME_OPTIONS`. */
export interface TyphoonVolumeOptions {
  /** The field the textures come from (required). */
  readonly field: import("../field/TyphoonField").TyphoonField;
  /** A scalar variable of the field. */
  readonly variable?: string;
  readonly show?: boolean;
  readonly interpolation?: InterpolationMode;
  readonly hybridSpacing?: number;
  readonly stepVoxels?: number;
  readonly maximumSamples?: number;
  readonly earlyTerminationAlpha?: number;
  readonly jitter?: boolean;
  readonly emptySpaceSkipping?: boolean;
  readonly heightExaggeration?: number;
  readonly colorStops?: readonly ColorStop[];
  readonly opacityStops?: readonly OpacityStop[];
  /** The path length, drawn metres, that the opacity stops' opacity is for; default one latitude cell of the finest level. */
  readonly opacityLengthM?: number;
  /** [min, max] in the variable's units; default the variable's range. */
  readonly valueRange?: readonly [number, number];
  readonly clip?: ClipBounds;
  readonly edges?: Partial<EdgeOptions>;
  readonly silhouette?: Partial<SilhouetteOptions>;
  /** Accumulated opacity at which {@link TyphoonVolumePrimitive.pick} reports a hit. */
  readonly pickOpacity?: number;
  /** Fuse with the particles through the shared depth framebuffer (paper §3.3); false draws the plain overlay. */
  readonly fusion?: boolean;
  /** λ of Eq. 12, 0–1: how much of the particle colour behind the volume's opacity still shows. */
  readonly fusionLambda?: number;
  /** The shared depth framebuffer to fuse through; default: the one of the scene's context. */
  readonly fusionGroup?: ParticleVolumeFusion;
}

/** The options as a primitive holds them once checked: every entry of `VOLUME_OPTIONS`. */
export interface VolumeOptionValues {
  variable: string;
  show: boolean;
  interpolation: InterpolationMode;
  hybridSpacing: number;
  stepVoxels: number;
  maximumSamples: number;
  earlyTerminationAlpha: number;
  jitter: boolean;
  emptySpaceSkipping: boolean;
  heightExaggeration: number;
  colorStops: readonly ColorStop[];
  opacityStops: readonly OpacityStop[];
  /** Undefined only in the defaults: one latitude cell of the field's finest level stands in. */
  opacityLengthM: number | undefined;
  /** Undefined only in the defaults: the variable's [min, max] stands in. */
  valueRange: readonly [number, number] | undefined;
  clip: ClipBounds;
  edges: EdgeOptions;
  silhouette: SilhouetteOptions;
  pickOpacity: number;
  fusion: boolean;
  fusionLambda: number;
}

/**
 * The resolved options of one primitive: its value range and opacity length are known (the variable's range and the
 * finest level's latitude cell when none was given).
 */
export type ResolvedVolumeOptions = VolumeOptionValues & {
  valueRange: readonly [number, number];
  opacityLengthM: number;
};

/** Entries of the height → level lookup table the shader interpolates (a multiple of 4: it is sent as vec4s). */
export const HEIGHT_TABLE_SIZE = 128;

/** Texels of the transfer-function lookup texture. */
export const TRANSFER_FUNCTION_SIZE = 256;
