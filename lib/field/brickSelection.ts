/**
 * Which bricks a view wants, each by its own screen-space error (as 3D Tiles refines tiles): a brick of level l is
 * fine enough when its cell size in metres, seen from the camera's distance to the brick's nearest point, covers at
 * most `maximumScreenSpaceError` pixels; else its children at level l + 1 are tried. Near bricks are fine, far ones
 * coarse. Bricks outside the view's rectangle are left out. Every wanted brick's ancestors are needed too, so that a
 * brick still loading is drawn from its parent (lib/field/BrickPyramid.ts).
 */
import { Cartesian3, Cartographic, Ellipsoid, Math as CesiumMath } from "cesium";
import { METRES_PER_DEGREE, tilesInRectangleInto } from "../data/lod";
import { BRICK_COLUMNS, type BrickGrid } from "./brickLayout";

/** What a brick's screen-space error needs of the view. */
export interface BrickView {
  /**
   * The camera, ECEF metres; with it, each brick's error is taken at its own distance (perspective views on the
   * globe). Without it every brick has the same metres per pixel, `metresPerPixel` (2D, Columbus view).
   */
  readonly cameraPosition?: Cartesian3;
  /** Metres per pixel per metre of distance: 2 tan(fovy / 2) / drawing-buffer height. */
  readonly pixelsAngle: number;
  /** Metres per pixel where there is no camera position. */
  readonly metresPerPixel: number;
  /** [west, south, east, north] degrees of what the view sees (east below west across the antimeridian); absent: everything. */
  readonly rectangle?: Float64Array;
  /** Lowest and highest data heights, metres. */
  readonly heightRangeM: readonly [number, number];
}

/** Wanted (1) and needed-as-ancestor (2) marks, one array per level over its brick grid. */
export type BrickMarks = Uint8Array[];

/** Mark of a brick the view draws at its own level. */
export const WANTED = 1;
/** Mark of a brick kept as the fallback of a finer wanted brick. */
export const ANCESTOR = 2;

/** The marks arrays for `grids`, all zero. */
export function createBrickMarks(grids: readonly BrickGrid[]): BrickMarks {
  return grids.map((grid) => new Uint8Array(grid.tilesX * grid.tilesY));
}

const scratchPoint = new Cartesian3();

/** Longitude `lon` brought within 180° of `reference`. */
function unwrap(lon: number, reference: number): number {
  return reference + ((((lon - reference + 180) % 360) + 360) % 360) - 180;
}

/**
 * The screen-space error of brick (bx, by) of level `grid`, pixels: its cell size in metres (the longitude step at the
 * latitude nearest the equator it spans, or the latitude step, whichever is larger) over the metres per pixel at its
 * nearest point. Performance: no allocation.
 */
export function brickScreenSpaceError(grid: BrickGrid, bx: number, by: number, view: BrickView): number {
  const lonAxis = grid.longitude;
  const latAxis = grid.latitude;
  const west = lonAxis.start - lonAxis.step / 2 + bx * BRICK_COLUMNS * lonAxis.step;
  const east = Math.min(west + BRICK_COLUMNS * lonAxis.step, lonAxis.start + (lonAxis.count - 0.5) * lonAxis.step);
  const south = latAxis.start - latAxis.step / 2 + by * BRICK_COLUMNS * latAxis.step;
  const north = Math.min(south + BRICK_COLUMNS * latAxis.step, latAxis.start + (latAxis.count - 0.5) * latAxis.step);
  const equatorward = south > 0 ? south : north < 0 ? north : 0;
  const cosine = Math.cos((Math.min(90, Math.abs(equatorward)) * Math.PI) / 180);
  const cellM = Math.max(lonAxis.step * cosine, latAxis.step) * METRES_PER_DEGREE;
  const camera = view.cameraPosition;
  if (camera === undefined) return cellM / view.metresPerPixel;
  // The brick's point nearest the camera, in longitude, latitude and height taken one by one.
  const cartographic = cameraCartographic(camera);
  const centre = (west + east) / 2;
  const lon = Math.min(Math.max(unwrap(cartographic[0], centre), west), east);
  const lat = Math.min(Math.max(cartographic[1], south), north);
  const height = Math.min(Math.max(cartographic[2], view.heightRangeM[0]), view.heightRangeM[1]);
  const point = Cartesian3.fromDegrees(lon, lat, height, undefined, scratchPoint);
  const distanceM = Math.max(1, Cartesian3.distance(point, camera));
  return cellM / (distanceM * view.pixelsAngle);
}

// The camera's longitude, latitude (degrees) and height, found once per camera position.
const memo = { x: Number.NaN, y: Number.NaN, z: Number.NaN, result: new Float64Array(3) };
const scratchCartographic = new Cartographic();

function cameraCartographic(camera: Cartesian3): Float64Array {
  if (camera.x !== memo.x || camera.y !== memo.y || camera.z !== memo.z) {
    memo.x = camera.x;
    memo.y = camera.y;
    memo.z = camera.z;
    const c = Cartographic.fromCartesian(camera, Ellipsoid.WGS84, scratchCartographic);
    memo.result[0] = c === undefined ? 0 : CesiumMath.toDegrees(c.longitude);
    memo.result[1] = c === undefined ? 0 : CesiumMath.toDegrees(c.latitude);
    memo.result[2] = c === undefined ? 0 : c.height;
  }
  return memo.result;
}

/**
 * Marks into `marks` (cleared first) the bricks `view` wants at `maximumScreenSpaceError` and their ancestors.
 *
 * @returns The number of bricks marked (wanted and ancestors), and the finest level wanted (-1 when none is).
 * Performance: O(bricks marked + bricks in view at each level), no allocation.
 */
export function selectBricks(
  grids: readonly BrickGrid[],
  view: BrickView,
  maximumScreenSpaceError: number,
  marks: BrickMarks,
  inView: BrickMarks,
): { count: number; finestLevel: number } {
  for (let level = 0; level < grids.length; level++) {
    marks[level].fill(0);
    const grid = grids[level];
    const rectangle = view.rectangle;
    const seen =
      rectangle === undefined
        ? 0
        : tilesInRectangleInto(
            grid,
            BRICK_COLUMNS,
            rectangle[0],
            rectangle[1],
            rectangle[2],
            rectangle[3],
            inView[level],
          );
    if (seen === 0) inView[level].fill(1);
  }
  result.count = 0;
  result.finestLevel = -1;
  const top = grids[0];
  for (let by = 0; by < top.tilesY; by++) {
    for (let bx = 0; bx < top.tilesX; bx++) {
      if (inView[0][by * top.tilesX + bx] === 1) visit(grids, view, maximumScreenSpaceError, marks, inView, 0, bx, by);
    }
  }
  return result;
}

const result = { count: 0, finestLevel: -1 };

/** Marks brick (bx, by) of `level` wanted, or ancestor with its children in view visited. */
function visit(
  grids: readonly BrickGrid[],
  view: BrickView,
  maximumScreenSpaceError: number,
  marks: BrickMarks,
  inView: BrickMarks,
  level: number,
  bx: number,
  by: number,
): void {
  const grid = grids[level];
  const index = by * grid.tilesX + bx;
  const finer = level + 1 < grids.length ? grids[level + 1] : undefined;
  if (finer === undefined || brickScreenSpaceError(grid, bx, by, view) <= maximumScreenSpaceError) {
    marks[level][index] = WANTED;
    result.count++;
    result.finestLevel = Math.max(result.finestLevel, level);
    return;
  }
  let childInView = false;
  for (let cy = 2 * by; cy <= 2 * by + 1 && cy < finer.tilesY; cy++) {
    for (let cx = 2 * bx; cx <= 2 * bx + 1 && cx < finer.tilesX; cx++) {
      if (inView[level + 1][cy * finer.tilesX + cx] === 0) continue;
      childInView = true;
      visit(grids, view, maximumScreenSpaceError, marks, inView, level + 1, cx, cy);
    }
  }
  // A brick whose children are all outside the view (the rectangle's edge cut between them) is drawn itself.
  marks[level][index] = childInView ? ANCESTOR : WANTED;
  result.count++;
  if (!childInView) result.finestLevel = Math.max(result.finestLevel, level);
}

/**
 * Marks into `marks` (cleared first) every brick of `level` in view as wanted and their ancestors: one level for the
 * whole view (a view without a camera). Returns the number marked. Performance: O(bricks), no allocation.
 */
export function selectLevelBricks(
  grids: readonly BrickGrid[],
  level: number,
  rectangle: Float64Array | undefined,
  marks: BrickMarks,
): number {
  let count = 0;
  for (let l = 0; l < grids.length; l++) marks[l].fill(0);
  const grid = grids[level];
  const seen =
    rectangle === undefined
      ? 0
      : tilesInRectangleInto(grid, BRICK_COLUMNS, rectangle[0], rectangle[1], rectangle[2], rectangle[3], marks[level]);
  if (seen === 0) marks[level].fill(WANTED);
  for (let b = 0; b < marks[level].length; b++) {
    if (marks[level][b] === 0) continue;
    count++;
    let bx = b % grid.tilesX;
    let by = (b - bx) / grid.tilesX;
    for (let l = level - 1; l >= 0; l--) {
      bx >>= 1;
      by >>= 1;
      const a = by * grids[l].tilesX + bx;
      if (marks[l][a] !== 0) break; // its ancestors are marked already
      marks[l][a] = ANCESTOR;
      count++;
    }
  }
  return count;
}
