// @ts-check
// manifest.json of a tile set: built by the writer, checked by the Node
// reader. docs/tiles.md is the contract and docs/manifest.schema.json its
// machine-readable form; the browser reader in lib/data/ reads the same file.
import { DataError } from "../errors.js";

/** The `format` value of every tile set manifest. */
export const TILE_FORMAT = "cesium-typhoon-tiles";
/** The format version this code writes and reads. */
export const TILE_FORMAT_VERSION = 1;
/** Where a tile lies, relative to manifest.json. */
export const TILE_URL_TEMPLATE = "{variable}/{time}/{level}/{x}_{y}.png";

/** The roles a variable can play. */
export const ROLES = ["u", "v", "w", "speed", "scalar"];
/** Where grid.heights came from. */
export const HEIGHT_SOURCES = ["geopotential", "standard-atmosphere", "height", "single-level"];

/**
 * @typedef {import("./pyramid.js").Axis} Axis
 * @typedef {import("./pyramid.js").Level} Level
 * @typedef {"u" | "v" | "w" | "speed" | "scalar"} Role
 * @typedef {{ longitude: Axis, latitude: Axis, heights: number[],
 *   vertical: { name: string, units: string, values: number[], heightSource: string } }} Grid
 *   heights in metres, strictly ascending; vertical.values the original level values in the same order
 * @typedef {{ role: Role, units: string, longName: string, standardName?: string, bits: 8 | 16, missingCode: number,
 *   quantization: Array<{ offset: number, scale: number }>, maxError: number, min: number, max: number }} VariableEntry
 * @typedef {{ file: string, format: string, variables: string[] }} Source
 * @typedef {{ tool: string, toolVersion: string, created: string, sources: Source[], conversions: string[],
 *   options: Record<string, unknown> }} Provenance
 * @typedef {import("../track/along-times.js").ManifestTrack} ManifestTrack
 * @typedef {{ format: string, version: number, grid: Grid, times: string[], variables: Record<string, VariableEntry>,
 *   tiles: { url: string, maxColumns: number, levels: Level[] }, provenance: Provenance, track?: ManifestTrack }} Manifest
 */

/**
 * Assembles a manifest with its keys in the documented order; `track` only where there is one.
 * @param {{ grid: Grid, times: string[], variables: Record<string, VariableEntry>, levels: Level[], maxColumns: number,
 *   provenance: Provenance, track?: ManifestTrack }} parts
 * @returns {Manifest}
 */
export function buildManifest(parts) {
  return {
    format: TILE_FORMAT,
    version: TILE_FORMAT_VERSION,
    grid: parts.grid,
    times: parts.times,
    variables: parts.variables,
    tiles: { url: TILE_URL_TEMPLATE, maxColumns: parts.maxColumns, levels: parts.levels },
    provenance: parts.provenance,
    ...(parts.track === undefined ? {} : { track: parts.track }),
  };
}

/**
 * The path of one tile relative to manifest.json, from the manifest's URL template.
 * @example tileUrl(manifest, "u", 0, 2, 1, 0) // → "u/0/2/1_0.png"
 * @param {{ tiles: { url: string } }} manifest
 * @param {string} variable
 * @param {number} timeIndex
 * @param {number} level LOD level index, 0 = coarsest
 * @param {number} x tile column
 * @param {number} y tile row, 0 = southmost
 * @returns {string}
 */
export function tileUrl(manifest, variable, timeIndex, level, x, y) {
  /** @type {Record<string, string>} */
  const parts = { variable, time: String(timeIndex), level: String(level), x: String(x), y: String(y) };
  return manifest.tiles.url.replace(/\{(variable|time|level|x|y)\}/g, (_, key) => parts[key]);
}

/**
 * Checks that parsed JSON is a manifest this code can read: format, version, every key a reader needs and its type.
 * @param {unknown} json
 * @param {string} where the manifest file, for error messages
 * @returns {Manifest}
 * @throws {DataError} naming the file and the first key at fault
 */
export function validateManifest(json, where) {
  const check = checker(where);
  const top = check.object(json, "manifest");
  if (top.format !== TILE_FORMAT) {
    throw new DataError(where, `format is ${JSON.stringify(top.format)}, expected "${TILE_FORMAT}"`);
  }
  if (top.version !== TILE_FORMAT_VERSION) {
    throw new DataError(where, `version ${JSON.stringify(top.version)} is not supported (this reader reads version 1)`);
  }
  for (const key of ["grid", "times", "variables", "tiles", "provenance"]) check.has(top, key, "manifest");
  const grid = check.object(top.grid, "grid");
  check.axis(grid.longitude, "grid.longitude");
  check.axis(grid.latitude, "grid.latitude");
  const heights = check.numbers(grid.heights, "grid.heights");
  const vertical = check.object(grid.vertical, "grid.vertical");
  check.string(vertical.name, "grid.vertical.name");
  check.string(vertical.units, "grid.vertical.units");
  check.oneOf(vertical.heightSource, HEIGHT_SOURCES, "grid.vertical.heightSource");
  if (check.numbers(vertical.values, "grid.vertical.values").length !== heights.length) {
    throw new DataError(where, "grid.vertical.values and grid.heights differ in length");
  }
  const times = check.array(top.times, "times");
  times.forEach((time, i) => check.string(time, `times[${i}]`));
  const variables = check.object(top.variables, "variables");
  for (const [name, entry] of Object.entries(variables)) checkVariable(check, entry, times.length, `variables.${name}`);
  const tiles = check.object(top.tiles, "tiles");
  check.string(tiles.url, "tiles.url");
  check.integer(tiles.maxColumns, "tiles.maxColumns");
  check.array(tiles.levels, "tiles.levels").forEach((level, i) => checkLevel(check, level, `tiles.levels[${i}]`));
  const provenance = check.object(top.provenance, "provenance");
  for (const key of ["tool", "toolVersion", "created"]) check.string(provenance[key], `provenance.${key}`);
  check.array(provenance.sources, "provenance.sources");
  check.array(provenance.conversions, "provenance.conversions");
  if (top.track !== undefined) checkTrack(check, top.track, times.length);
  return /** @type {Manifest} */ (json);
}

/**
 * @param {ReturnType<typeof checker>} check
 * @param {unknown} value
 * @param {number} timeCount
 * @param {string} path
 */
function checkVariable(check, value, timeCount, path) {
  const entry = check.object(value, path);
  check.oneOf(entry.role, ROLES, `${path}.role`);
  check.string(entry.units, `${path}.units`);
  const bits = check.oneOf(entry.bits, [8, 16], `${path}.bits`);
  if (entry.missingCode !== 2 ** Number(bits) - 1) check.fail(`${path}.missingCode`, `is not 2^bits − 1`);
  const quantization = check.array(entry.quantization, `${path}.quantization`);
  if (quantization.length !== timeCount)
    check.fail(`${path}.quantization`, `has ${quantization.length} entries for ${timeCount} times`);
  quantization.forEach((q, i) => {
    const step = check.object(q, `${path}.quantization[${i}]`);
    check.number(step.offset, `${path}.quantization[${i}].offset`);
    check.number(step.scale, `${path}.quantization[${i}].scale`);
  });
  for (const key of ["maxError", "min", "max"]) check.number(entry[key], `${path}.${key}`);
}

/**
 * @param {ReturnType<typeof checker>} check
 * @param {unknown} value
 * @param {number} timeCount
 */
function checkTrack(check, value, timeCount) {
  const track = check.object(value, "track");
  check.string(track.source, "track.source");
  const points = check.array(track.points, "track.points");
  if (points.length !== timeCount) check.fail("track.points", `has ${points.length} entries for ${timeCount} times`);
  points.forEach((point, i) => {
    if (point === null) return;
    const p = check.object(point, `track.points[${i}]`);
    check.number(p.longitude, `track.points[${i}].longitude`);
    check.number(p.latitude, `track.points[${i}].latitude`);
  });
}

/**
 * @param {ReturnType<typeof checker>} check
 * @param {unknown} value
 * @param {string} path
 */
function checkLevel(check, value, path) {
  const level = check.object(value, path);
  check.axis(level.longitude, `${path}.longitude`);
  check.axis(level.latitude, `${path}.latitude`);
  check.integer(level.tilesX, `${path}.tilesX`);
  check.integer(level.tilesY, `${path}.tilesY`);
}

/**
 * Type checks that throw one DataError naming the file and the key path.
 * @param {string} where
 */
function checker(where) {
  /** @param {string} path @param {string} problem @returns {never} */
  const fail = (path, problem) => {
    throw new DataError(where, `${path} ${problem}`);
  };
  /** @param {unknown} value @param {string} path @returns {Record<string, unknown>} */
  const object = (value, path) =>
    typeof value === "object" && value !== null && !Array.isArray(value)
      ? /** @type {Record<string, unknown>} */ (value)
      : fail(path, "is not an object");
  /** @param {unknown} value @param {string} path @returns {unknown[]} */
  const array = (value, path) => (Array.isArray(value) ? value : fail(path, "is not an array"));
  /** @param {unknown} value @param {string} path @returns {number} */
  const number = (value, path) =>
    typeof value === "number" && Number.isFinite(value) ? value : fail(path, "is not a finite number");
  /** @param {unknown} value @param {string} path @returns {number} */
  const integer = (value, path) =>
    Number.isInteger(value) && Number(value) > 0 ? Number(value) : fail(path, "is not a positive integer");
  /** @param {unknown} value @param {string} path @returns {string} */
  const string = (value, path) => (typeof value === "string" ? value : fail(path, "is not a string"));
  return {
    fail,
    object,
    array,
    number,
    integer,
    string,
    /** @param {unknown} value @param {string} path */
    numbers: (value, path) => array(value, path).map((item, i) => number(item, `${path}[${i}]`)),
    /** @param {unknown} value @param {unknown[]} allowed @param {string} path */
    oneOf: (value, allowed, path) =>
      allowed.includes(value)
        ? value
        : fail(path, `is ${JSON.stringify(value)}, expected one of ${allowed.join(", ")}`),
    /** @param {Record<string, unknown>} value @param {string} key @param {string} path */
    has: (value, key, path) => (key in value ? value[key] : fail(path, `has no "${key}" key`)),
    /** @param {unknown} value @param {string} path */
    axis: (value, path) => {
      const axis = object(value, path);
      number(axis.start, `${path}.start`);
      number(axis.step, `${path}.step`);
      integer(axis.count, `${path}.count`);
    },
  };
}
