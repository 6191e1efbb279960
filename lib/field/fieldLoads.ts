import { DeveloperError, RuntimeError } from "cesium";
import { tilesInRectangle } from "../data/lod";
import { copyTileIntoVolume, tilePlacement } from "../data/tileGrid";
import type { TileStore } from "./TileStore";

/** Largest whole-level volume `loadVolume` assembles: 2^28 values (1 GiB of Float32). */
const MAXIMUM_VOLUME_VALUES = 2 ** 28;

/** Loads tiles (by index y · tilesX + x) of one level and time; rejects naming the first tile that failed. */
async function loadTiles(
  tiles: TileStore,
  variable: number,
  timeIndex: number,
  level: number,
  indices: readonly number[],
) {
  const loaded = await Promise.all(indices.map((i) => tiles.ensure(variable, timeIndex, level, i)));
  const missing = loaded.findIndex((tile) => tile === undefined);
  if (missing >= 0) {
    const failure = tiles.lastFailure(variable, timeIndex, level, indices[missing]);
    const name = tiles.variableNames[variable];
    throw new RuntimeError(
      failure === undefined
        ? `Tile ${indices[missing]} of ${name} at time ${timeIndex}, level ${level} is not available (a recent load failed or the field was destroyed).`
        : `Tile ${failure.url} failed to load: ${failure.message}`,
    );
  }
  return loaded as Float32Array[];
}

/**
 * Assembles one level of one variable at one time from its tiles.
 *
 * Performance: O(level size); allocates the volume.
 */
export async function loadLevelVolume(
  tiles: TileStore,
  variable: number,
  timeIndex: number,
  level: number,
): Promise<Float32Array> {
  const manifest = tiles.manifest;
  const meta = manifest.tiles.levels[level];
  const nx = meta.longitude.count;
  const ny = meta.latitude.count;
  const count = nx * ny * manifest.grid.heights.length;
  if (count > MAXIMUM_VOLUME_VALUES) {
    throw new DeveloperError(
      `TyphoonField.loadVolume: level ${level} holds ${count} values, more than ${MAXIMUM_VOLUME_VALUES} can be assembled at once; pass a coarser level.`,
    );
  }
  const indices = Array.from({ length: meta.tilesX * meta.tilesY }, (_, i) => i);
  const loaded = await loadTiles(tiles, variable, timeIndex, level, indices);
  const volume = new Float32Array(count);
  loaded.forEach((tile, i) => {
    copyTileIntoVolume(
      tile,
      tilePlacement(manifest, level, i % meta.tilesX, Math.floor(i / meta.tilesX)),
      volume,
      nx,
      ny,
    );
  });
  return volume;
}

/**
 * Loads, for each time index, the tiles of `level` within one cell of
 * (longitude, latitude), which is all a trilinear sample there reads; every tile when either is undefined.
 */
export async function loadTilesNear(
  tiles: TileStore,
  variable: number,
  timeIndices: readonly number[],
  level: number,
  longitude: number | undefined,
  latitude: number | undefined,
): Promise<void> {
  const manifest = tiles.manifest;
  const meta = manifest.tiles.levels[level];
  let indices: number[];
  if (longitude === undefined || latitude === undefined) {
    indices = Array.from({ length: meta.tilesX * meta.tilesY }, (_, i) => i);
  } else {
    const dLon = meta.longitude.step;
    const dLat = meta.latitude.step;
    indices = tilesInRectangle(
      meta,
      manifest.tiles.maxColumns,
      longitude - dLon,
      latitude - dLat,
      longitude + dLon,
      latitude + dLat,
    ).map((tile) => tile.y * meta.tilesX + tile.x);
  }
  await Promise.all(timeIndices.map((t) => loadTiles(tiles, variable, t, level, indices)));
}
