/**
 * The field's CPU side for point queries: what `TyphoonField.sample` reads (tiles already decoded on the CPU,
 * trilinear in space at the finest level that has the data, blended in time as the GPU blends: along the storm's
 * track ("motion", stormMotion.ts) or in place ("linear")) and what `prepareSample` loads for it.
 * No GPU, no allocation per sample.
 */
import type { ManifestTrack } from "../data/manifestTypes";
import { blendTimes } from "../data/sampler";
import { bracketTimeInto, type TimeBracket, type TimeMode } from "../data/timeline";
import { loadTilesNear } from "./fieldLoads";
import { createStormMotion, motionPositionsInto, stormMotionInto, type TimeBlending } from "./stormMotion";
import type { TileStore } from "./TileStore";

const scratchBracket: TimeBracket = { index0: 0, index1: 0, weight: 0 };
const scratchMotion = createStormMotion();
const scratchPositions = new Float64Array(4);

/** The time steps of one variable's tile set, as sampling needs them. */
export interface SampledTimes {
  readonly timesMs: Float64Array;
  readonly timeMode: TimeMode;
  readonly levelCount: number;
  readonly track: ManifestTrack | undefined;
  /** Read per sample: `TyphoonField.timeBlending` may change. */
  readonly blending: () => TimeBlending;
  readonly stormMotionRadiusKm: number;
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
  stormMotionInto(
    times.track,
    times.timesMs,
    index0,
    index1,
    times.blending(),
    times.stormMotionRadiusKm,
    scratchMotion,
  );
  motionPositionsInto(scratchMotion, longitude, latitude, weight, scratchPositions);
  const [lon0, lat0, lon1, lat1] = scratchPositions;
  for (let l = times.levelCount - 1; l >= 0; l--) {
    const v0 = weight === 1 ? undefined : tiles.sampleLevel(variable, index0, l, lon0, lat0, heightM);
    const v1 = weight === 0 ? undefined : tiles.sampleLevel(variable, index1, l, lon1, lat1, heightM);
    const value = blendTimes(v0, v1, weight);
    if (value !== undefined) return value;
  }
  return undefined;
}

/**
 * Loads the tiles {@link sampleTiles} needs at `timeMs`: both bracketing steps at `level`, all tiles or only those
 * around `longitude`/`latitude` (degrees) when given, and with "motion" blending also those around where that
 * point reads each step. Nothing when `timeMode` "hide" hides the time.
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
  if (longitude === undefined || latitude === undefined) {
    await loadTilesNear(tiles, variable, timeIndices, level, undefined, undefined);
    return;
  }
  const motion = createStormMotion();
  const positions = new Float64Array(4);
  stormMotionInto(
    times.track,
    times.timesMs,
    bracket.index0,
    bracket.index1,
    times.blending(),
    times.stormMotionRadiusKm,
    motion,
  );
  motionPositionsInto(motion, longitude, latitude, bracket.weight, positions);
  await loadTilesNear(tiles, variable, [bracket.index0], level, positions[0], positions[1]);
  await loadTilesNear(tiles, variable, [bracket.index1], level, positions[2], positions[3]);
}
