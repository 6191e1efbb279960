/**
 * The CPU twin's geometry on the 2D / Columbus view map (float64 twin of the map path of
 * glsl/volume/raymarch.frag.glsl): the drawn box is an axis-aligned box of map coordinates (height, easting,
 * northing), cut to the map, its part past the map's edge drawn a map's width over; a point's longitude and latitude
 * come from the projection's inverse; the ground is the plane of the lowest drawn height.
 */
import { Math as CesiumMath, OrientedBoundingBox, WebMercatorProjection, type MapProjection } from "cesium";
import { continuousMapBoxOf } from "../geometry/sceneModeBounds";
import type { RayGeometry } from "./cpuRayCaster";
import type { Geodetic, Ray } from "./shellGeometry";
import type { VolumeLayout } from "./volumeLayout";

/** The ray's stretch (t ≥ 0) inside the box from `min` to `max` (slabs), into `out`; false on a miss. */
function boxInterval(ray: Ray, min: number[], max: number[], out: [number, number]): boolean {
  let enter = 0;
  let exit = Infinity;
  for (let axis = 0; axis < 3; axis++) {
    const o = ray.origin[axis];
    const d = ray.direction[axis];
    if (d === 0) {
      if (o < min[axis] || o > max[axis]) return false;
      continue;
    }
    const t0 = (min[axis] - o) / d;
    const t1 = (max[axis] - o) / d;
    enter = Math.max(enter, Math.min(t0, t1));
    exit = Math.min(exit, Math.max(t0, t1));
  }
  out[0] = enter;
  out[1] = exit;
  return exit > enter;
}

/**
 * The map geometry of `layout`'s drawn box on `projection`'s map, for {@link marchRay} and
 * {@link renderReferenceImage} with rays in map coordinates (`camera.getPickRay` in 2D and Columbus view).
 */
export function mapRayGeometry(projection: MapProjection, layout: VolumeLayout): RayGeometry {
  const { box } = layout;
  const mapBox = continuousMapBoxOf(
    {
      west: CesiumMath.toDegrees(box.west),
      east: CesiumMath.toDegrees(box.east),
      south: CesiumMath.toDegrees(box.south),
      north: CesiumMath.toDegrees(box.north),
      minimumHeightM: box.minimumHeightM,
      maximumHeightM: box.maximumHeightM,
    },
    projection,
    new OrientedBoundingBox(),
  );
  const half = [mapBox.halfAxes[0], mapBox.halfAxes[4], mapBox.halfAxes[8]].map(Math.abs);
  const center = [mapBox.center.x, mapBox.center.y, mapBox.center.z];
  const a = projection.ellipsoid.maximumRadius;
  const mercator = projection instanceof WebMercatorProjection;
  const halfWidth = Math.PI * a;
  const stretch: [number, number] = [0, 0];
  return {
    interval(ray: Ray, _box, out: [number, number]): boolean {
      let hit = false;
      out[0] = Infinity;
      for (let copy = -1; copy <= 1; copy++) {
        const shift = 2 * halfWidth * copy;
        const min = [center[0] - half[0], Math.max(center[1] - half[1] + shift, -halfWidth), center[2] - half[2]];
        const max = [center[0] + half[0], Math.min(center[1] + half[1] + shift, halfWidth), center[2] + half[2]];
        if (max[1] > min[1] && boxInterval(ray, min, max, stretch) && stretch[0] < out[0]) {
          out[0] = stretch[0];
          out[1] = stretch[1];
          hit = true;
        }
      }
      return hit;
    },
    geodetic(x: number, y: number, z: number, out: Geodetic): Geodetic {
      out.longitude = y / a;
      out.latitude = mercator ? 2 * Math.atan(Math.exp(z / a)) - Math.PI / 2 : z / a;
      out.heightM = x;
      return out;
    },
    groundDistance(ray: Ray): number {
      const t = ray.direction[0] < 0 ? (layout.heightOffsetM - ray.origin[0]) / ray.direction[0] : -1;
      return t > 0 ? t : Infinity;
    },
    // A map metre east is cos φ metres on the ground in both projections; north, cos φ on Web Mercator and 1 on the
    // geographic projection; heights are drawn metres.
    metresPerUnit(ray: Ray, t: number): number {
      const z = ray.origin[2] + t * ray.direction[2];
      const cosLatitude = Math.cos(mercator ? 2 * Math.atan(Math.exp(z / a)) - Math.PI / 2 : z / a);
      const [up, east, north] = ray.direction;
      return Math.hypot(up, east * cosLatitude, north * (mercator ? cosLatitude : 1));
    },
  };
}
