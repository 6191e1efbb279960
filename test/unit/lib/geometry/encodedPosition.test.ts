// The two float32 halves of a position drawn relative to the eye: split as Cesium splits the camera's, so that the
// GPU's differences of halves are exact.
import * as Cesium from "cesium";
import { Cartesian3 } from "cesium";
import { encodePosition } from "../../../../lib/geometry/encodedPosition";

// Cesium's own split, where this Cesium still exports it (the reference; @cesium/engine 26.6 no longer does).
const CesiumEncoded = (Cesium as unknown as Record<string, unknown>).EncodedCartesian3 as
  { fromCartesian(c: Cartesian3): { high: Cartesian3; low: Cartesian3 } } | undefined;

test("the halves are Cesium's: high a multiple of 65,536 m exact in float32, high + low the position", () => {
  const positions = [
    new Cartesian3(-2707902.262549628, 5298159.886707266, 2113159.911250337),
    new Cartesian3(6378137, 0, -6356752.314245179),
    new Cartesian3(-65536, 65535.999, 0.25),
    new Cartesian3(0, 1e7 + 0.5, -1e7 - 0.5),
  ];
  const high = new Cartesian3();
  const low = new Cartesian3();
  for (const position of positions) {
    encodePosition(position, high, low);
    for (const axis of ["x", "y", "z"] as const) {
      expect(Math.abs(high[axis] % 65536)).toBe(0);
      expect(Math.fround(high[axis])).toBe(high[axis]);
      expect(Math.abs(low[axis])).toBeLessThan(65536);
      expect(high[axis] + low[axis]).toBe(position[axis]);
    }
    if (CesiumEncoded !== undefined) {
      const reference = CesiumEncoded.fromCartesian(position);
      expect([high.x, high.y, high.z]).toEqual([reference.high.x, reference.high.y, reference.high.z]);
      expect([low.x, low.y, low.z]).toEqual([reference.low.x, reference.low.y, reference.low.z]);
    }
  }
  // The reference is there in the Cesium this repository pins.
  expect(CesiumEncoded).toBeDefined();
});
