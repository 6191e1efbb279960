import { Math as CesiumMath, Rectangle, type Camera } from "cesium";

/** The view, as far as level and tile selection need it. */
export interface FieldView {
  readonly camera?: Camera;
  readonly context: { readonly drawingBufferHeight: number; readonly drawingBufferWidth: number };
}

/**
 * Ground size of one pixel at the top of the volume, metres: the camera's
 * distance to that height times the pixel's angular size. Undefined without a camera, and wherever the camera
 * gives no finite positive size (a 2D or morphing camera can give NaN): the level choice then falls back to the
 * finest level that fits the budget instead of throwing out of a primitive's update().
 *
 * Performance: no allocation.
 */
export function metresPerPixelOf(view: FieldView, topHeightM: number): number | undefined {
  const camera = view.camera;
  if (camera === undefined) return undefined;
  const frustum = camera.frustum as { fovy?: number; width?: number };
  let metresPerPixel: number | undefined;
  if (frustum.fovy !== undefined) {
    const distanceM = Math.max(1, Math.abs(camera.positionCartographic.height - topHeightM));
    metresPerPixel = (2 * distanceM * Math.tan(frustum.fovy / 2)) / Math.max(1, view.context.drawingBufferHeight);
  } else if (frustum.width !== undefined) {
    metresPerPixel = frustum.width / Math.max(1, view.context.drawingBufferWidth);
  }
  return metresPerPixel !== undefined && Number.isFinite(metresPerPixel) && metresPerPixel > 0
    ? metresPerPixel
    : undefined;
}

const scratchRectangle = new Rectangle();

/**
 * The part of the globe the camera sees, degrees, written into `result` as [west, south, east, north];
 * false when it is unknown (no camera, or the sky fills the view's corners too little to say).
 */
export function viewRectangleDegreesOf(view: FieldView, result: Float64Array): boolean {
  const rectangle = view.camera?.computeViewRectangle(undefined, scratchRectangle);
  if (rectangle === undefined) return false;
  result[0] = CesiumMath.toDegrees(rectangle.west);
  result[1] = CesiumMath.toDegrees(rectangle.south);
  result[2] = CesiumMath.toDegrees(rectangle.east);
  result[3] = CesiumMath.toDegrees(rectangle.north);
  return true;
}
