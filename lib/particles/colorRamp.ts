import { Color, DeveloperError } from "cesium";
import { formatUnits } from "../legend/formatUnits";
import { drawTickLabels } from "../legend/tickLabels";
import { floatDefine } from "../shaders/floatDefine";
import type { SpeedColorStop } from "./particleOptions";

/** Texels of the ramp texture the draw pass reads (speed → colour). */
export const RAMP_TEXELS = 256;

/**
 * The share of a particle's lifetime over which it fades in at birth and out before death (color.chunk.glsl), so
 * births and deaths do not blink; a crowded particle is shed by shortening its life to start this fade now
 * (update.frag.glsl). A define of the programs that colour or age particles.
 */
export const LIFE_FADE_FRACTION = 0.1;

/** {@link LIFE_FADE_FRACTION} as a shader define. */
export function lifeFadeDefine(): string {
  return floatDefine("LIFE_FADE_FRACTION", LIFE_FADE_FRACTION);
}

const scratchColor = new Color();

function parseColor(css: string, index: number): Color {
  const color = Color.fromCssColorString(css, scratchColor);
  if (color === undefined) {
    throw new DeveloperError(
      `WindParticlePrimitive: colorRamp[${index}].color must be a CSS colour, got ${JSON.stringify(css)}.`,
    );
  }
  return color;
}

/**
 * Samples `stops` (ascending speeds, linear in between, clamped outside) at RAMP_TEXELS speeds evenly spaced
 * from the first to the last stop, as RGBA8 into `out` (RAMP_TEXELS × 4 bytes).
 *
 * @returns The speeds of the first and last texel, m/s: the draw maps speed into the texture with them.
 * @throws DeveloperError naming the stop whose colour is not a CSS colour.
 */
export function rampToRgba(
  stops: readonly SpeedColorStop[],
  out: Uint8Array,
): { minimumMps: number; maximumMps: number } {
  const colors = stops.map((stop, i) => {
    const c = parseColor(stop.color, i);
    return [c.red, c.green, c.blue, c.alpha];
  });
  const minimumMps = stops[0].speedMps;
  const maximumMps = stops.length > 1 ? stops[stops.length - 1].speedMps : minimumMps + 1;
  let upper = 0;
  for (let i = 0; i < RAMP_TEXELS; i++) {
    const speed = minimumMps + ((maximumMps - minimumMps) * i) / (RAMP_TEXELS - 1);
    while (upper < stops.length - 1 && stops[upper].speedMps < speed) upper++;
    const lower = Math.max(0, upper - 1);
    const span = stops[upper].speedMps - stops[lower].speedMps;
    const t = span > 0 ? Math.min(1, Math.max(0, (speed - stops[lower].speedMps) / span)) : 1;
    for (let channel = 0; channel < 4; channel++) {
      const value = colors[lower][channel] + (colors[upper][channel] - colors[lower][channel]) * t;
      out[4 * i + channel] = Math.round(255 * value);
    }
  }
  return { minimumMps, maximumMps };
}

/** Options of {@link createSpeedLegend}. */
export interface SpeedLegendOptions {
  /** CSS pixels. Default 240. */
  readonly widthPx?: number;
  /** CSS pixels, bar and labels. Default 40. */
  readonly heightPx?: number;
  /**
   * Ticks to mark, m/s; a tick whose label would touch another label is marked without one. Default: the stops'
   * speeds.
   */
  readonly ticksMps?: readonly number[];
  /** Units after the last number, formatted by {@link formatUnits} ("m s**-1" reads "m s⁻¹"). Default "m/s". */
  readonly units?: string;
  /** The document to make the canvas in. Default the page's. */
  readonly document?: Document;
}

/**
 * A legend for a speed colour ramp: a canvas with the ramp as a horizontal bar and labelled ticks, to put in
 * the page next to the Viewer (it matches the particles' colours exactly: it is drawn from the same texels).
 * Labels are measured in the canvas's font and never touch each other or the units, at any width: labels that
 * would are left out (the ends are kept, the units follow the last number).
 *
 * @example
 * document.body.append(createSpeedLegend(PARTICLE_DEFAULTS.colorRamp));
 */
export function createSpeedLegend(
  stops: readonly SpeedColorStop[],
  options: SpeedLegendOptions = {},
): HTMLCanvasElement {
  const doc = options.document ?? document;
  const width = options.widthPx ?? 240;
  const height = options.heightPx ?? 40;
  const canvas = doc.createElement("canvas");
  canvas.width = width;
  canvas.height = height;
  const context = canvas.getContext("2d");
  if (context === null) throw new DeveloperError("createSpeedLegend: the canvas has no 2D context.");
  const rgba = new Uint8Array(RAMP_TEXELS * 4);
  const { minimumMps, maximumMps } = rampToRgba(stops, rgba);
  const barHeight = Math.round(height * 0.5);
  for (let x = 0; x < width; x++) {
    const i = Math.round((x / Math.max(1, width - 1)) * (RAMP_TEXELS - 1));
    context.fillStyle = `rgba(${rgba[4 * i]}, ${rgba[4 * i + 1]}, ${rgba[4 * i + 2]}, ${rgba[4 * i + 3] / 255})`;
    context.fillRect(x, 0, 1, barHeight);
  }
  context.fillStyle = "#ffffff";
  context.font = `${Math.max(8, height - barHeight - 4)}px sans-serif`;
  context.textBaseline = "top";
  const ticks = (options.ticksMps ?? stops.map((s) => s.speedMps)).map((tick) => ({
    xPx: ((tick - minimumMps) / (maximumMps - minimumMps)) * (width - 1),
    text: `${tick}`,
  }));
  for (const tick of ticks) context.fillRect(Math.round(tick.xPx), barHeight, 1, 3);
  drawTickLabels(context, ticks, formatUnits(options.units ?? "m/s"), width, barHeight + 3);
  return canvas;
}
