// The speed ramp texture: stops sampled linearly between, clamped outside, CSS colours parsed.
import { RAMP_TEXELS, rampToRgba } from "../../../../lib/particles/colorRamp";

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
