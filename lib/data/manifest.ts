import { TileDataError } from "./errors";
import { ManifestReader, nearlyEqual } from "./manifestReader";
import {
  MANIFEST_LIMITS,
  SUPPORTED_TILE_FORMAT_VERSIONS,
  TILE_FORMAT_NAME,
  type Grid,
  type GridAxis,
  type HeightSource,
  type LevelMeta,
  type Manifest,
  type ManifestTrack,
  type Provenance,
  type TilesMeta,
  type VariableMeta,
  type VariableRole,
} from "./manifestTypes";
import { checkTileUrlTemplate } from "./tileUrl";

/** Options of {@link parseManifest}. */
export interface ParseManifestOptions {
  /** Accept a tile URL template that resolves outside the manifest's folder or origin. Default false. */
  readonly allowCrossOriginTiles?: boolean;
}

const TOP_LEVEL_KEYS = ["format", "version", "grid", "times", "variables", "tiles", "provenance"] as const;
const HEIGHT_SOURCES: readonly HeightSource[] = ["geopotential", "standard-atmosphere", "height", "single-level"];
const ROLES: readonly VariableRole[] = ["u", "v", "w", "speed", "scalar"];
const ISO_UTC = /^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}(:\d{2}(\.\d+)?)?Z$/;

/**
 * Parses and validates a tile-format v1 `manifest.json`.
 *
 * Every size is checked against {@link MANIFEST_LIMITS} before anything is
 * allocated for it, and the pyramid is checked against the contract's formulas,
 * so a tile set the writer did not make fails here rather than on the GPU.
 *
 * @param text - The manifest's text.
 * @param manifestUrl - Absolute URL the text came from: named in errors, and the base tile URLs must stay under.
 * @returns A validated copy holding only the contract's keys.
 * @throws TileDataError naming the URL and key on malformed JSON, a wrong format or version, a missing,
 *   mistyped or absurd value, or a tile URL outside the manifest's folder (unless `options.allowCrossOriginTiles`).
 */
export function parseManifest(text: string, manifestUrl: string, options: ParseManifestOptions = {}): Manifest {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (error) {
    throw new TileDataError(`${manifestUrl}: not valid JSON (${(error as Error).message}).`, manifestUrl);
  }
  const read = new ManifestReader(manifestUrl);
  const root = read.object(json, "the manifest");
  if (root.format !== TILE_FORMAT_NAME) read.fail("format", `"${TILE_FORMAT_NAME}"`, root.format);
  if (!SUPPORTED_TILE_FORMAT_VERSIONS.includes(root.version as number)) {
    read.fail("version", `one this library reads (${SUPPORTED_TILE_FORMAT_VERSIONS.join(", ")})`, root.version);
  }
  read.keys(root, "the manifest", TOP_LEVEL_KEYS, ["track"]);
  const grid = readGrid(read, read.object(root.grid, "grid"));
  const times = readTimes(read, root.times);
  const variables = readVariables(read, read.object(root.variables, "variables"), times.length);
  const tiles = readTiles(read, read.object(root.tiles, "tiles"), grid);
  const tileCount = Object.keys(variables).length * times.length * countTiles(tiles.levels);
  if (tileCount > MANIFEST_LIMITS.maximumTileCount) {
    read.fail("the tile set", `at most ${MANIFEST_LIMITS.maximumTileCount} tiles`, tileCount);
  }
  checkTileUrlTemplate(tiles.url, manifestUrl, Object.keys(variables), options.allowCrossOriginTiles === true);
  const provenance = readProvenance(read, read.object(root.provenance, "provenance"));
  const manifest: Manifest = {
    format: TILE_FORMAT_NAME,
    version: root.version as number,
    grid,
    times,
    variables,
    tiles,
    provenance,
  };
  if (root.track === undefined) return manifest;
  return { ...manifest, track: readTrack(read, read.object(root.track, "track"), times.length) };
}

/** Tiles of one variable at one time, over all levels. */
function countTiles(levels: readonly LevelMeta[]): number {
  return levels.reduce((sum, level) => sum + level.tilesX * level.tilesY, 0);
}

function readAxis(read: ManifestReader, value: unknown, path: string): GridAxis {
  const axis = read.object(value, path);
  read.keys(axis, path, ["start", "step", "count"]);
  return {
    start: read.number(axis.start, `${path}.start`),
    step: read.positive(axis.step, `${path}.step`),
    count: read.integer(axis.count, `${path}.count`, 1, MANIFEST_LIMITS.maximumAxisCount),
  };
}

function readGrid(read: ManifestReader, grid: Record<string, unknown>): Grid {
  read.keys(grid, "grid", ["longitude", "latitude", "heights", "vertical"]);
  const longitude = readAxis(read, grid.longitude, "grid.longitude");
  const latitude = readAxis(read, grid.latitude, "grid.latitude");
  const lastLatitude = latitude.start + (latitude.count - 1) * latitude.step;
  if (latitude.start < -90 || lastLatitude > 90 + 1e-9) {
    read.fail("grid.latitude", "within [-90, 90] degrees", `${latitude.start} … ${lastLatitude}`);
  }
  if (longitude.step * longitude.count > 360 + 1e-9) {
    read.fail("grid.longitude", "at most 360 degrees wide", longitude.step * longitude.count);
  }
  const heights = read.ascending(grid.heights, "grid.heights", 1, MANIFEST_LIMITS.maximumVerticalCount);
  const vertical = read.object(grid.vertical, "grid.vertical");
  read.keys(vertical, "grid.vertical", ["name", "units", "values", "heightSource"]);
  const values = read.array(vertical.values, "grid.vertical.values", heights.length, heights.length);
  return {
    longitude,
    latitude,
    heights,
    vertical: {
      name: read.string(vertical.name, "grid.vertical.name"),
      units: read.string(vertical.units, "grid.vertical.units"),
      values: values.map((v, i) => read.number(v, `grid.vertical.values[${i}]`)),
      heightSource: read.oneOf(vertical.heightSource, "grid.vertical.heightSource", HEIGHT_SOURCES),
    },
  };
}

function readTimes(read: ManifestReader, value: unknown): string[] {
  const times = read.strings(value, "times", MANIFEST_LIMITS.maximumTimeCount);
  if (times.length === 0) read.fail("times", "at least one ISO-8601 UTC time", value);
  let previousMs = -Infinity;
  times.forEach((time, i) => {
    const timeMs = ISO_UTC.test(time) ? Date.parse(time) : NaN;
    if (!Number.isFinite(timeMs)) read.fail(`times[${i}]`, 'an ISO-8601 UTC time such as "2017-08-22T00:00:00Z"', time);
    if (!(timeMs > previousMs)) read.fail(`times[${i}]`, `later than times[${i - 1}]`, time);
    previousMs = timeMs;
  });
  return times;
}

function readVariables(
  read: ManifestReader,
  variables: Record<string, unknown>,
  timeCount: number,
): Record<string, VariableMeta> {
  const names = Object.keys(variables);
  if (names.length === 0 || names.length > MANIFEST_LIMITS.maximumVariableCount) {
    read.fail("variables", `1 to ${MANIFEST_LIMITS.maximumVariableCount} variables`, names.length);
  }
  const result: Record<string, VariableMeta> = {};
  for (const name of names) result[name] = readVariable(read, variables[name], `variables.${name}`, timeCount);
  return result;
}

function readVariable(read: ManifestReader, value: unknown, path: string, timeCount: number): VariableMeta {
  const v = read.object(value, path);
  const required = ["role", "units", "longName", "bits", "missingCode", "quantization", "maxError", "min", "max"];
  read.keys(v, path, required, ["standardName"]);
  const bits = read.oneOf(v.bits, `${path}.bits`, [8, 16] as const);
  const missingCode = read.number(v.missingCode, `${path}.missingCode`);
  if (missingCode !== 2 ** bits - 1) read.fail(`${path}.missingCode`, `2^bits − 1 = ${2 ** bits - 1}`, missingCode);
  const entries = read.array(v.quantization, `${path}.quantization`, 0, MANIFEST_LIMITS.maximumTimeCount);
  if (entries.length !== timeCount) {
    read.fail(`${path}.quantization`, `one entry per time (${timeCount})`, entries);
  }
  const quantization = entries.map((entry, i) => {
    const q = read.object(entry, `${path}.quantization[${i}]`);
    read.keys(q, `${path}.quantization[${i}]`, ["offset", "scale"]);
    return {
      offset: read.number(q.offset, `${path}.quantization[${i}].offset`),
      scale: read.positive(q.scale, `${path}.quantization[${i}].scale`),
    };
  });
  const min = read.number(v.min, `${path}.min`);
  const max = read.number(v.max, `${path}.max`);
  if (max < min) read.fail(`${path}.max`, `≥ ${path}.min (${min})`, max);
  const maxError = read.number(v.maxError, `${path}.maxError`);
  if (maxError < 0) read.fail(`${path}.maxError`, "≥ 0", maxError);
  const meta: VariableMeta = {
    role: read.oneOf(v.role, `${path}.role`, ROLES),
    units: read.string(v.units, `${path}.units`),
    longName: read.string(v.longName, `${path}.longName`),
    bits,
    missingCode,
    quantization,
    maxError,
    min,
    max,
  };
  return v.standardName === undefined
    ? meta
    : { ...meta, standardName: read.string(v.standardName, `${path}.standardName`) };
}

/** The number of levels and the level-l axis the contract prescribes for a finest axis. */
export function expectedLevelCount(grid: Grid, maxColumns: number): number {
  const largest = Math.max(grid.longitude.count, grid.latitude.count);
  let levels = 1;
  while (maxColumns * 2 ** (levels - 1) < largest) levels++;
  return levels;
}

function expectedLevelAxis(finest: GridAxis, factor: number): GridAxis {
  return {
    start: finest.start + ((factor - 1) * finest.step) / 2,
    step: factor * finest.step,
    count: Math.ceil(finest.count / factor),
  };
}

function readTiles(read: ManifestReader, tiles: Record<string, unknown>, grid: Grid): TilesMeta {
  read.keys(tiles, "tiles", ["url", "maxColumns", "levels"]);
  const url = read.string(tiles.url, "tiles.url");
  const maxColumns = read.integer(tiles.maxColumns, "tiles.maxColumns", 1, MANIFEST_LIMITS.maximumTileColumns);
  const levelCount = expectedLevelCount(grid, maxColumns);
  const entries = read.array(tiles.levels, "tiles.levels", levelCount, levelCount);
  const levels = entries.map((entry, l) => {
    const path = `tiles.levels[${l}]`;
    const level = read.object(entry, path);
    read.keys(level, path, ["longitude", "latitude", "tilesX", "tilesY", "factor"]);
    const factor = 2 ** (levelCount - 1 - l);
    if (level.factor !== factor) read.fail(`${path}.factor`, `2^(levels − 1 − ${l}) = ${factor}`, level.factor);
    const result: LevelMeta = {
      factor,
      longitude: readAxis(read, level.longitude, `${path}.longitude`),
      latitude: readAxis(read, level.latitude, `${path}.latitude`),
      tilesX: read.integer(level.tilesX, `${path}.tilesX`, 1, MANIFEST_LIMITS.maximumAxisCount),
      tilesY: read.integer(level.tilesY, `${path}.tilesY`, 1, MANIFEST_LIMITS.maximumAxisCount),
    };
    checkLevelAxis(read, result.longitude, expectedLevelAxis(grid.longitude, factor), `${path}.longitude`);
    checkLevelAxis(read, result.latitude, expectedLevelAxis(grid.latitude, factor), `${path}.latitude`);
    if (result.tilesX !== Math.ceil(result.longitude.count / maxColumns)) {
      read.fail(
        `${path}.tilesX`,
        `ceil(count / maxColumns) = ${Math.ceil(result.longitude.count / maxColumns)}`,
        result.tilesX,
      );
    }
    if (result.tilesY !== Math.ceil(result.latitude.count / maxColumns)) {
      read.fail(
        `${path}.tilesY`,
        `ceil(count / maxColumns) = ${Math.ceil(result.latitude.count / maxColumns)}`,
        result.tilesY,
      );
    }
    return result;
  });
  return { url, maxColumns, levels };
}

function checkLevelAxis(read: ManifestReader, actual: GridAxis, expected: GridAxis, path: string): void {
  if (actual.count !== expected.count) read.fail(`${path}.count`, `${expected.count} (from the grid)`, actual.count);
  if (!nearlyEqual(actual.step, expected.step))
    read.fail(`${path}.step`, `${expected.step} (from the grid)`, actual.step);
  if (!nearlyEqual(actual.start, expected.start)) {
    read.fail(`${path}.start`, `${expected.start} (from the grid)`, actual.start);
  }
}

/** The optional track: a source and one point (or null) per time, each inside the world. */
function readTrack(read: ManifestReader, track: Record<string, unknown>, timeCount: number): ManifestTrack {
  read.keys(track, "track", ["source", "points"]);
  const points = read.array(track.points, "track.points", timeCount, timeCount).map((entry, i) => {
    if (entry === null) return null;
    const path = `track.points[${i}]`;
    const point = read.object(entry, path);
    read.keys(point, path, ["longitude", "latitude"], ["maxWindMps", "pressureHpa", "ringPoints"]);
    const longitude = read.number(point.longitude, `${path}.longitude`);
    const latitude = read.number(point.latitude, `${path}.latitude`);
    if (longitude < -180 || longitude > 540) read.fail(`${path}.longitude`, "degrees in −180 … 540", longitude);
    if (Math.abs(latitude) > 90) read.fail(`${path}.latitude`, "degrees in −90 … 90", latitude);
    const optional = (key: "maxWindMps" | "pressureHpa" | "ringPoints") =>
      point[key] === undefined ? {} : { [key]: read.number(point[key], `${path}.${key}`) };
    return { longitude, latitude, ...optional("maxWindMps"), ...optional("pressureHpa"), ...optional("ringPoints") };
  });
  return { source: read.string(track.source, "track.source"), points };
}

function readProvenance(read: ManifestReader, provenance: Record<string, unknown>): Provenance {
  read.keys(provenance, "provenance", ["tool", "toolVersion", "created", "sources", "conversions", "options"]);
  const sources = read.array(provenance.sources, "provenance.sources", 0, 10_000).map((entry, i) => {
    const source = read.object(entry, `provenance.sources[${i}]`);
    return {
      file: read.string(source.file, `provenance.sources[${i}].file`),
      format: read.string(source.format, `provenance.sources[${i}].format`),
      variables: read.strings(source.variables, `provenance.sources[${i}].variables`, 10_000),
    };
  });
  return {
    tool: read.string(provenance.tool, "provenance.tool"),
    toolVersion: read.string(provenance.toolVersion, "provenance.toolVersion"),
    created: read.string(provenance.created, "provenance.created"),
    sources,
    conversions: read.strings(provenance.conversions, "provenance.conversions", 10_000),
    options: read.object(provenance.options, "provenance.options"),
  };
}
