/**
 * The transfer function: colour and opacity stops → a 256-texel RGBA16F lookup
 * table that the shader samples linearly, and the same lookup on the CPU (so
 * the reference ray caster sees the very values the GPU sees). Half floats, not
 * bytes: an 8-bit table holds no opacity between 0 and 1/255, and faint air over
 * a long ray needs less (docs/accuracy.md, the stability studies).
 */
import { Color, DeveloperError } from "cesium";
import { fromHalfBits, toHalfBits } from "../data/halfFloat";
import { TRANSFER_FUNCTION_SIZE, type ColorStop, type OpacityStop } from "./volumeTypes";

const scratchColor = new Color();

/** [r, g, b] in [0, 1] of a CSS colour or an [r, g, b] triple; throws naming `name` when it is neither. */
export function parseColor(color: unknown, name: string, result: number[]): number[] {
  if (typeof color === "string") {
    const parsed = Color.fromCssColorString(color, scratchColor);
    if (parsed === undefined) throw new DeveloperError(`${name} must be a CSS colour, got ${JSON.stringify(color)}.`);
    result[0] = parsed.red;
    result[1] = parsed.green;
    result[2] = parsed.blue;
    return result;
  }
  if (Array.isArray(color) && color.length === 3 && color.every((c) => typeof c === "number" && c >= 0 && c <= 1)) {
    result[0] = color[0];
    result[1] = color[1];
    result[2] = color[2];
    return result;
  }
  throw new DeveloperError(`${name} must be a CSS colour or [r, g, b] in [0, 1], got ${JSON.stringify(color)}.`);
}

/** Checks a stop list: at least one stop, positions in [0, 1] and ascending. */
export function checkStops(stops: unknown, name: string, valueKey: "color" | "opacity"): void {
  if (!Array.isArray(stops) || stops.length === 0) {
    throw new DeveloperError(
      `${name} must be a non-empty array of { position, ${valueKey} }, got ${JSON.stringify(stops)}.`,
    );
  }
  let previous = -Infinity;
  stops.forEach((stop, i) => {
    const position = (stop as { position?: unknown })?.position;
    if (typeof position !== "number" || !(position >= 0 && position <= 1) || position < previous) {
      throw new DeveloperError(
        `${name}[${i}].position must be a number in [0, 1], not below the previous stop's, got ${JSON.stringify(position)}.`,
      );
    }
    previous = position;
    const value = (stop as Record<string, unknown>)[valueKey];
    if (valueKey === "opacity" && !(typeof value === "number" && value >= 0 && value <= 1)) {
      throw new DeveloperError(`${name}[${i}].opacity must be a number in [0, 1], got ${JSON.stringify(value)}.`);
    }
    if (valueKey === "color") parseColor(value, `${name}[${i}].color`, [0, 0, 0]);
  });
}

/** Piecewise-linear interpolation of stops at x, constant beyond the first and last stop. */
function interpolateStops<T extends { position: number }>(
  stops: readonly T[],
  x: number,
  read: (stop: T, channel: number) => number,
  channel: number,
): number {
  if (x <= stops[0].position) return read(stops[0], channel);
  for (let i = 1; i < stops.length; i++) {
    const b = stops[i];
    if (x <= b.position) {
      const a = stops[i - 1];
      const span = b.position - a.position;
      const f = span > 0 ? (x - a.position) / span : 1;
      return read(a, channel) + (read(b, channel) - read(a, channel)) * f;
    }
  }
  return read(stops[stops.length - 1], channel);
}

/**
 * Writes the lookup table (RGBA half floats as IEEE binary16 bits, TRANSFER_FUNCTION_SIZE texels; texel i holds
 * x = i / (size − 1)) into `result`. Colour is not premultiplied; alpha is the opacity of one opacity length of path
 * (`opacityLengthM`). Half floats keep 11 significant bits down to 6.1e-5: 0.002 is stored as 0.0020008.
 */
export function buildTransferFunction(
  colorStops: readonly ColorStop[],
  opacityStops: readonly OpacityStop[],
  result: Uint16Array,
): Uint16Array {
  const colors = colorStops.map((stop, i) => parseColor(stop.color, `colorStops[${i}].color`, [0, 0, 0]));
  const indexed = colorStops.map((stop, i) => ({ position: stop.position, rgb: colors[i] }));
  for (let i = 0; i < TRANSFER_FUNCTION_SIZE; i++) {
    const x = i / (TRANSFER_FUNCTION_SIZE - 1);
    for (let c = 0; c < 3; c++) {
      result[4 * i + c] = toHalfBits(interpolateStops(indexed, x, (s, ch) => s.rgb[ch], c));
    }
    result[4 * i + 3] = toHalfBits(interpolateStops(opacityStops, x, (s) => s.opacity, 0));
  }
  return result;
}

/**
 * The table as the GPU's linear filter reads it at normalized value x ∈ [0, 1] (texel centres at (i + ½)/size, the
 * shader remaps x onto them), RGBA in [0, 1] written into `result`.
 */
export function lookupTransferFunction(table: Uint16Array, x: number, result: Float64Array | number[]): void {
  const p = Math.min(1, Math.max(0, x)) * (TRANSFER_FUNCTION_SIZE - 1);
  const i = Math.min(TRANSFER_FUNCTION_SIZE - 2, Math.floor(p));
  const f = p - i;
  for (let c = 0; c < 4; c++) {
    const a = fromHalfBits(table[4 * i + c]);
    result[c] = a + (fromHalfBits(table[4 * i + 4 + c]) - a) * f;
  }
}

/**
 * For empty-space skipping: `result[i]` is the first texel j ≥ i of `table` whose opacity is not zero, or
 * TRANSFER_FUNCTION_SIZE when there is none. A value range whose table span [⌊lo⌋, ⌈hi⌉] holds no such texel draws
 * nothing under the linear filter. Performance: O(TRANSFER_FUNCTION_SIZE).
 */
export function buildOpaqueAhead(table: Uint16Array, result: Uint16Array): Uint16Array {
  let next = TRANSFER_FUNCTION_SIZE;
  for (let i = TRANSFER_FUNCTION_SIZE - 1; i >= 0; i--) {
    if (fromHalfBits(table[4 * i + 3]) > 0) next = i;
    result[i] = next;
  }
  return result;
}

/**
 * Whether any value in [low, high] can have opacity: false for an empty range (low > high: no value) and for one the
 * table maps to zero opacity throughout; values outside `valueRange` are clamped onto it, as the shader clamps them.
 */
export function rangeMayBeOpaque(
  opaqueAhead: Uint16Array,
  low: number,
  high: number,
  valueRange: readonly [number, number],
): boolean {
  if (!(low <= high)) return false;
  const last = TRANSFER_FUNCTION_SIZE - 1;
  const span = valueRange[1] - valueRange[0];
  const from = Math.floor(Math.min(1, Math.max(0, (low - valueRange[0]) / span)) * last);
  const to = Math.ceil(Math.min(1, Math.max(0, (high - valueRange[0]) / span)) * last);
  return opaqueAhead[from] <= to;
}

/**
 * Whether a cell whose values lie in [low, high] (the variable's whole range) can draw nothing: whether two
 * neighbouring texels of the table over that range both have no opacity (a cell's table span holds at least two
 * texels). False turns empty-space skipping off for the frame: no cell could be skipped, and the check would cost.
 */
export function mayHaveEmptyCells(
  opaqueAhead: Uint16Array,
  low: number,
  high: number,
  valueRange: readonly [number, number],
): boolean {
  const last = TRANSFER_FUNCTION_SIZE - 1;
  const span = valueRange[1] - valueRange[0];
  const from = Math.floor(Math.min(1, Math.max(0, (low - valueRange[0]) / span)) * last);
  const to = Math.ceil(Math.min(1, Math.max(0, (high - valueRange[0]) / span)) * last);
  for (let t = from; t < to; t++) if (opaqueAhead[t] > t + 1) return true;
  return false;
}
