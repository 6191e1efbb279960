/**
 * The bounding sphere of the drawn box, which Cesium culls the volume's
 * commands with (frustum and horizon) and bins them into frusta by.
 */
import { BoundingSphere, Cartesian3 } from "cesium";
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
