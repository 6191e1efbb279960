/**
 * Where the volume is drawn and how a point maps to texture coordinates: the
 * data box, the clipped box, the drawn heights after exaggeration, and the
 * lookup table from (irregularly spaced) data heights to level index. Shared by
 * the shader uniforms, the CPU reference ray caster and pick().
 */
import type { VolumeBounds } from "../field/fieldTypes";
import { HEIGHT_TABLE_SIZE, type ClipBounds } from "./volumeTypes";
import { longitudeOffset, type ShellBox } from "./shellGeometry";
import { drawnHeightMap } from "../geometry/drawnHeight";

const DEGREES = Math.PI / 180;

const scratchHeightMap = { x: 1, y: 0 };

/** The mapping of one level texture into the scene. All angles radians, heights metres. */
export interface VolumeLayout {
  /** West edge of the data (outer cell edge); texture u = offset from it / `longitudeSpan`. */
  dataWest: number;
  dataSouth: number;
  longitudeSpan: number;
  latitudeSpan: number;
  /** The drawn box: the data box ∩ clip, heights drawn (exaggerated). */
  box: ShellBox;
  /** Drawn height = heightScale · data height + heightOffsetM (exaggeration, then the scene's). */
  heightScale: number;
  heightOffsetM: number;
  /** Level index (0 … nz − 1, fractional) at HEIGHT_TABLE_SIZE data heights evenly from the first level to the last. */
  heightTable: Float32Array;
  tableMinimumHeightM: number;
  tableMaximumHeightM: number;
  /** Texels of the level texture. */
  size: [number, number, number];
}

/** A layout to be filled by {@link updateLayout}. */
export function createLayout(): VolumeLayout {
  return {
    dataWest: 0,
    dataSouth: 0,
    longitudeSpan: 0,
    latitudeSpan: 0,
    box: { west: 0, south: 0, east: 0, north: 0, minimumHeightM: 0, maximumHeightM: 0 },
    heightScale: 1,
    heightOffsetM: 0,
    heightTable: new Float32Array(HEIGHT_TABLE_SIZE),
    tableMinimumHeightM: 0,
    tableMaximumHeightM: 1,
    size: [1, 1, 1],
  };
}

/**
 * Fills `table` with the fractional level index at evenly spaced heights between the first and last level, so the
 * shader maps height → z with one lerp instead of a search. Exact at the table's nodes, linear between them: the
 * error is at most the level-spacing change within one table cell (see docs/volume.md).
 */
export function fillHeightTable(heightsM: ArrayLike<number>, table: Float32Array): void {
  const n = heightsM.length;
  const h0 = heightsM[0];
  const h1 = heightsM[n - 1];
  let k = 0;
  for (let i = 0; i < table.length; i++) {
    const h = h0 + ((h1 - h0) * i) / (table.length - 1);
    while (k < n - 2 && heightsM[k + 1] < h) k++;
    const span = heightsM[k + 1] - heightsM[k];
    table[i] = n === 1 ? 0 : Math.min(n - 1, Math.max(0, k + (h - heightsM[k]) / span));
  }
}

/** Moves `longitude` by whole turns to lie in [reference − 180, reference + 180). */
function nearLongitude(longitude: number, reference: number): number {
  return longitude - 360 * Math.floor((longitude - reference + 180) / 360);
}

/**
 * Updates `layout` for a level's bounds, its texture size, the clip and the exaggerations.
 * `relativeHeightM` is scene.verticalExaggerationRelativeHeight. No allocation.
 */
export function updateLayout(
  layout: VolumeLayout,
  bounds: VolumeBounds,
  size: readonly [number, number, number],
  heightsM: ArrayLike<number>,
  clip: ClipBounds,
  heightExaggeration: number,
  verticalExaggeration: number,
  relativeHeightM: number,
): void {
  layout.dataWest = bounds.west * DEGREES;
  layout.dataSouth = bounds.south * DEGREES;
  layout.longitudeSpan = (bounds.east - bounds.west) * DEGREES;
  layout.latitudeSpan = (bounds.north - bounds.south) * DEGREES;
  // Cesium: drawn = (h − relative) · ve + relative; here h is already multiplied by our exaggeration.
  const map = drawnHeightMap(heightExaggeration, verticalExaggeration, relativeHeightM, scratchHeightMap);
  layout.heightScale = map.x;
  layout.heightOffsetM = map.y;
  const clipWest = clip.west === undefined ? bounds.west : nearLongitude(clip.west, bounds.west);
  let clipEast = clip.east === undefined ? bounds.east : nearLongitude(clip.east, clipWest);
  if (clipEast <= clipWest) clipEast += 360;
  const west = Math.max(bounds.west, clipWest);
  const east = Math.min(bounds.east, clipEast);
  const box = layout.box;
  box.west = west * DEGREES;
  box.east = Math.max(west, east) * DEGREES;
  box.south = Math.max(bounds.south, clip.south ?? -90) * DEGREES;
  box.north = Math.max(box.south, Math.min(bounds.north, clip.north ?? 90) * DEGREES);
  const minimumHeightM = Math.max(bounds.minimumHeightM, clip.minimumHeightM ?? -Infinity);
  const maximumHeightM = Math.max(minimumHeightM, Math.min(bounds.maximumHeightM, clip.maximumHeightM ?? Infinity));
  box.minimumHeightM = layout.heightScale * minimumHeightM + layout.heightOffsetM;
  box.maximumHeightM = layout.heightScale * maximumHeightM + layout.heightOffsetM;
  if (layout.tableMinimumHeightM !== heightsM[0] || layout.tableMaximumHeightM !== heightsM[heightsM.length - 1]) {
    fillHeightTable(heightsM, layout.heightTable);
    layout.tableMinimumHeightM = heightsM[0];
    layout.tableMaximumHeightM = heightsM[heightsM.length - 1];
  }
  layout.size[0] = size[0];
  layout.size[1] = size[1];
  layout.size[2] = size[2];
}

/** True when the clipped box holds nothing (a clip outside the data). */
export function isEmptyBox(box: ShellBox): boolean {
  return box.east <= box.west || box.north <= box.south || box.maximumHeightM <= box.minimumHeightM;
}

/**
 * Texture coordinates in [0, 1]³ of a point given in radians and drawn metres, written into `result`.
 * x and y address cell edges (texel centres at (i + ½)/n); z puts level k at (k + ½)/nz.
 */
export function textureCoordinates(
  layout: VolumeLayout,
  longitude: number,
  latitude: number,
  drawnHeightM: number,
  result: Float64Array | number[],
): void {
  result[0] = longitudeOffset(longitude, layout.dataWest, layout.longitudeSpan) / layout.longitudeSpan;
  result[1] = (latitude - layout.dataSouth) / layout.latitudeSpan;
  const dataHeightM = (drawnHeightM - layout.heightOffsetM) / layout.heightScale;
  const range = layout.tableMaximumHeightM - layout.tableMinimumHeightM;
  const x = range > 0 ? ((dataHeightM - layout.tableMinimumHeightM) / range) * (HEIGHT_TABLE_SIZE - 1) : 0;
  const xc = Math.min(HEIGHT_TABLE_SIZE - 1, Math.max(0, x));
  const i = Math.min(HEIGHT_TABLE_SIZE - 2, Math.floor(xc));
  const f = xc - i;
  const level = layout.heightTable[i] + (layout.heightTable[i + 1] - layout.heightTable[i]) * f;
  result[2] = (level + 0.5) / layout.size[2];
}
