/**
 * pick(): the CPU reference ray caster along the pick ray, with values from the
 * field's CPU tiles, reporting where the accumulated opacity first reaches the
 * pick threshold.
 */
import { Math as CesiumMath, type Camera, type Cartesian2, type JulianDate, Ray as CesiumRay } from "cesium";
import type { TyphoonField } from "../field/TyphoonField";
import { GLOBE_GEOMETRY, marchRay, type MarchSettings, type RayGeometry, type ValueSource } from "./cpuRayCaster";
import type { Geodetic, Ray } from "./shellGeometry";
import type { VolumeLayout } from "./volumeLayout";

/** What {@link TyphoonVolumePrimitive.pick} returns: degrees, data metres (before exaggeration), the variable's units. */
export interface VolumePickResult {
  longitude: number;
  latitude: number;
  height: number;
  value: number;
}

const scratchCesiumRay = new CesiumRay();
const scratchRay: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
const scratchRgba = new Float64Array(4);
const scratchGeodetic: Geodetic = { longitude: 0, latitude: 0, heightM: 0 };

/**
 * Marches the ray under `windowPosition` (CSS pixels from the top left; in the scene mode's world coordinates, so
 * `geometry` is the globe's in 3D and the map's in 2D and Columbus view) and returns the point where the accumulated
 * opacity reaches `pickOpacity`, or undefined (a miss, or tiles not on the CPU yet: see TyphoonField.prepareSample).
 */
export function pickVolume(
  camera: Camera,
  windowPosition: Cartesian2,
  field: TyphoonField,
  variable: string,
  time: JulianDate,
  layout: VolumeLayout,
  settings: MarchSettings,
  pickOpacity: number,
  geometry: RayGeometry = GLOBE_GEOMETRY,
): VolumePickResult | undefined {
  const cesiumRay = camera.getPickRay(windowPosition, scratchCesiumRay);
  if (cesiumRay === undefined) return undefined;
  scratchRay.origin[0] = cesiumRay.origin.x;
  scratchRay.origin[1] = cesiumRay.origin.y;
  scratchRay.origin[2] = cesiumRay.origin.z;
  scratchRay.direction[0] = cesiumRay.direction.x;
  scratchRay.direction[1] = cesiumRay.direction.y;
  scratchRay.direction[2] = cesiumRay.direction.z;
  const source: ValueSource = {
    value: (longitude, latitude, drawnHeightM) =>
      field.sample(
        variable,
        CesiumMath.toDegrees(longitude),
        CesiumMath.toDegrees(latitude),
        (drawnHeightM - layout.heightOffsetM) / layout.heightScale,
        time,
      ) ?? NaN,
  };
  let hitT = -1;
  let hitValue = NaN;
  marchRay(
    scratchRay,
    layout,
    source,
    settings,
    scratchRgba,
    (t, value, alpha) => {
      if (alpha < pickOpacity) return true;
      hitT = t;
      hitValue = value;
      return false;
    },
    geometry,
  );
  if (hitT < 0) return undefined;
  const [ox, oy, oz] = scratchRay.origin;
  const [dx, dy, dz] = scratchRay.direction;
  const g = geometry.geodetic(ox + hitT * dx, oy + hitT * dy, oz + hitT * dz, scratchGeodetic);
  return {
    longitude: CesiumMath.toDegrees(g.longitude),
    latitude: CesiumMath.toDegrees(g.latitude),
    height: (g.heightM - layout.heightOffsetM) / layout.heightScale,
    value: hitValue,
  };
}
