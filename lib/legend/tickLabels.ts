/**
 * Tick labels of a horizontal legend that never touch: each label is measured, the units go with the label at the
 * right end, and the ticks between the ends are thinned evenly until their labels fit. Shared by the volume's and
 * the particles' legends, which do not import each other.
 */

/** A tick to label: its position along the legend, CSS pixels from the left, and its number as text. */
export interface LegendTick {
  readonly xPx: number;
  readonly text: string;
}

/** A label as drawn: its text and the box it takes, CSS pixels from the legend's left edge. */
export interface PlacedLabel {
  readonly text: string;
  readonly leftPx: number;
  readonly widthPx: number;
}

/**
 * The ticks in the order they are offered a place: the right end (it carries the units), the left end, then levels
 * of bisection, breadth first: the middle, the middles of the two halves, and so on.
 */
function bisectionLevels(count: number): number[][] {
  if (count <= 1) return count === 1 ? [[0]] : [];
  const levels = [[count - 1], [0]];
  let spans: [number, number][] = [[0, count - 1]];
  while (spans.length > 0) {
    const level: number[] = [];
    const next: [number, number][] = [];
    for (const [low, high] of spans) {
      if (high - low < 2) continue;
      const middle = Math.floor((low + high) / 2);
      level.push(middle);
      next.push([low, middle], [middle, high]);
    }
    if (level.length > 0) levels.push(level);
    spans = next;
  }
  return levels;
}

/**
 * Places tick labels so that any two are at least `gapPx` apart and each lies inside `[0, widthPx]` (a label wider
 * than the legend starts at 0). The number of each label is centred on its tick where it fits and pushed inward at
 * the edges; `units` follow the number of the rightmost tick, which is always kept, so the units can never collide
 * with another label. The leftmost tick comes next, then the ticks between by levels of bisection (the middle, the
 * quarters, …): a level is drawn only if all its labels fit, so the labels thin out evenly as the legend narrows.
 *
 * @param ticks - The ticks, in any order.
 * @param units - Shown after the rightmost number (already formatted for people); `""` for none.
 * @param widthPx - Width of the legend, CSS pixels.
 * @param measure - Advance width of a text in the legend's font, CSS pixels (the 2D context's `measureText`).
 * @param gapPx - Least space between two labels, CSS pixels.
 * @returns The labels to draw, left to right.
 * @example
 * const measure = (text: string) => context.measureText(text).width;
 * layoutTickLabels([{ xPx: 0, text: "0" }, { xPx: 219, text: "60" }], "m s⁻¹", 220, measure, 6);
 */
export function layoutTickLabels(
  ticks: readonly LegendTick[],
  units: string,
  widthPx: number,
  measure: (text: string) => number,
  gapPx: number,
): PlacedLabel[] {
  const sorted = [...ticks].sort((a, b) => a.xPx - b.xPx);
  const place = (index: number): PlacedLabel => {
    const tick = sorted[index];
    const text = index === sorted.length - 1 && units !== "" ? `${tick.text} ${units}` : tick.text;
    const width = measure(text);
    return { text, leftPx: Math.max(0, Math.min(tick.xPx - measure(tick.text) / 2, widthPx - width)), widthPx: width };
  };
  const apart = (a: PlacedLabel, b: PlacedLabel) =>
    a.leftPx >= b.leftPx + b.widthPx + gapPx || b.leftPx >= a.leftPx + a.widthPx + gapPx;
  const placed: PlacedLabel[] = [];
  for (const level of bisectionLevels(sorted.length)) {
    const candidates = level.map(place);
    const fits = candidates.every(
      (candidate, i) =>
        placed.every((other) => apart(candidate, other)) &&
        candidates.slice(0, i).every((other) => apart(candidate, other)),
    );
    if (!fits) break;
    placed.push(...candidates);
  }
  return placed.sort((a, b) => a.leftPx - b.leftPx);
}

/**
 * Lays out the tick labels with the context's font (see {@link layoutTickLabels}; the gap is the width of a digit)
 * and draws them at `yPx` with the context's fill style and baseline.
 *
 * @returns The labels drawn, left to right.
 */
export function drawTickLabels(
  context: CanvasRenderingContext2D,
  ticks: readonly LegendTick[],
  units: string,
  widthPx: number,
  yPx: number,
): PlacedLabel[] {
  const measure = (text: string) => context.measureText(text).width;
  const labels = layoutTickLabels(ticks, units, widthPx, measure, measure("0"));
  context.textAlign = "left";
  for (const label of labels) context.fillText(label.text, label.leftPx, yPx);
  return labels;
}
