import { DeveloperError } from "cesium";
import { buildTransferFunction, checkStops, lookupTransferFunction } from "../../../../lib/volume/transferFunction";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";
import { VOLUME_DEFAULTS } from "../../../../lib/volume/volumeOptions";

describe("transfer function", () => {
  const table = new Uint8Array(TRANSFER_FUNCTION_SIZE * 4);

  test("the default ramp runs blue (low) to red (high), as in the paper", () => {
    buildTransferFunction(VOLUME_DEFAULTS.colorStops, VOLUME_DEFAULTS.opacityStops, table);
    expect(Array.from(table.subarray(0, 4))).toEqual([0, 0, 255, 0]);
    const last = 4 * (TRANSFER_FUNCTION_SIZE - 1);
    expect(Array.from(table.subarray(last, last + 4))).toEqual([255, 0, 0, Math.round(255 * 0.35)]);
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
