/**
 * Checks of the volume's options: each failure is a DeveloperError that names
 * the option, what was expected and what came.
 */
import { DeveloperError } from "cesium";
import { checkStops, parseColor } from "./transferFunction";
import { INTERPOLATION_CODES, type ClipBounds, type InterpolationMode } from "./volumeDefaults";

const WHO = "TyphoonVolumePrimitive";

function fail(name: string, expected: string, value: unknown): never {
  throw new DeveloperError(`${WHO}: ${name} must be ${expected}, got ${describe(value)}.`);
}

function describe(value: unknown): string {
  if (typeof value === "number") return String(value);
  if (value === undefined) return "undefined";
  try {
    return JSON.stringify(value);
  } catch {
    return String(value);
  }
}

/** A finite number in [min, max] (either end open when `open`). */
export function checkNumber(name: string, value: unknown, min: number, max: number, open = false): number {
  const ok =
    typeof value === "number" &&
    Number.isFinite(value) &&
    (open ? value > min && value < max : value >= min && value <= max);
  if (!ok) fail(name, open ? `a number in (${min}, ${max})` : `a number in [${min}, ${max}]`, value);
  return value as number;
}

/** An integer in [min, max]. */
export function checkInteger(name: string, value: unknown, min: number, max: number): number {
  if (!(typeof value === "number" && Number.isInteger(value) && value >= min && value <= max)) {
    fail(name, `an integer in [${min}, ${max}]`, value);
  }
  return value as number;
}

/** earlyTerminationAlpha: in (0, 1]; 1 never ends a ray early. */
export function checkTermination(value: unknown): number {
  if (!(typeof value === "number" && value > 0 && value <= 1))
    fail("earlyTerminationAlpha", "a number in (0, 1]", value);
  return value as number;
}

/** true or false. */
export function checkBoolean(name: string, value: unknown): boolean {
  if (typeof value !== "boolean") fail(name, "true or false", value);
  return value as boolean;
}

/** One of the {@link InterpolationMode}s. */
export function checkInterpolation(value: unknown): InterpolationMode {
  if (typeof value !== "string" || !(value in INTERPOLATION_CODES)) {
    fail(
      "interpolation",
      `one of ${Object.keys(INTERPOLATION_CODES)
        .map((m) => `"${m}"`)
        .join(", ")}`,
      value,
    );
  }
  return value as InterpolationMode;
}

/** [min, max] with min < max, finite. */
export function checkValueRange(value: unknown): [number, number] {
  if (
    !Array.isArray(value) ||
    value.length !== 2 ||
    !value.every((v) => typeof v === "number" && Number.isFinite(v)) ||
    !(value[0] < value[1])
  ) {
    fail("valueRange", "[min, max] with finite min < max", value);
  }
  return [value[0], value[1]];
}

/** Clip sides: degrees and metres, each optional, south ≤ north and min ≤ max where both are given. */
export function checkClip(value: unknown): ClipBounds {
  if (typeof value !== "object" || value === null || Array.isArray(value)) {
    fail("clip", "an object { west?, south?, east?, north?, minimumHeightM?, maximumHeightM? }", value);
  }
  const clip = value as Record<string, unknown>;
  const known = ["west", "south", "east", "north", "minimumHeightM", "maximumHeightM"];
  for (const key of Object.keys(clip)) {
    if (!known.includes(key)) fail(`clip.${key}`, `one of the keys ${known.join(", ")} (unknown key)`, clip[key]);
    if (clip[key] !== undefined && !(typeof clip[key] === "number" && Number.isFinite(clip[key]))) {
      fail(`clip.${key}`, "a finite number", clip[key]);
    }
  }
  for (const key of ["south", "north"]) {
    if (clip[key] !== undefined) checkNumber(`clip.${key}`, clip[key], -90, 90);
  }
  if (clip.south !== undefined && clip.north !== undefined && (clip.south as number) > (clip.north as number)) {
    fail("clip.north", `≥ clip.south (${clip.south})`, clip.north);
  }
  const low = clip.minimumHeightM as number | undefined;
  const high = clip.maximumHeightM as number | undefined;
  if (low !== undefined && high !== undefined && low > high)
    fail("clip.maximumHeightM", `≥ clip.minimumHeightM (${low})`, high);
  return { ...(clip as ClipBounds) };
}

/** The edge colour as [r, g, b]. */
export function checkColor(name: string, value: unknown): number[] {
  try {
    return parseColor(value, name, [0, 0, 0]);
  } catch {
    return fail(name, "a CSS colour or [r, g, b] in [0, 1]", value);
  }
}

/** Colour stops: see transferFunction.checkStops. */
export function checkColorStops(value: unknown): void {
  checkStops(value, `${WHO}: colorStops`, "color");
}

/** Opacity stops: see transferFunction.checkStops. */
export function checkOpacityStops(value: unknown): void {
  checkStops(value, `${WHO}: opacityStops`, "opacity");
}
