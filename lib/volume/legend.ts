/**
 * A colour bar for the volume's transfer function: the ramp over the value
 * range, the opacity curve over it, and labelled ticks with the units.
 */
import { DeveloperError } from "cesium";
import { fromHalfBits } from "../data/halfFloat";
import { formatUnits } from "../legend/formatUnits";
import { drawTickLabels } from "../legend/tickLabels";
import { TRANSFER_FUNCTION_SIZE } from "./volumeTypes";

/** Options of {@link drawVolumeLegend}. */
export interface VolumeLegendOptions {
  /** The lookup table (RGBA half-float bits) from `TyphoonVolumePrimitive.transferFunctionTable`. */
  readonly table: Uint16Array;
  /** [min, max] in `units`. */
  readonly valueRange: readonly [number, number];
  /** Shown after the last number, formatted by {@link formatUnits} ("m s-1" reads "m s⁻¹"). */
  readonly units: string;
  /** Number of ticks to label (≥ 2), evenly spaced; labels that would touch another are left out. Default 5. */
  readonly ticks?: number;
  /** CSS font. Default "11px sans-serif". */
  readonly font?: string;
  /** Text colour. Default "#fff". */
  readonly textColor?: string;
}

/**
 * Draws the legend into `canvas` (its current size): the ramp as a bar in its upper part, the opacity curve as a
 * white line over it, tick labels below, measured in the font so that they never touch each other or the units at
 * any width. Returns the canvas.
 *
 * @example drawVolumeLegend(document.createElement("canvas"), { table: volume.transferFunctionTable, valueRange: volume.valueRange, units: "m s-1" })
 * Performance: O(canvas width); draws on the CPU.
 */
export function drawVolumeLegend(canvas: HTMLCanvasElement, options: VolumeLegendOptions): HTMLCanvasElement {
  const ctx = canvas.getContext("2d");
  if (ctx === null) throw new DeveloperError("drawVolumeLegend: canvas has no 2D context.");
  const ticks = options.ticks ?? 5;
  if (!Number.isInteger(ticks) || ticks < 2) {
    throw new DeveloperError(`drawVolumeLegend: options.ticks must be an integer ≥ 2, got ${ticks}.`);
  }
  const { table, valueRange, units } = options;
  const width = canvas.width;
  const barHeight = Math.max(4, Math.round(canvas.height * 0.55));
  ctx.clearRect(0, 0, width, canvas.height);
  const margin = 6;
  const barWidth = Math.max(1, width - 2 * margin);
  for (let x = 0; x < barWidth; x++) {
    const i = Math.round((x / Math.max(1, barWidth - 1)) * (TRANSFER_FUNCTION_SIZE - 1));
    const [r, g, b] = [0, 1, 2].map((c) => Math.round(255 * fromHalfBits(table[4 * i + c])));
    ctx.fillStyle = `rgb(${r},${g},${b})`;
    ctx.fillRect(margin + x, 0, 1, barHeight);
  }
  // The opacity curve, scaled to the largest opacity so a faint curve still reads.
  let maxAlpha = 1 / 255;
  for (let i = 0; i < TRANSFER_FUNCTION_SIZE; i++) maxAlpha = Math.max(maxAlpha, fromHalfBits(table[4 * i + 3]));
  ctx.strokeStyle = "#fff";
  ctx.beginPath();
  for (let x = 0; x < barWidth; x++) {
    const i = Math.round((x / Math.max(1, barWidth - 1)) * (TRANSFER_FUNCTION_SIZE - 1));
    const y = barHeight - 1 - (fromHalfBits(table[4 * i + 3]) / maxAlpha) * (barHeight - 2);
    if (x === 0) ctx.moveTo(margin + x, y);
    else ctx.lineTo(margin + x, y);
  }
  ctx.stroke();
  ctx.fillStyle = options.textColor ?? "#fff";
  ctx.font = options.font ?? "11px sans-serif";
  ctx.textBaseline = "top";
  const labels = Array.from({ length: ticks }, (_, t) => {
    const f = t / (ticks - 1);
    return { xPx: margin + f * (barWidth - 1), text: formatTick(valueRange[0] + (valueRange[1] - valueRange[0]) * f) };
  });
  drawTickLabels(ctx, labels, formatUnits(units), width, barHeight + 3);
  return canvas;
}

/** Up to three significant decimals, no trailing zeros. */
function formatTick(value: number): string {
  return String(Number(value.toPrecision(3)));
}
