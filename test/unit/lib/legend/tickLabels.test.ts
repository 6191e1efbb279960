// Tick labels of the legends: apart from each other and from the units at every width, inside the legend, the ends
// kept first.
import { layoutTickLabels, type LegendTick, type PlacedLabel } from "../../../../lib/legend/tickLabels";
import { CHAR_PX } from "./fake-canvas";

const measure = (text: string) => [...text].length * CHAR_PX;
const GAP_PX = CHAR_PX;

/** Ticks at `values` over [first, last] of a legend `widthPx` wide, as the particles' legend places them. */
function ticksAt(values: readonly number[], widthPx: number): LegendTick[] {
  const [low, high] = [values[0], values[values.length - 1]];
  return values.map((value) => ({ xPx: ((value - low) / (high - low)) * (widthPx - 1), text: String(value) }));
}

function expectApartAndInside(labels: readonly PlacedLabel[], widthPx: number) {
  for (let i = 1; i < labels.length; i++) {
    expect(labels[i].leftPx - (labels[i - 1].leftPx + labels[i - 1].widthPx)).toBeGreaterThanOrEqual(GAP_PX);
  }
  for (const label of labels) {
    expect(label.leftPx).toBeGreaterThanOrEqual(0);
    if (label.widthPx <= widthPx) expect(label.leftPx + label.widthPx).toBeLessThanOrEqual(widthPx);
  }
}

const STOPS = [0, 10, 20, 30, 45, 60];
const EVEN = [0, 12.5, 25, 37.5, 50];

test.each([
  ["the particles' stops", STOPS],
  ["five even ticks", EVEN],
])("%s: at every width from 20 to 600 px no two labels come closer than the gap", (_, values) => {
  for (let widthPx = 20; widthPx <= 600; widthPx++) {
    const labels = layoutTickLabels(ticksAt(values, widthPx), "m s⁻¹", widthPx, measure, GAP_PX);
    expectApartAndInside(labels, widthPx);
    // The units are drawn once, after the last number, which is always kept.
    expect(labels.filter((label) => label.text.includes("m s⁻¹")).map((label) => label.text)).toEqual([
      `${values[values.length - 1]} m s⁻¹`,
    ]);
    expect(labels[labels.length - 1].text).toBe(`${values[values.length - 1]} m s⁻¹`);
    // Wide enough for both ends, both are there.
    if (widthPx >= measure("0") + GAP_PX + measure(`${values[values.length - 1]} m s⁻¹`)) {
      expect(labels[0].text).toBe("0");
    }
  }
});

test("the demo's 220 px particle legend drops 45, which ran into the units, and keeps the rest", () => {
  const labels = layoutTickLabels(ticksAt(STOPS, 220), "m s⁻¹", 220, measure, GAP_PX);
  expect(labels.map((label) => label.text)).toEqual(["0", "10", "20", "30", "60 m s⁻¹"]);
  // Numbers centred on their ticks, the ends pushed inside.
  expect(labels[0].leftPx).toBe(0);
  expect(labels[1].leftPx).toBeCloseTo(36.5 - 6);
  expect(labels[4].leftPx + labels[4].widthPx).toBe(220);
});

test("narrow legends thin the ticks evenly from the middle out; wide ones keep them all", () => {
  const ticks = (widthPx: number) => ticksAt([0, 10, 20, 30, 40, 50, 60, 70, 80], widthPx);
  const texts = (widthPx: number) =>
    layoutTickLabels(ticks(widthPx), "", widthPx, measure, GAP_PX).map((label) => label.text);
  expect(texts(600)).toEqual(["0", "10", "20", "30", "40", "50", "60", "70", "80"]);
  expect(texts(110)).toEqual(["0", "20", "40", "60", "80"]);
  expect(texts(60)).toEqual(["0", "40", "80"]);
  expect(texts(20)).toEqual(["80"]);
});

test("ticks in any order, one tick, none", () => {
  const shuffled = [
    { xPx: 100, text: "10" },
    { xPx: 0, text: "0" },
  ];
  expect(layoutTickLabels(shuffled, "K", 101, measure, GAP_PX).map((label) => label.text)).toEqual(["0", "10 K"]);
  expect(layoutTickLabels([{ xPx: 50, text: "5" }], "K", 100, measure, GAP_PX)).toEqual([
    { text: "5 K", leftPx: 47, widthPx: 18 },
  ]);
  expect(layoutTickLabels([], "K", 100, measure, GAP_PX)).toEqual([]);
});
