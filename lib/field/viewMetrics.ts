import {
  Cartesian2,
  Cartesian3,
  Cartographic,
  Ellipsoid,
  Math as CesiumMath,
  Rectangle,
  SceneMode,
  type Camera,
} from "cesium";

/** The view, as far as level and tile selection need it. */
export interface FieldView {
  readonly camera?: Camera;
  /** The scene mode (default 3D): the view rectangle of 2D and Columbus view is found on the map, not the globe. */
  readonly mode?: SceneMode;
  /** Device pixels per CSS pixel (default 1): the camera's picking takes CSS pixels. */
  readonly pixelRatio?: number;
  /** Cesium's frame number: the view rectangle is found once per frame, however many variables ask for it. */
  readonly frameNumber?: number;
  readonly context: { readonly drawingBufferHeight: number; readonly drawingBufferWidth: number };
}

/**
 * Ground size of one pixel at the top of the volume, metres: the camera's
 * distance to that height times the pixel's angular size; in 2D, the orthographic frustum's width over the
 * canvas's. Undefined without a camera, and wherever the camera gives no finite positive size (a morphing camera
 * can give NaN): the level choice then falls back to the
 * finest level that fits the budget instead of throwing out of a primitive's update().
 *
 * Performance: no allocation.
 */
export function metresPerPixelOf(view: FieldView, topHeightM: number): number | undefined {
  const camera = view.camera;
  if (camera === undefined) return undefined;
  const frustum = camera.frustum as { fovy?: number; width?: number; left?: number; right?: number };
  let metresPerPixel: number | undefined;
  if (frustum.fovy !== undefined) {
    const distanceM = Math.max(1, Math.abs(camera.positionCartographic.height - topHeightM));
    metresPerPixel = (2 * distanceM * Math.tan(frustum.fovy / 2)) / Math.max(1, view.context.drawingBufferHeight);
  } else {
    // Orthographic: OrthographicFrustum (width) or 2D's OrthographicOffCenterFrustum (left, right), map metres.
    const width = frustum.width ?? (frustum.right ?? Number.NaN) - (frustum.left ?? Number.NaN);
    metresPerPixel = width / Math.max(1, view.context.drawingBufferWidth);
  }
  return metresPerPixel !== undefined && Number.isFinite(metresPerPixel) && metresPerPixel > 0
    ? metresPerPixel
    : undefined;
}

const scratchRectangle = new Rectangle();
const scratchWindow = new Cartesian2();
const scratchHit = new Cartesian3();
const scratchCartographic = new Cartographic();

/** Picks per side of the canvas in 2D and Columbus view (a 5 × 5 grid of window points). */
const MAP_PICKS_PER_SIDE = 5;

/**
 * The part of the globe the camera sees, degrees, written into `result` as [west, south, east, north] (east below
 * west across the antimeridian); false when it is unknown (no camera, or the sky fills the view's corners too
 * little to say). In 3D, Cesium's `computeViewRectangle`; in 2D and Columbus view, which it does not handle (its
 * test is against a globe-sized sphere at the map's origin), the bounds of a 5 × 5 grid of window points picked on
 * the map, their longitudes unwrapped around the first hit so that a 2D view across the antimeridian stays narrow.
 */
export function viewRectangleDegreesOf(view: FieldView, result: Float64Array): boolean {
  const camera = view.camera;
  if (camera === undefined) return false;
  const frame = view.frameNumber;
  if (frame === undefined || camera !== memo.camera || frame !== memo.frame || view.mode !== memo.mode) {
    memo.known = computeViewRectangleDegrees(view, camera, memo.rectangle);
    memo.camera = camera;
    memo.frame = frame;
    memo.mode = view.mode;
  }
  result.set(memo.rectangle);
  return memo.known;
}

/** The last frame's view rectangle (the field asks once per variable, the particles once more). */
const memo = {
  camera: undefined as Camera | undefined,
  frame: undefined as number | undefined,
  mode: undefined as SceneMode | undefined,
  known: false,
  rectangle: new Float64Array(4),
};

function computeViewRectangleDegrees(view: FieldView, camera: Camera, result: Float64Array): boolean {
  if (view.mode !== undefined && view.mode !== SceneMode.SCENE3D)
    return mapViewRectangleDegreesOf(view, camera, result);
  const rectangle = camera.computeViewRectangle(undefined, scratchRectangle);
  if (rectangle === undefined) return false;
  result[0] = CesiumMath.toDegrees(rectangle.west);
  result[1] = CesiumMath.toDegrees(rectangle.south);
  result[2] = CesiumMath.toDegrees(rectangle.east);
  result[3] = CesiumMath.toDegrees(rectangle.north);
  return true;
}

function mapViewRectangleDegreesOf(view: FieldView, camera: Camera, result: Float64Array): boolean {
  const ratio = view.pixelRatio ?? 1;
  const width = view.context.drawingBufferWidth / ratio;
  const height = view.context.drawingBufferHeight / ratio;
  let reference = Number.NaN;
  let west = Infinity;
  let east = -Infinity;
  let south = Infinity;
  let north = -Infinity;
  for (let row = 0; row < MAP_PICKS_PER_SIDE; row++) {
    for (let column = 0; column < MAP_PICKS_PER_SIDE; column++) {
      scratchWindow.x = (width * column) / (MAP_PICKS_PER_SIDE - 1);
      scratchWindow.y = (height * row) / (MAP_PICKS_PER_SIDE - 1);
      const hit = camera.pickEllipsoid(scratchWindow, Ellipsoid.WGS84, scratchHit);
      if (hit === undefined) continue;
      const cartographic = Cartographic.fromCartesian(hit, Ellipsoid.WGS84, scratchCartographic);
      if (cartographic === undefined) continue;
      let lon = CesiumMath.toDegrees(cartographic.longitude);
      if (Number.isNaN(reference)) reference = lon;
      lon =
        reference + CesiumMath.negativePiToPi(CesiumMath.toRadians(lon - reference)) * CesiumMath.DEGREES_PER_RADIAN;
      const lat = CesiumMath.toDegrees(cartographic.latitude);
      west = Math.min(west, lon);
      east = Math.max(east, lon);
      south = Math.min(south, lat);
      north = Math.max(north, lat);
    }
  }
  if (!(east > west && north > south)) return false;
  if (east - west >= 360) {
    result[0] = -180;
    result[2] = 180;
  } else {
    result[0] = CesiumMath.toDegrees(CesiumMath.negativePiToPi(CesiumMath.toRadians(west)));
    result[2] = CesiumMath.toDegrees(CesiumMath.negativePiToPi(CesiumMath.toRadians(east)));
  }
  result[1] = south;
  result[3] = north;
  return true;
}
