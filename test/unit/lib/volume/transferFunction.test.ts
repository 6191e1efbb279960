import { DeveloperError } from "cesium";
import { fromHalfBits } from "../../../../lib/data/halfFloat";
import { buildTransferFunction, checkStops, lookupTransferFunction } from "../../../../lib/volume/transferFunction";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";
import { VOLUME_DEFAULTS } from "../../../../lib/volume/volumeOptions";

describe("transfer function", () => {
  const table = new Uint16Array(TRANSFER_FUNCTION_SIZE * 4);
  const texel = (i: number) => Array.from(table.subarray(4 * i, 4 * i + 4), fromHalfBits);

  test("the default ramp runs blue (low) to red (high), as in the paper", () => {
    buildTransferFunction(VOLUME_DEFAULTS.colorStops, VOLUME_DEFAULTS.opacityStops, table);
    expect(texel(0)).toEqual([0, 0, 1, 0]);
    const [r, g, b, a] = texel(TRANSFER_FUNCTION_SIZE - 1);
    expect([r, g, b]).toEqual([1, 0, 0]);
    expect(a).toBeCloseTo(0.35, 3);
  });

  test("opacities far below 1/255 survive: half floats keep 11 significant bits down to 6.1e-5, 6e-8 steps below", () => {
    for (const opacity of [0.002, 1e-4]) {
      buildTransferFunction([{ position: 0, color: "white" }], [{ position: 0, opacity }], table);
      expect(Math.abs(texel(0)[3] - opacity) / opacity).toBeLessThan(1 / 2048);
    }
    buildTransferFunction([{ position: 0, color: "white" }], [{ position: 0, opacity: 1e-6 }], table);
    expect(Math.abs(texel(0)[3] - 1e-6)).toBeLessThan(3e-8);
  });

  test("stops interpolate linearly; CSS colours are accepted; lookup matches the GPU's linear filter", () => {
    buildTransferFunction(
      [
        { position: 0, color: "black" },
        { position: 1, color: "#ffffff" },
      ],
      [
        { position: 0.5, opacity: 0 },
        { position: 1, opacity: 1 },
      ],
      table,
    );
    const rgba = new Float64Array(4);
    lookupTransferFunction(table, 0.5, rgba);
    expect(rgba[0]).toBeCloseTo(0.5, 2);
    expect(rgba[3]).toBeCloseTo(0, 2);
    lookupTransferFunction(table, 0.75, rgba);
    expect(rgba[3]).toBeCloseTo(0.5, 2);
    // Beyond the range: clamped to the ends.
    lookupTransferFunction(table, 2, rgba);
    expect(rgba[3]).toBe(1);
  });

  test("bad stops are DeveloperErrors that name the stop", () => {
    expect(() => checkStops([], "colorStops", "color")).toThrow(DeveloperError);
    expect(() =>
      checkStops(
        [
          { position: 0.5, color: "red" },
          { position: 0.2, color: "red" },
        ],
        "colorStops",
        "color",
      ),
    ).toThrow(/colorStops\[1\]\.position/);
    expect(() => checkStops([{ position: 0, color: "not-a-colour" }], "colorStops", "color")).toThrow(
      /colorStops\[0\]\.color/,
    );
    expect(() => checkStops([{ position: 0, opacity: 2 }], "opacityStops", "opacity")).toThrow(
      /opacityStops\[0\]\.opacity/,
    );
  });
});
