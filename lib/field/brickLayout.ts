/**
 * How a level is cut into bricks for the GPU (lib/field/BrickPyramid.ts): squares of BRICK_COLUMNS × BRICK_COLUMNS
 * level texels over every height, each stored with a one-texel border copied from its neighbours so that the GPU's
 * trilinear filter reads across brick edges exactly as it reads inside a whole-level texture. At the level's edges
 * the border repeats the edge texel, as CLAMP_TO_EDGE does. Bricks are independent of the tiles they are read from.
 */
import type { GridAxis } from "../data/manifestTypes";

/** Level texels along x and y a brick holds; a multiple of the empty-space cells' 8 so that cells never straddle bricks. */
export const BRICK_COLUMNS = 64;

/** Texels a brick takes in its atlas along x and y: its own and the one-texel border on each side. */
export const BRICK_PITCH = BRICK_COLUMNS + 2;

/** A level as a grid of bricks, in the shape tilesInRectangleInto marks (tilesX · tilesY entries, x fastest). */
export interface BrickGrid {
  readonly longitude: GridAxis;
  readonly latitude: GridAxis;
  /** Bricks west → east. */
  readonly tilesX: number;
  /** Bricks south → north. */
  readonly tilesY: number;
}

/** The brick grid of a level of `longitude` × `latitude` cells. */
export function brickGridOf(level: { readonly longitude: GridAxis; readonly latitude: GridAxis }): BrickGrid {
  return {
    longitude: level.longitude,
    latitude: level.latitude,
    tilesX: Math.ceil(level.longitude.count / BRICK_COLUMNS),
    tilesY: Math.ceil(level.latitude.count / BRICK_COLUMNS),
  };
}

/** The level a brick is read from: its size in texels and how its tiles are cut. */
export interface BrickSource {
  readonly columns: number;
  readonly rows: number;
  readonly depth: number;
  /** Columns (and rows) of a full tile (the manifest's tiles.maxColumns). */
  readonly tileColumns: number;
  /** Tiles west → east. */
  readonly tilesX: number;
  /**
   * The decoded tile (x, y) of the level (index i + width · (j + height · k)), or undefined while it is not on the
   * CPU (the call may start loading it).
   */
  tileAt(x: number, y: number): Float32Array | undefined;
}

function clamp(i: number, n: number): number {
  return i < 0 ? 0 : i >= n ? n - 1 : i;
}

/**
 * Calls `visit(tileX, tileY)` for every tile brick (bx, by) and its border read, and returns whether every call
 * returned true (the tile is decoded). Every tile is visited, so that all start loading at once.
 */
export function forEachBrickTile(
  source: BrickSource,
  bx: number,
  by: number,
  visit: (tileX: number, tileY: number) => boolean,
): boolean {
  const m = source.tileColumns;
  const x0 = Math.floor(clamp(bx * BRICK_COLUMNS - 1, source.columns) / m);
  const x1 = Math.floor(clamp((bx + 1) * BRICK_COLUMNS, source.columns) / m);
  const y0 = Math.floor(clamp(by * BRICK_COLUMNS - 1, source.rows) / m);
  const y1 = Math.floor(clamp((by + 1) * BRICK_COLUMNS, source.rows) / m);
  let all = true;
  for (let ty = y0; ty <= y1; ty++) {
    for (let tx = x0; tx <= x1; tx++) all = visit(tx, ty) && all;
  }
  return all;
}

/**
 * Writes brick (bx, by) with its border into `out` (BRICK_PITCH² · depth values, index i + PITCH · (j + PITCH · k),
 * texel (0, 0) being the border's south-west corner); false, leaving `out` partly written, when a tile it reads is not
 * decoded. Performance: O(BRICK_PITCH² · depth), no allocation.
 */
export function gatherBrick(source: BrickSource, bx: number, by: number, out: Float32Array): boolean {
  if (!forEachBrickTile(source, bx, by, (x, y) => source.tileAt(x, y) !== undefined)) return false;
  const m = source.tileColumns;
  const { columns, rows, depth } = source;
  const lastTileColumns = columns - (source.tilesX - 1) * m;
  const lastTileRows = rows - (Math.ceil(rows / m) - 1) * m;
  const tilesY = Math.ceil(rows / m);
  for (let j = 0; j < BRICK_PITCH; j++) {
    const y = clamp(by * BRICK_COLUMNS - 1 + j, rows);
    const ty = Math.floor(y / m);
    const tileRows = ty === tilesY - 1 ? lastTileRows : m;
    let tile: Float32Array | undefined;
    let tileX = -1;
    let tileWidth = 0;
    for (let i = 0; i < BRICK_PITCH; i++) {
      const x = clamp(bx * BRICK_COLUMNS - 1 + i, columns);
      const tx = Math.floor(x / m);
      if (tx !== tileX) {
        tileX = tx;
        tile = source.tileAt(tx, ty);
        tileWidth = tx === source.tilesX - 1 ? lastTileColumns : m;
      }
      const from = x - tx * m + tileWidth * (y - ty * m);
      const layer = tileWidth * tileRows;
      for (let k = 0; k < depth; k++) out[i + BRICK_PITCH * (j + BRICK_PITCH * k)] = tile![from + layer * k];
    }
  }
  return true;
}
