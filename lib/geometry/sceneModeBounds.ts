/**
 * Bounding volumes in the world coordinates of the scene's mode: Cesium bins and culls a command by a volume in the
 * coordinates it draws in, which are the globe's (ECEF) in 3D and the map's (height, easting, northing of
 * `frameState.mapProjection`) in 2D and Columbus view; during a morph a point moves between the two, so the sphere
 * holds both, as Cesium's own primitives do. On the map the volume is an axis-aligned box: a sphere around a
 * region a thousand kilometres wide is as deep as it is wide, and 2D splits its depth range into a frustum per
 * 1,750 km (Scene.nearToFarDistance2D), so a sphere made 2D draw the particles in three frustums, three times over.
 */
import {
  BoundingSphere,
  Cartesian3,
  Matrix3,
  OrientedBoundingBox,
  Cartographic,
  Math as CesiumMath,
  SceneMode,
  WebMercatorProjection,
  type MapProjection,
} from "cesium";

/** A longitude/latitude/height box, degrees and drawn metres. */
export interface DrawnBox {
  readonly west: number;
  readonly east: number;
  readonly south: number;
  readonly north: number;
  readonly minimumHeightM: number;
  readonly maximumHeightM: number;
}

const scratchCartographic = new Cartographic();

/**
 * The axis-aligned box around `box` on the map of `projection`, written into `result`. Longitudes are wrapped into
 * [-180, 180) as the shaders draw them; a box across the antimeridian lies on both edges of the map, so its box
 * spans the map's width. (Cesium's BoundingSphere.projectTo2D misses such a box: its sphere stays around the map's
 * middle.) Performance: allocates a few points; call it when the box or projection changes.
 */
export function mapBoxOf(box: DrawnBox, projection: MapProjection, result: OrientedBoundingBox): OrientedBoundingBox {
  const west = CesiumMath.negativePiToPi(CesiumMath.toRadians(box.west));
  const east = CesiumMath.negativePiToPi(CesiumMath.toRadians(box.east));
  const crosses = box.east - box.west >= 360 || east < west;
  return mapBoxBetween(crosses ? -Math.PI : west, crosses ? Math.PI : east, box, projection, result);
}

/**
 * The axis-aligned box around `box` on the map, its longitudes kept continuous: the west edge wrapped into
 * [-180, 180), the east edge that plus the box's span, so a box across the antimeridian runs on past the map's
 * edge (the volume's ray march unwraps it so). Written into `result`.
 */
export function continuousMapBoxOf(
  box: DrawnBox,
  projection: MapProjection,
  result: OrientedBoundingBox,
): OrientedBoundingBox {
  const west = CesiumMath.negativePiToPi(CesiumMath.toRadians(box.west));
  const span = CesiumMath.toRadians(Math.min(360, box.east - box.west));
  return mapBoxBetween(west, west + span, box, projection, result);
}

function mapBoxBetween(
  west: number,
  east: number,
  box: DrawnBox,
  projection: MapProjection,
  result: OrientedBoundingBox,
): OrientedBoundingBox {
  const longitudes = [west, east];
  const limit = projection instanceof WebMercatorProjection ? WebMercatorProjection.MaximumLatitude : Math.PI / 2;
  const latitudes = [box.south, box.north].map((lat) => CesiumMath.clamp(CesiumMath.toRadians(lat), -limit, limit));
  const minimum = new Cartesian3(box.minimumHeightM, Infinity, Infinity);
  const maximum = new Cartesian3(box.maximumHeightM, -Infinity, -Infinity);
  for (const longitude of longitudes) {
    for (const latitude of latitudes) {
      const projected = projection.project(Cartographic.fromRadians(longitude, latitude, 0, scratchCartographic));
      minimum.y = Math.min(minimum.y, projected.x);
      maximum.y = Math.max(maximum.y, projected.x);
      minimum.z = Math.min(minimum.z, projected.y);
      maximum.z = Math.max(maximum.z, projected.y);
    }
  }
  return axisAlignedBox(minimum, maximum, result);
}

/** The OrientedBoundingBox with axes along x, y and z from `minimum` to `maximum`, written into `result`. */
function axisAlignedBox(minimum: Cartesian3, maximum: Cartesian3, result: OrientedBoundingBox): OrientedBoundingBox {
  Cartesian3.midpoint(minimum, maximum, result.center);
  const half = Cartesian3.multiplyByScalar(Cartesian3.subtract(maximum, minimum, scratchHalf), 0.5, scratchHalf);
  Matrix3.fromScale(half, result.halfAxes);
  return result;
}

const scratchHalf = new Cartesian3();
const scratchHalfA = new Cartesian3();
const scratchHalfB = new Cartesian3();
const scratchCorner = new Cartesian3();
const scratchMinimum = new Cartesian3();
const scratchMaximum = new Cartesian3();

/** The axis-aligned box holding the axis-aligned boxes `a` and `b`, written into `result` (which may be either). No allocation. */
export function unionOfAxisAlignedBoxes(
  a: OrientedBoundingBox,
  b: OrientedBoundingBox,
  result: OrientedBoundingBox,
): OrientedBoundingBox {
  const halfA = Matrix3.getScale(a.halfAxes, scratchHalfA);
  const halfB = Matrix3.getScale(b.halfAxes, scratchHalfB);
  Cartesian3.subtract(a.center, halfA, scratchMinimum);
  Cartesian3.minimumByComponent(scratchMinimum, Cartesian3.subtract(b.center, halfB, scratchCorner), scratchMinimum);
  Cartesian3.add(a.center, halfA, scratchMaximum);
  Cartesian3.maximumByComponent(scratchMaximum, Cartesian3.add(b.center, halfB, scratchCorner), scratchMaximum);
  return axisAlignedBox(scratchMinimum, scratchMaximum, result);
}

/** A command's bounding volume: a sphere on the globe (3D, morphs), an axis-aligned box on the map. */
export type ModeBoundingVolume = BoundingSphere | OrientedBoundingBox;

/**
 * The bounding volume of `mode`: the globe's sphere in 3D, the map's box in 2D and Columbus view, and during a
 * morph the sphere holding both (`morph`, written here).
 */
export function boundingVolumeInSceneMode(
  globe: BoundingSphere,
  map: OrientedBoundingBox,
  mode: SceneMode,
  morph: BoundingSphere,
): ModeBoundingVolume {
  if (mode === SceneMode.SCENE3D) return globe;
  if (mode === SceneMode.MORPHING) {
    return BoundingSphere.union(globe, BoundingSphere.fromOrientedBoundingBox(map, scratchSphere), morph);
  }
  return map;
}

const scratchSphere = new BoundingSphere();

/**
 * The map projection as the particle shaders take it, (1 for Web Mercator else 0, the semi-major axis in metres),
 * written into `result` and returned.
 */
export function mapProjectionUniform<T extends { x: number; y: number }>(projection: MapProjection, result: T): T {
  result.x = projection instanceof WebMercatorProjection ? 1 : 0;
  result.y = projection.ellipsoid.maximumRadius;
  return result;
}
