// The speed ramp texture: stops sampled linearly between, clamped outside, CSS colours parsed; and its legend.
import { createSpeedLegend, RAMP_TEXELS, rampToRgba } from "../../../../lib/particles/colorRamp";
import { PARTICLE_DEFAULTS } from "../../../../lib/particles/particleOptions";
import { CHAR_PX, fakeCanvas, smallestGapPx } from "../legend/fake-canvas";

test("two stops give a linear ramp from the first colour to the last over their speed range", () => {
  const rgba = new Uint8Array(RAMP_TEXELS * 4);
  const range = rampToRgba(
    [
      { speedMps: 0, color: "#000000" },
      { speedMps: 50, color: "#ff0080" },
    ],
    rgba,
  );
  expect(range).toEqual({ minimumMps: 0, maximumMps: 50 });
  expect(Array.from(rgba.subarray(0, 4))).toEqual([0, 0, 0, 255]);
  expect(Array.from(rgba.subarray(4 * (RAMP_TEXELS - 1)))).toEqual([255, 0, 128, 255]);
  const middle = 4 * 128;
  expect(rgba[middle]).toBeCloseTo((255 * 128) / 255, -1);
});

test("three uneven stops put the middle colour at its speed", () => {
  const rgba = new Uint8Array(RAMP_TEXELS * 4);
  rampToRgba(
    [
      { speedMps: 0, color: "red" },
      { speedMps: 10, color: "lime" },
      { speedMps: 100, color: "blue" },
    ],
    rgba,
  );
  // 10 m/s of 0–100 is texel 25.5: pure green there, red falling before it.
  const at = (speed: number) => 4 * Math.round((speed / 100) * (RAMP_TEXELS - 1));
  expect(rgba[at(10) + 1]).toBeGreaterThan(245);
  expect(rgba[at(5)]).toBeGreaterThan(100);
  expect(rgba[at(5)]).toBeLessThan(155);
  expect(rgba[at(100) + 2]).toBe(255);
});

test("a colour that is not CSS is refused naming the stop", () => {
  expect(() => rampToRgba([{ speedMps: 0, color: "not-a-colour" }], new Uint8Array(RAMP_TEXELS * 4))).toThrow(
    /colorRamp\[0\]\.color must be a CSS colour, got "not-a-colour"/,
  );
});

describe("createSpeedLegend", () => {
  const legendAt = (widthPx: number, units?: string) => {
    const fake = fakeCanvas();
    createSpeedLegend(PARTICLE_DEFAULTS.colorRamp, { widthPx, heightPx: 30, units, document: fake.document });
    return fake.texts;
  };

  test("the units are formatted for people, once, after the last number; 45 no longer runs into them", () => {
    const texts = legendAt(220, "m s**-1");
    expect(texts.map((drawn) => drawn.text)).toEqual(["0", "10", "20", "30", "60 m s⁻¹"]);
    expect(legendAt(220).at(-1)?.text).toBe("60 m s⁻¹");
  });

  test("at every width from 40 to 400 px the labels stay apart and inside the canvas", () => {
    for (let widthPx = 40; widthPx <= 400; widthPx++) {
      const texts = legendAt(widthPx, "m s**-1");
      expect(smallestGapPx(texts)).toBeGreaterThanOrEqual(CHAR_PX);
      for (const drawn of texts) {
        expect(drawn.leftPx).toBeGreaterThanOrEqual(0);
        // A label wider than the canvas (the units at 40 px) starts at its left edge.
        if (drawn.rightPx - drawn.leftPx <= widthPx) expect(drawn.rightPx).toBeLessThanOrEqual(widthPx);
      }
      expect(texts.filter((drawn) => drawn.text.includes("m s⁻¹"))).toHaveLength(1);
      expect(texts.at(-1)?.text).toBe("60 m s⁻¹");
    }
  });
});
