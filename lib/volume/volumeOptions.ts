/**
 * The volume's options: one table (default and check per option) that the constructor, the property setters, the
 * uniforms and the CPU picker all read, and the exported {@link VOLUME_DEFAULTS} read off it. docs/volume.md mirrors
 * the table. Each failure is a DeveloperError that names the option, what was expected and what came.
 */
import type { FieldVariable } from "../field/fieldTypes";
import { HEIGHT_EXAGGERATION_OPTION } from "../geometry/drawnHeight";
import {
  booleanOption,
  checkBoolean,
  checkNumber,
  defaultsOf,
  enumOption,
  fail,
  integerOption,
  numberOption,
  type OptionSpec,
  type OptionTable,
} from "../options/optionTable";
import { checkStops, parseColor } from "./transferFunction";
import {
  INTERPOLATION_CODES,
  type ClipBounds,
  type ColorStop,
  type EdgeOptions,
  type InterpolationMode,
  type OpacityStop,
  type SilhouetteOptions,
  type VolumeOptionValues,
} from "./volumeTypes";

/** The name every volume error starts with. */
export const VOLUME_WHO = "TyphoonVolumePrimitive";

/** What the volume's checks need beyond the value: the field's variables. */
export interface VolumeOptionContext {
  readonly variables: Readonly<Record<string, FieldVariable>>;
}

const variableOption: OptionSpec<string, VolumeOptionContext> = {
  default: "speed",
  check: (value, name, who, { variables }) => {
    if (typeof value !== "string" || variables[value] === undefined) {
      const names = Object.keys(variables).map((n) => `"${n}"`);
      fail(who, name, `one of the field's ${names.join(", ")}`, value);
    }
    return value;
  },
};

function stopsOption<T>(defaultValue: readonly T[], valueKey: "color" | "opacity"): OptionSpec<readonly T[], unknown> {
  return {
    default: defaultValue,
    check: (value, name, who) => {
      checkStops(value, `${who}: ${name}`, valueKey);
      return value as readonly T[];
    },
  };
}

const valueRangeOption: OptionSpec<readonly [number, number] | undefined, unknown> = {
  default: undefined,
  check: (value, name, who) => {
    const ok =
      Array.isArray(value) &&
      value.length === 2 &&
      value.every((v) => typeof v === "number" && Number.isFinite(v)) &&
      value[0] < value[1];
    if (!ok) fail(who, name, "[min, max] with finite min < max", value);
    return [value[0], value[1]];
  },
};

const opacityLengthOption: OptionSpec<number | undefined, unknown> = {
  default: undefined,
  check: (value, name, who) => checkNumber(who, name, value, 1, 1e7),
};

const CLIP_KEYS = ["west", "south", "east", "north", "minimumHeightM", "maximumHeightM"];

const clipOption: OptionSpec<ClipBounds, unknown> = {
  default: Object.freeze({}),
  check: (value, name, who) => {
    if (typeof value !== "object" || value === null || Array.isArray(value)) {
      fail(who, name, "an object { west?, south?, east?, north?, minimumHeightM?, maximumHeightM? }", value);
    }
    const clip = value as Record<string, unknown>;
    for (const key of Object.keys(clip)) {
      if (!CLIP_KEYS.includes(key))
        fail(who, `${name}.${key}`, `one of the keys ${CLIP_KEYS.join(", ")} (unknown key)`, clip[key]);
      if (clip[key] !== undefined && !(typeof clip[key] === "number" && Number.isFinite(clip[key]))) {
        fail(who, `${name}.${key}`, "a finite number", clip[key]);
      }
    }
    for (const key of ["south", "north"]) {
      if (clip[key] !== undefined) checkNumber(who, `${name}.${key}`, clip[key], -90, 90);
    }
    const { south, north, minimumHeightM: low, maximumHeightM: high } = clip as ClipBounds;
    if (south !== undefined && north !== undefined && south > north)
      fail(who, `${name}.north`, `≥ ${name}.south (${south})`, north);
    if (low !== undefined && high !== undefined && low > high) {
      fail(who, `${name}.maximumHeightM`, `≥ ${name}.minimumHeightM (${low})`, high);
    }
    return { ...(clip as ClipBounds) };
  },
};

/** Checks a colour (CSS or [r, g, b] in [0, 1]) with the volume's message. */
function checkColor(who: string, name: string, value: unknown): void {
  try {
    parseColor(value, name, [0, 0, 0]);
  } catch {
    fail(who, name, "a CSS colour or [r, g, b] in [0, 1]", value);
  }
}

/** A partial object updates the fields it names: the check merges it into the options in effect. */
const edgesOption: OptionSpec<EdgeOptions, unknown> = {
  default: Object.freeze({ enabled: false, threshold: 0.3, strength: 0.8, color: [1, 1, 1] as const }),
  check: (value, name, who, _context, previous) => {
    const next = { ...previous, ...(value as Partial<EdgeOptions>) };
    checkBoolean(who, `${name}.enabled`, next.enabled);
    checkNumber(who, `${name}.threshold`, next.threshold, 0, 8);
    checkNumber(who, `${name}.strength`, next.strength, 0, 1);
    checkColor(who, `${name}.color`, next.color);
    return next;
  },
};

const silhouetteOption: OptionSpec<SilhouetteOptions, unknown> = {
  default: Object.freeze({ enabled: false, strength: 0.6, exponent: 2 }),
  check: (value, name, who, _context, previous) => {
    const next = { ...previous, ...(value as Partial<SilhouetteOptions>) };
    checkBoolean(who, `${name}.enabled`, next.enabled);
    checkNumber(who, `${name}.strength`, next.strength, 0, 1);
    checkNumber(who, `${name}.exponent`, next.exponent, 0.1, 64);
    return next;
  },
};

/**
 * Every option of {@link TyphoonVolumeOptions} but `field` and `fusionGroup`: its default and its accepted values.
 * The constructor resolves against it and each property setter checks against it; docs/volume.md mirrors it.
 */
export const VOLUME_OPTIONS: OptionTable<VolumeOptionValues, VolumeOptionContext> = Object.freeze({
  /** The variable drawn: one of the field's (read-only after construction). */
  variable: variableOption,
  /** False draws nothing and pushes no command. */
  show: booleanOption(true),
  /**
   * Resampling method (paper §3.1.1 and §3.1.3): "nearest", "trilinear", "trilinear-manual" or "hybrid". Hardware
   * trilinear: faster and more accurate than the paper's hybrid on every view measured (docs/performance.md).
   */
  interpolation: enumOption<InterpolationMode>("trilinear", Object.keys(INTERPOLATION_CODES) as InterpolationMode[]),
  /** s of Eq. 9, an integer 1–64: every s-th sample is trilinear, the ones between are linear in the two trilinear anchors. */
  hybridSpacing: integerOption(3, 1, 64),
  /** Distance between samples along a ray, voxels of the level shown (0.01–16). */
  stepVoxels: numberOption(0.5, 0.01, 16),
  /** Most samples one ray takes (1–4096); longer rays take longer steps (opacity is corrected for it). */
  maximumSamples: integerOption(256, 1, 4096),
  /** Front-to-back compositing stops once accumulated opacity reaches this, (0, 1]; 1 never stops early. */
  earlyTerminationAlpha: numberOption(0.98, 0, 1, "(]"),
  /** Offset each pixel's first sample by a per-pixel hash of up to one step, trading banding for noise. */
  jitter: booleanOption(false),
  /**
   * Pass over the samples of cells whose values the transfer function maps to zero opacity (not in "hybrid" mode):
   * the same image, fewer samples where calm air is clear (docs/volume.md, "Empty-space skipping").
   */
  emptySpaceSkipping: booleanOption(true),
  /** Data heights are multiplied by this before drawing (the paper exaggerates); then by scene.verticalExaggeration. */
  heightExaggeration: HEIGHT_EXAGGERATION_OPTION,
  /** Colour ramp, red high through blue low as in the paper, positions in [0, 1] of `valueRange`. Re-uploads 2 KiB. */
  colorStops: stopsOption<ColorStop>(
    Object.freeze([
      { position: 0, color: [0.0, 0.0, 1.0] },
      { position: 0.25, color: [0.0, 0.75, 1.0] },
      { position: 0.5, color: [0.0, 1.0, 0.0] },
      { position: 0.75, color: [1.0, 1.0, 0.0] },
      { position: 1, color: [1.0, 0.0, 0.0] },
    ] as const),
    "color",
  ),
  /**
   * Opacity of `opacityLengthM` of path, so calm air is clear and the eyewall dense. Each step is corrected for its
   * own length in metres (docs/volume.md, "Opacity per metre"). Re-uploads 2 KiB.
   */
  opacityStops: stopsOption<OpacityStop>(
    Object.freeze([
      { position: 0, opacity: 0 },
      { position: 0.3, opacity: 0.02 },
      { position: 1, opacity: 0.35 },
    ]),
    "opacity",
  ),
  /**
   * The path length, metres of the drawn scene (heights exaggerated), whose opacity the stops give, 1 m – 10,000 km;
   * default (undefined here) one latitude cell of the field's finest level (111 km for 1°, 27.8 km for 0.25°).
   */
  opacityLengthM: opacityLengthOption,
  /** [min, max] in the variable's units mapped onto the stops; default (undefined here) the variable's [min, max]. */
  valueRange: valueRangeOption,
  /** Sections, degrees and data metres; {} (the default) draws the whole domain. */
  clip: clipOption,
  /** Sobel edge enhancement: off, threshold 0.3 (Sobel magnitude of opacity, 0–8), strength 0.8 (0–1), white. */
  edges: edgesOption,
  /** Gradient silhouettes: off, strength 0.6 (0–1), exponent 2 (0.1–64). */
  silhouette: silhouetteOption,
  /** Accumulated opacity, in (0, 1), where pick() reports the point. */
  pickOpacity: numberOption(0.1, 0, 1, "()"),
  /** Fused: particles in front are seen whole, inside the eye through the volume before them, behind it dimmed. */
  fusion: booleanOption(true),
  /** λ of Eq. 12, 0–1. 0: a particle behind the volume is dimmed by the volume's full opacity (physically right); 1: not at all. */
  fusionLambda: numberOption(0, 0, 1),
});

/** The defaults of {@link TyphoonVolumeOptions}, read off {@link VOLUME_OPTIONS} (meaning and range there). */
export const VOLUME_DEFAULTS: Readonly<VolumeOptionValues> = defaultsOf(VOLUME_OPTIONS);
