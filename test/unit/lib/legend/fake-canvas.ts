// A canvas for legends in node: its 2D context records the text drawn and measures every character as CHAR_PX wide,
// so tests can check where labels land without a browser.

/** The advance width of one character in the fake font, CSS pixels (about a digit of 11px sans-serif). */
export const CHAR_PX = 6;

/** A fillText call: the text and the box it takes, from the measured width. */
export interface DrawnText {
  readonly text: string;
  readonly leftPx: number;
  readonly rightPx: number;
}

/** A fake canvas (cast it to HTMLCanvasElement), the texts its context drew, and a document that makes it. */
export function fakeCanvas(width = 300, height = 150) {
  const texts: DrawnText[] = [];
  const measure = (text: string) => [...text].length * CHAR_PX;
  const context = {
    fillStyle: "",
    strokeStyle: "",
    font: "",
    textAlign: "start" as CanvasTextAlign,
    textBaseline: "alphabetic",
    measureText: (text: string) => ({ width: measure(text) }),
    fillText(text: string, x: number) {
      // Only the alignments the legends use.
      const left = context.textAlign === "left" || context.textAlign === "start" ? x : Number.NaN;
      texts.push({ text, leftPx: left, rightPx: left + measure(text) });
    },
    fillRect() {},
    clearRect() {},
    beginPath() {},
    moveTo() {},
    lineTo() {},
    stroke() {},
  };
  const canvas = { width, height, getContext: (kind: string) => (kind === "2d" ? context : null) };
  const document = { createElement: () => canvas };
  return {
    canvas: canvas as unknown as HTMLCanvasElement,
    document: document as unknown as Document,
    texts,
  };
}

/** The smallest space between two drawn texts, left to right; Infinity for fewer than two. */
export function smallestGapPx(texts: readonly DrawnText[]): number {
  const sorted = [...texts].sort((a, b) => a.leftPx - b.leftPx);
  let gap = Infinity;
  for (let i = 1; i < sorted.length; i++) gap = Math.min(gap, sorted[i].leftPx - sorted[i - 1].rightPx);
  return gap;
}
