import type { LevelMeta, Manifest } from "./manifestTypes";
import type { TileSize } from "./tileCodec";

/** Where one tile sits in its level: first column and row, and its size. */
export interface TilePlacement extends TileSize {
  width: number;
  height: number;
  depth: number;
  /** First level column the tile holds. */
  column0: number;
  /** First level row (from the south) the tile holds. */
  row0: number;
}

/**
 * Writes tile (x, y)'s placement into `result`: columns [maxColumns·x, min(maxColumns·(x+1), count)),
 * likewise rows; depth = nz. Performance: no allocation.
 */
export function tilePlacementInto(
  manifest: Manifest,
  level: number,
  x: number,
  y: number,
  result: TilePlacement,
): TilePlacement {
  const meta: LevelMeta = manifest.tiles.levels[level];
  const size = manifest.tiles.maxColumns;
  result.column0 = x * size;
  result.row0 = y * size;
  result.width = Math.min(size, meta.longitude.count - result.column0);
  result.height = Math.min(size, meta.latitude.count - result.row0);
  result.depth = manifest.grid.heights.length;
  return result;
}

/** {@link tilePlacementInto} into a new object. */
export function tilePlacement(manifest: Manifest, level: number, x: number, y: number): TilePlacement {
  return tilePlacementInto(manifest, level, x, y, { column0: 0, row0: 0, width: 0, height: 0, depth: 0 });
}

/**
 * Copies a decoded tile into a whole-level volume (both in 3D-texture order).
 *
 * @param volume - levelColumns · levelRows · nz values.
 * Performance: O(tile size), no allocation.
 */
export function copyTileIntoVolume(
  tile: Float32Array,
  placement: TilePlacement,
  volume: Float32Array,
  levelColumns: number,
  levelRows: number,
): void {
  const { width, height, depth, column0, row0 } = placement;
  for (let k = 0; k < depth; k++) {
    for (let j = 0; j < height; j++) {
      const from = width * (j + height * k);
      volume.set(tile.subarray(from, from + width), column0 + levelColumns * (row0 + j + levelRows * k));
    }
  }
}
