// The volume's legend: tick labels apart from each other and from the units at every canvas width, units formatted.
import { drawVolumeLegend } from "../../../../lib/volume/legend";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";
import { CHAR_PX, fakeCanvas, smallestGapPx } from "../legend/fake-canvas";

// Half-float 1.0 in every channel.
const table = new Uint16Array(TRANSFER_FUNCTION_SIZE * 4).fill(0x3c00);

function legendAt(widthPx: number) {
  const fake = fakeCanvas(widthPx, 34);
  drawVolumeLegend(fake.canvas, { table, valueRange: [0, 50], units: "m s**-1" });
  return fake.texts;
}

test("37.5 no longer runs into the units: at 220 px the ticks thin evenly, at 300 px all five fit", () => {
  expect(legendAt(220).map((drawn) => drawn.text)).toEqual(["0", "25", "50 m s⁻¹"]);
  expect(legendAt(300).map((drawn) => drawn.text)).toEqual(["0", "12.5", "25", "37.5", "50 m s⁻¹"]);
});

test("at every width from 40 to 400 px the labels stay apart and inside the canvas, the units once", () => {
  for (let widthPx = 40; widthPx <= 400; widthPx++) {
    const texts = legendAt(widthPx);
    expect(smallestGapPx(texts)).toBeGreaterThanOrEqual(CHAR_PX);
    for (const drawn of texts) {
      expect(drawn.leftPx).toBeGreaterThanOrEqual(0);
      // A label wider than the canvas (the units at 40 px) starts at its left edge.
      if (drawn.rightPx - drawn.leftPx <= widthPx) expect(drawn.rightPx).toBeLessThanOrEqual(widthPx);
    }
    expect(texts.filter((drawn) => drawn.text.includes("m s⁻¹")).map((drawn) => drawn.text)).toEqual(["50 m s⁻¹"]);
  }
});
