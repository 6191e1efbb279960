/**
 * The bounding volume of the drawn box, which Cesium culls the volume's
 * commands with (frustum and horizon) and bins them into frusta by: a sphere
 * on the globe (3D), boxes on the map (2D, Columbus view).
 */
import { BoundingSphere, Cartesian3, Math as CesiumMath, OrientedBoundingBox, type MapProjection } from "cesium";
import { continuousMapBoxOf, mapBoxOf, type DrawnBox } from "../geometry/sceneModeBounds";
import { cartesianFromGeodetic, type ShellBox } from "./shellGeometry";

const BOUND_POINTS = 5;
const scratchPoints = Array.from({ length: BOUND_POINTS * BOUND_POINTS * 2 }, () => new Cartesian3());
const scratchXyz: [number, number, number] = [0, 0, 0];

/**
 * A sphere around a 5 × 5 grid of points on the box's top and bottom, padded for the surfaces' bulge between the
 * points, written into `result`. `key` (6 numbers) remembers the box: an unchanged box costs six comparisons.
 */
export function updateBoundingSphere(box: ShellBox, key: Float64Array, result: BoundingSphere): void {
  if (
    key[0] === box.west &&
    key[1] === box.south &&
    key[2] === box.east &&
    key[3] === box.north &&
    key[4] === box.minimumHeightM &&
    key[5] === box.maximumHeightM
  ) {
    return;
  }
  key[0] = box.west;
  key[1] = box.south;
  key[2] = box.east;
  key[3] = box.north;
  key[4] = box.minimumHeightM;
  key[5] = box.maximumHeightM;
  let n = 0;
  for (let h = 0; h < 2; h++) {
    const heightM = h === 0 ? box.minimumHeightM : box.maximumHeightM;
    for (let i = 0; i < BOUND_POINTS; i++) {
      for (let j = 0; j < BOUND_POINTS; j++) {
        const longitude = box.west + ((box.east - box.west) * i) / (BOUND_POINTS - 1);
        const latitude = box.south + ((box.north - box.south) * j) / (BOUND_POINTS - 1);
        cartesianFromGeodetic(longitude, latitude, heightM, scratchXyz);
        Cartesian3.fromElements(scratchXyz[0], scratchXyz[1], scratchXyz[2], scratchPoints[n++]);
      }
    }
  }
  BoundingSphere.fromPoints(scratchPoints, result);
  // The surfaces bulge between the grid points (about 9 km over 6° of arc): pad for it.
  result.radius *= 1.02;
}

/**
 * The drawn box on the map: `drawn`, its longitudes continuous (the ray march's box, past the map's edge across the
 * antimeridian), and the box the commands are culled and binned by (within the map, its full width when the drawn
 * box crosses the edge). Recomputed only when the box or the projection changes.
 */
export class MapBounds {
  readonly drawn = new OrientedBoundingBox();
  readonly culled = new OrientedBoundingBox();
  private readonly key = new Float64Array(6).fill(NaN);
  private projection: MapProjection | undefined;
  private readonly degrees: { -readonly [K in keyof DrawnBox]: number } = {
    west: 0,
    east: 0,
    south: 0,
    north: 0,
    minimumHeightM: 0,
    maximumHeightM: 0,
  };

  /** The culling box of `box` (radians and drawn metres) on `projection`'s map. */
  update(box: ShellBox, projection: MapProjection): OrientedBoundingBox {
    const k = this.key;
    const same =
      k[0] === box.west &&
      k[1] === box.south &&
      k[2] === box.east &&
      k[3] === box.north &&
      k[4] === box.minimumHeightM &&
      k[5] === box.maximumHeightM;
    if (same && projection === this.projection) return this.culled;
    k.set([box.west, box.south, box.east, box.north, box.minimumHeightM, box.maximumHeightM]);
    this.projection = projection;
    const d = this.degrees;
    d.west = CesiumMath.toDegrees(box.west);
    d.east = CesiumMath.toDegrees(box.east);
    d.south = CesiumMath.toDegrees(box.south);
    d.north = CesiumMath.toDegrees(box.north);
    d.minimumHeightM = box.minimumHeightM;
    d.maximumHeightM = box.maximumHeightM;
    continuousMapBoxOf(d, projection, this.drawn);
    return mapBoxOf(d, projection, this.culled);
  }
}
