/**
 * The field's CPU side for point queries: what `TyphoonField.sample` reads (tiles already decoded on the CPU,
 * trilinear in space at the finest level that has the data, linear in time) and what `prepareSample` loads for it.
 * No GPU, no allocation per sample.
 */
import { blendTimes } from "../data/sampler";
import { bracketTimeInto, type TimeBracket, type TimeMode } from "../data/timeline";
import { loadTilesNear } from "./fieldLoads";
import type { TileStore } from "./TileStore";

const scratchBracket: TimeBracket = { index0: 0, index1: 0, weight: 0 };

/** The time steps of one variable's tile set, as sampling needs them. */
export interface SampledTimes {
  readonly timesMs: Float64Array;
  readonly timeMode: TimeMode;
  readonly levelCount: number;
}

/**
 * `variable`'s value at a point (degrees, metres above the ellipsoid) and time (ms since 1970 UTC), or undefined
 * outside the data, next to missing cells, or where the tiles are not on the CPU.
 *
 * Performance: O(levels · log nz), no allocation.
 */
export function sampleTiles(
  tiles: TileStore,
  times: SampledTimes,
  variable: number,
  longitude: number,
  latitude: number,
  heightM: number,
  timeMs: number,
): number | undefined {
  if (!bracketTimeInto(times.timesMs, timeMs, times.timeMode, scratchBracket)) return undefined;
  const { index0, index1, weight } = scratchBracket;
  for (let l = times.levelCount - 1; l >= 0; l--) {
    const v0 = weight === 1 ? undefined : tiles.sampleLevel(variable, index0, l, longitude, latitude, heightM);
    const v1 = weight === 0 ? undefined : tiles.sampleLevel(variable, index1, l, longitude, latitude, heightM);
    const value = blendTimes(v0, v1, weight);
    if (value !== undefined) return value;
  }
  return undefined;
}

/**
 * Loads the tiles {@link sampleTiles} needs at `timeMs`: both bracketing steps at `level`, all tiles or only those
 * around `longitude`/`latitude` (degrees) when given. Nothing when `timeMode` "hide" hides the time.
 *
 * @throws RuntimeError naming the tile when one fails every retry.
 */
export async function prepareSampleTiles(
  tiles: TileStore,
  times: SampledTimes,
  variable: number,
  timeMs: number,
  level: number,
  longitude?: number,
  latitude?: number,
): Promise<void> {
  const bracket: TimeBracket = { index0: 0, index1: 0, weight: 0 };
  if (!bracketTimeInto(times.timesMs, timeMs, times.timeMode, bracket)) return;
  const timeIndices = bracket.index1 === bracket.index0 ? [bracket.index0] : [bracket.index0, bracket.index1];
  await loadTilesNear(tiles, variable, timeIndices, level, longitude, latitude);
}
