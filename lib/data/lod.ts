import type { GridAxis, LevelMeta } from "./manifestTypes";

/** Metres per degree of latitude (and of longitude on the equator) on the WGS84 equatorial radius. */
export const METRES_PER_DEGREE = (6378137 * Math.PI) / 180;

/** Writes into `range` the first and last cells of an axis overlapping [from, to] degrees; false when none does. */
function axisRange(axis: GridAxis, from: number, to: number, range: Int32Array): boolean {
  const edge = axis.start - axis.step / 2;
  if (to < edge || from > edge + axis.count * axis.step) return false;
  range[0] = Math.max(0, Math.floor((from - edge) / axis.step));
  range[1] = Math.min(axis.count - 1, Math.floor((to - edge) / axis.step));
  return range[0] <= range[1];
}

const scratchColumns = new Int32Array(2);
const scratchRows = new Int32Array(2);

function markColumns(
  level: Pick<LevelMeta, "longitude" | "tilesX">,
  maxColumns: number,
  from: number,
  to: number,
  mask: Uint8Array,
): void {
  if (!axisRange(level.longitude, from, to, scratchColumns)) return;
  const x0 = Math.floor(scratchColumns[0] / maxColumns);
  const x1 = Math.floor(scratchColumns[1] / maxColumns);
  const y0 = Math.floor(scratchRows[0] / maxColumns);
  const y1 = Math.floor(scratchRows[1] / maxColumns);
  for (let y = y0; y <= y1; y++) {
    for (let x = x0; x <= x1; x++) mask[y * level.tilesX + x] = 1;
  }
}

/**
 * Allocation-free {@link tilesInRectangle}: sets `mask[y · tilesX + x] = 1` for
 * every tile the rectangle touches (clearing the rest) and returns how many.
 *
 * @param mask - At least tilesX · tilesY entries.
 */
export function tilesInRectangleInto(
  level: Pick<LevelMeta, "longitude" | "latitude" | "tilesX" | "tilesY">,
  maxColumns: number,
  west: number,
  south: number,
  east: number,
  north: number,
  mask: Uint8Array,
): number {
  mask.fill(0, 0, level.tilesX * level.tilesY);
  if (!axisRange(level.latitude, Math.min(south, north), Math.max(south, north), scratchRows)) return 0;
  const axis = level.longitude;
  const edge = axis.start - axis.step / 2;
  let width = east - west;
  if (width < 0) width += 360;
  if (width >= 360) {
    markColumns(level, maxColumns, edge, edge + axis.count * axis.step, mask);
  } else {
    // Shift into the level's frame (its longitudes may run past 180); the second
    // interval catches a rectangle that wraps past the frame's east end.
    const from = edge + ((((west - edge) % 360) + 360) % 360);
    markColumns(level, maxColumns, from, from + width, mask);
    markColumns(level, maxColumns, from - 360, from - 360 + width, mask);
  }
  let count = 0;
  for (let i = 0; i < level.tilesX * level.tilesY; i++) count += mask[i];
  return count;
}

/**
 * The tiles of a level a longitude/latitude rectangle touches.
 *
 * @param level - The pyramid level.
 * @param maxColumns - Columns per full tile (`manifest.tiles.maxColumns`).
 * @param west - Degrees; east < west means the rectangle crosses the antimeridian. Any multiple of 360 is understood.
 * @param south - Degrees.
 * @param east - Degrees.
 * @param north - Degrees.
 * @returns Tile columns and rows (y = 0 southmost), row by row. Performance: O(tilesX · tilesY), allocates;
 *   per frame, use {@link tilesInRectangleInto}.
 */
export function tilesInRectangle(
  level: Pick<LevelMeta, "longitude" | "latitude" | "tilesX" | "tilesY">,
  maxColumns: number,
  west: number,
  south: number,
  east: number,
  north: number,
): { x: number; y: number }[] {
  const mask = new Uint8Array(level.tilesX * level.tilesY);
  tilesInRectangleInto(level, maxColumns, west, south, east, north, mask);
  const tiles: { x: number; y: number }[] = [];
  mask.forEach((marked, i) => {
    if (marked) tiles.push({ x: i % level.tilesX, y: Math.floor(i / level.tilesX) });
  });
  return tiles;
}
