// @ts-check
// The Node reader of tile sets: what the tests, and anyone checking a tile
// set by script, use to get values back. It decodes exactly as docs/tiles.md
// tells any other decoder to.
import { readFile } from "node:fs/promises";
import { join } from "node:path";
import { DataError } from "../errors.js";
import { tileUrl, validateManifest } from "./manifest.js";
import { decodeTilePng } from "./png.js";
import { decodeCodes } from "./quantize.js";

/**
 * @typedef {import("./manifest.js").Manifest} Manifest
 * @typedef {{ level: number, x: number, y: number }} TileAddress LOD level (0 = coarsest), tile column, tile row (0 = south)
 * @typedef {{ values: Float32Array, width: number, height: number, depth: number }} TileValues
 *   values index i + width × (j + height × k): column i from the west, row j from the south, vertical level k from
 *   the lowest; NaN = missing
 */

/**
 * Reads and checks `<tileSetDir>/manifest.json`.
 * @param {string} tileSetDir
 * @returns {Promise<Manifest>}
 * @throws {DataError} when it is missing, not JSON, of another format or version, or lacks a key
 */
export async function readManifest(tileSetDir) {
  const path = join(tileSetDir, "manifest.json");
  /** @type {string} */
  let text;
  try {
    text = await readFile(path, "utf8");
  } catch (error) {
    throw new DataError(path, `cannot be read (${describe(error)}); is ${tileSetDir} a tile set?`, { cause: error });
  }
  /** @type {unknown} */
  let json;
  try {
    json = JSON.parse(text);
  } catch (error) {
    throw new DataError(path, `is not valid JSON (${describe(error)})`, { cause: error });
  }
  return validateManifest(json, path);
}

/**
 * Decodes one tile to values. Reads manifest.json on every call (a few kB); O(tile size).
 * @example const { values, width, height, depth } = await readTile("tiles", "u", 0, { level: 0, x: 0, y: 0 });
 * @param {string} tileSetDir the folder holding manifest.json
 * @param {string} variable
 * @param {number} timeIndex index into manifest.times
 * @param {TileAddress} tile
 * @returns {Promise<TileValues>} depth = the number of vertical levels
 * @throws {DataError} for an unknown variable, time, level or tile, a missing tile file, or a PNG that does not
 *   match the manifest (size, bit depth)
 */
export async function readTile(tileSetDir, variable, timeIndex, tile) {
  const manifest = await readManifest(tileSetDir);
  const entry = Object.hasOwn(manifest.variables, variable) ? manifest.variables[variable] : undefined;
  if (!entry) {
    const names = Object.keys(manifest.variables).join(", ");
    throw new DataError(tileSetDir, `has no variable "${variable}" (it has ${names})`);
  }
  const timeCount = manifest.times.length;
  if (!isIndexBelow(timeIndex, timeCount)) {
    throw new DataError(
      tileSetDir,
      `time index ${timeIndex} is out of range; the tile set has times 0…${timeCount - 1}`,
    );
  }
  const range = tileRange(manifest, tile, tileSetDir);
  const path = join(tileSetDir, tileUrl(manifest, variable, timeIndex, tile.level, tile.x, tile.y));
  /** @type {Uint8Array} */
  let bytes;
  try {
    bytes = await readFile(path);
  } catch (error) {
    throw new DataError(path, `tile missing (${describe(error)})`, { cause: error });
  }
  const image = decodeTilePng(bytes, path);
  const depth = manifest.grid.heights.length;
  if (image.width !== range.width || image.height !== range.height * depth) {
    throw new DataError(
      path,
      `is ${image.width} × ${image.height} pixels, expected ${range.width} × ${range.height * depth} ` +
        `(${range.width} columns, ${range.height} rows × ${depth} levels)`,
    );
  }
  if (image.bits !== entry.bits) throw new DataError(path, `is ${image.bits}-bit, the manifest says ${entry.bits}`);
  const values = decodeCodes(image.codes, entry.quantization[timeIndex], entry.bits);
  return { values, width: range.width, height: range.height, depth };
}

/**
 * The columns and rows a tile covers, after checking it exists in the pyramid.
 * @param {Manifest} manifest
 * @param {TileAddress} tile
 * @param {string} where
 * @returns {{ width: number, height: number }}
 */
function tileRange(manifest, tile, where) {
  const levels = manifest.tiles.levels;
  if (!isIndexBelow(tile.level, levels.length)) {
    throw new DataError(where, `level ${tile.level} is out of range; the tile set has levels 0…${levels.length - 1}`);
  }
  const level = levels[tile.level];
  if (!isIndexBelow(tile.x, level.tilesX) || !isIndexBelow(tile.y, level.tilesY)) {
    throw new DataError(
      where,
      `tile ${tile.x}_${tile.y} is out of range; level ${tile.level} has ${level.tilesX} × ${level.tilesY} tiles`,
    );
  }
  const size = manifest.tiles.maxColumns;
  return {
    width: Math.min(size, level.longitude.count - tile.x * size),
    height: Math.min(size, level.latitude.count - tile.y * size),
  };
}

/**
 * @param {number} index
 * @param {number} count
 */
function isIndexBelow(index, count) {
  return Number.isInteger(index) && index >= 0 && index < count;
}

/** @param {unknown} error */
function describe(error) {
  const code = /** @type {NodeJS.ErrnoException} */ (error)?.code;
  return code ?? (error instanceof Error ? error.message : String(error));
}
