/**
 * The options of {@link TyphoonVolumePrimitive}, their defaults (one object,
 * mirrored in docs/volume.md) and the enum codes that the shaders receive as
 * `#define`s, so no constant is typed twice.
 */
import { DEFAULT_HEIGHT_EXAGGERATION } from "../fusion/drawnHeight";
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

/** Options of {@link TyphoonVolumePrimitive}. Every one except `field` has a default in {@link VOLUME_DEFAULTS}. */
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
  readonly heightExaggeration?: number;
  readonly colorStops?: readonly ColorStop[];
  readonly opacityStops?: readonly OpacityStop[];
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

/** The defaults of {@link TyphoonVolumeOptions}, with meaning and units. docs/volume.md mirrors this object. */
export const VOLUME_DEFAULTS = {
  /** The variable drawn. */
  variable: "speed",
  /** False draws nothing and pushes no command. */
  show: true,
  /**
   * Resampling method (paper §3.1.1 and §3.1.3). Hardware trilinear: faster and more accurate than the paper's
   * hybrid on every view measured (docs/performance.md).
   */
  interpolation: "trilinear" as InterpolationMode,
  /** s of Eq. 9: every s-th sample is trilinear, the ones between are linear in the two trilinear anchors. */
  hybridSpacing: 3,
  /** Distance between samples along a ray, in voxels (the ray's length in texel units of the level shown). */
  stepVoxels: 0.5,
  /** Most samples one ray takes; longer rays take longer steps (opacity is corrected for it). */
  maximumSamples: 256,
  /** Front-to-back compositing stops once accumulated opacity reaches this (0–1; 1 never stops early). */
  earlyTerminationAlpha: 0.98,
  /** Offset each pixel's first sample by a per-pixel hash of up to one step, trading banding for noise. */
  jitter: false,
  /** Data heights are multiplied by this before drawing (the paper exaggerates); then by scene.verticalExaggeration. */
  heightExaggeration: DEFAULT_HEIGHT_EXAGGERATION,
  /** Colour ramp, red high through blue low as in the paper, positions in [0, 1] of `valueRange`. */
  colorStops: [
    { position: 0, color: [0.0, 0.0, 1.0] },
    { position: 0.25, color: [0.0, 0.75, 1.0] },
    { position: 0.5, color: [0.0, 1.0, 0.0] },
    { position: 0.75, color: [1.0, 1.0, 0.0] },
    { position: 1, color: [1.0, 0.0, 0.0] },
  ] as readonly ColorStop[],
  /** Opacity per voxel of path length, so calm air is clear and the eyewall dense. */
  opacityStops: [
    { position: 0, opacity: 0 },
    { position: 0.3, opacity: 0.02 },
    { position: 1, opacity: 0.35 },
  ] as readonly OpacityStop[],
  /** Sections: none. */
  clip: {} as ClipBounds,
  edges: { enabled: false, threshold: 0.3, strength: 0.8, color: [1, 1, 1] } as EdgeOptions,
  silhouette: { enabled: false, strength: 0.6, exponent: 2 } as SilhouetteOptions,
  /** Accumulated opacity where pick() reports the point. */
  pickOpacity: 0.1,
  /** Fused: particles in front are seen whole, inside the eye through the volume before them, behind it dimmed. */
  fusion: true,
  /** 0: a particle behind the volume is dimmed by the volume's full opacity (physically right); 1: not at all. */
  fusionLambda: 0,
} as const;

/** Entries of the height → level lookup table the shader interpolates (a multiple of 4: it is sent as vec4s). */
export const HEIGHT_TABLE_SIZE = 128;

/** Texels of the transfer-function lookup texture. */
export const TRANSFER_FUNCTION_SIZE = 256;
