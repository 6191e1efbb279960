import { Cartesian2, Cartesian3, JulianDate, Ray } from "cesium";
import type { TyphoonField } from "../../../../lib/field/TyphoonField";
import { cartesianFromGeodetic } from "../../../../lib/volume/shellGeometry";
import { buildTransferFunction } from "../../../../lib/volume/transferFunction";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";
import { VOLUME_DEFAULTS } from "../../../../lib/volume/volumeOptions";
import { createLayout, updateLayout } from "../../../../lib/volume/volumeLayout";
import { pickVolume } from "../../../../lib/volume/volumePick";

const D = Math.PI / 180;
const heights = [110.9, 1457.3, 3012.2, 5574.4, 9164.0, 11784.0];
const layout = createLayout();
updateLayout(
  layout,
  { west: 104.5, south: 9.5, east: 130.5, north: 30.5, minimumHeightM: 110.9, maximumHeightM: 11784 },
  [26, 21, 6],
  heights,
  {},
  30,
  1,
  0,
);

/** A camera stand-in whose pick ray points straight down at (longitude, latitude). */
function cameraOver(longitudeDeg: number, latitudeDeg: number) {
  const from = cartesianFromGeodetic(longitudeDeg * D, latitudeDeg * D, 2.5e6, [0, 0, 0]);
  const to = cartesianFromGeodetic(longitudeDeg * D, latitudeDeg * D, 0, [0, 0, 0]);
  const origin = new Cartesian3(...from);
  const direction = Cartesian3.normalize(
    Cartesian3.subtract(new Cartesian3(...to), origin, new Cartesian3()),
    new Cartesian3(),
  );
  return { getPickRay: (_p: Cartesian2, result: Ray) => Ray.clone(new Ray(origin, direction), result) };
}

/** A field stand-in: speed 30 m s-1 below 5 km, 5 above; records the heights asked for. */
function fieldStandIn() {
  const asked: number[] = [];
  const field = {
    sample: (_v: string, _lon: number, _lat: number, heightM: number) => {
      asked.push(heightM);
      return heightM < 5000 ? 30 : 5;
    },
  } as unknown as TyphoonField;
  return { field, asked };
}

const settings = {
  interpolation: "hybrid" as const,
  hybridSpacing: 3,
  stepVoxels: 0.25,
  maximumSamples: 64,
  earlyTerminationAlpha: 0.98,
  valueRange: [0, 40] as const,
  table: buildTransferFunction(
    VOLUME_DEFAULTS.colorStops,
    VOLUME_DEFAULTS.opacityStops,
    new Uint16Array(TRANSFER_FUNCTION_SIZE * 4),
  ),
  // One 1° latitude cell, the default for this grid.
  opacityLengthM: 111_000,
  sampleOffset: 0.5,
};

describe("pickVolume", () => {
  test("reports where the opacity reaches the threshold, in degrees and data metres, with the value there", () => {
    const { field, asked } = fieldStandIn();
    const hit = pickVolume(
      cameraOver(117, 20) as never,
      new Cartesian2(),
      field,
      "speed",
      new JulianDate(),
      layout,
      settings,
      0.1,
    );
    expect(hit).toBeDefined();
    expect(hit!.longitude).toBeCloseTo(117, 6);
    expect(hit!.latitude).toBeCloseTo(20, 6);
    // Clear air above 5 km, dense below: the hit is just below 5 km, in data (not exaggerated) metres.
    expect(hit!.height).toBeLessThan(5000);
    expect(hit!.height).toBeGreaterThan(3000);
    expect(hit!.value).toBe(30);
    expect(Math.max(...asked)).toBeLessThanOrEqual(11784 + 1);
  });

  test("misses outside the domain and where the opacity never reaches the threshold", () => {
    const { field } = fieldStandIn();
    expect(
      pickVolume(
        cameraOver(90, 20) as never,
        new Cartesian2(),
        field,
        "speed",
        new JulianDate(),
        layout,
        settings,
        0.1,
      ),
    ).toBeUndefined();
    expect(
      pickVolume(
        cameraOver(117, 20) as never,
        new Cartesian2(),
        field,
        "speed",
        new JulianDate(),
        layout,
        settings,
        0.999,
      ),
    ).toBeUndefined();
  });
});
