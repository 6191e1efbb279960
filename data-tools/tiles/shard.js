// @ts-check
// Builds that shard across machines (`typhoon-tiles build … --shard I/N`, then `typhoon-tiles merge`): which time
// steps a part writes, and the part's record, shard.json, in place of manifest.json. Quantization is per variable
// and time step, so a part's tiles are exactly the single build's tiles of its steps; the record keeps what the
// manifest needs of those steps (quantization, extremes, errors, track points) so that merge can write the manifest
// a single build would have written. A folder with shard.json and no manifest.json is not a tile set: no reader
// loads a part by mistake.
import { readFile } from "node:fs/promises";
import { join } from "node:path";
import { DataError, UsageError } from "../errors.js";

/** The `format` of shard.json. */
export const SHARD_FORMAT = "cesium-typhoon-tiles-shard";
export const SHARD_FORMAT_VERSION = 1;
export const SHARD_FILE = "shard.json";

/**
 * @typedef {{ index: number, count: number }} Shard one-based index of count parts
 * @typedef {import("./manifest.js").Grid} Grid
 * @typedef {import("./manifest.js").VariableEntry} VariableEntry
 * @typedef {import("./manifest.js").Provenance} Provenance
 * @typedef {import("./manifest.js").ManifestTrack} ManifestTrack
 * @typedef {import("./pyramid.js").Level} Level
 * @typedef {{ format: string, version: number, shard: Shard, timeIndices: number[], grid: Grid, times: string[],
 *   variables: Record<string, Omit<VariableEntry, "quantization"> & { quantization: Array<{ offset: number,
 *   scale: number } | null> }>, levels: Level[], maxColumns: number, provenance: Provenance,
 *   track?: ManifestTrack }} ShardRecord quantization and track points are null at the steps of other parts
 */

/**
 * "I/N" of --shard: part I (1-based) of N.
 * @param {string} text
 * @returns {Shard}
 * @throws {UsageError}
 */
export function parseShard(text) {
  const match = /^(\d+)\/(\d+)$/.exec(text.trim());
  const index = match ? Number(match[1]) : NaN;
  const count = match ? Number(match[2]) : NaN;
  if (!(count >= 1 && index >= 1 && index <= count && count <= 10_000)) {
    throw new UsageError(
      `build: --shard must be I/N with 1 ≤ I ≤ N ≤ 10000 (2/4: the second of four parts), got ${text}`,
    );
  }
  return { index, count };
}

/**
 * The time indices part `shard` writes of `timeCount`: a contiguous block, the blocks of all parts covering every
 * step once and differing in size by at most one.
 * @param {Shard} shard
 * @param {number} timeCount
 * @returns {number[]}
 * @throws {UsageError} when there are fewer time steps than parts (a part would write nothing)
 */
export function timeIndicesOf(shard, timeCount) {
  if (shard.count > timeCount) {
    throw new UsageError(
      `build: --shard ${shard.index}/${shard.count}: the data has ${timeCount} time step${timeCount === 1 ? "" : "s"}, ` +
        `fewer than ${shard.count} parts; use at most ${timeCount}`,
    );
  }
  const start = Math.floor(((shard.index - 1) * timeCount) / shard.count);
  const end = Math.floor((shard.index * timeCount) / shard.count);
  return Array.from({ length: end - start }, (_, i) => start + i);
}

/**
 * The record of one part: the manifest's parts, its own steps' quantization and track points filled, the others null.
 * @param {{ shard: Shard, timeIndices: number[], grid: Grid, times: string[], variables: Record<string, VariableEntry>,
 *   levels: Level[], maxColumns: number, provenance: Provenance, track?: ManifestTrack }} parts variables'
 *   quantization holds one entry per step of timeIndices, in order
 * @returns {ShardRecord}
 */
export function shardRecord(parts) {
  /** @type {ShardRecord["variables"]} */
  const variables = {};
  for (const [name, entry] of Object.entries(parts.variables)) {
    /** @type {Array<{ offset: number, scale: number } | null>} */
    const quantization = parts.times.map(() => null);
    parts.timeIndices.forEach((t, i) => (quantization[t] = entry.quantization[i]));
    variables[name] = { ...entry, quantization };
  }
  const mine = new Set(parts.timeIndices);
  return {
    format: SHARD_FORMAT,
    version: SHARD_FORMAT_VERSION,
    shard: parts.shard,
    timeIndices: parts.timeIndices,
    grid: parts.grid,
    times: parts.times,
    variables,
    levels: parts.levels,
    maxColumns: parts.maxColumns,
    provenance: parts.provenance,
    ...(parts.track === undefined
      ? {}
      : {
          track: {
            source: parts.track.source,
            points: parts.track.points.map((point, t) => (mine.has(t) ? point : null)),
          },
        }),
  };
}

/**
 * Reads `<dir>/shard.json`.
 * @param {string} dir a part's folder
 * @returns {Promise<ShardRecord>}
 * @throws {DataError} naming the file: missing (with a hint when dir is a whole tile set), not JSON, another format
 */
export async function readShardRecord(dir) {
  const path = join(dir, SHARD_FILE);
  let text;
  try {
    text = await readFile(path, "utf8");
  } catch (error) {
    const whole = await readFile(join(dir, "manifest.json")).then(
      () => true,
      () => false,
    );
    throw new DataError(
      path,
      whole
        ? "is missing: this is a whole tile set, not a part of one (build parts with --shard I/N)"
        : `cannot be read (${/** @type {Error} */ (error).message}); is ${dir} a part built with --shard?`,
      { cause: error },
    );
  }
  /** @type {any} */
  let json;
  try {
    json = JSON.parse(text);
  } catch (error) {
    throw new DataError(path, `is not valid JSON (${/** @type {Error} */ (error).message})`, { cause: error });
  }
  if (json?.format !== SHARD_FORMAT || json.version !== SHARD_FORMAT_VERSION) {
    throw new DataError(
      path,
      `is not a part this tool reads (format ${JSON.stringify(json?.format)} version ${json?.version}, ` +
        `expected ${SHARD_FORMAT} version ${SHARD_FORMAT_VERSION})`,
    );
  }
  const count = json.shard?.count;
  const index = json.shard?.index;
  if (!Number.isInteger(count) || !Number.isInteger(index) || index < 1 || index > count) {
    throw new DataError(
      path,
      `shard must be { index, count } with 1 ≤ index ≤ count, got ${JSON.stringify(json.shard)}`,
    );
  }
  checkRecordShape(json, path);
  return json;
}

/**
 * The keys merge reads, with their types: a record edited by hand or cut short fails here, naming the key, rather
 * than inside merge.
 * @param {any} json
 * @param {string} path
 */
function checkRecordShape(json, path) {
  const fail = (/** @type {string} */ what) => {
    throw new DataError(path, what);
  };
  if (!Array.isArray(json.times) || json.times.some((/** @type {unknown} */ t) => typeof t !== "string")) {
    fail("times must be an array of ISO times");
  }
  const count = json.times.length;
  const indices = json.timeIndices;
  if (
    !Array.isArray(indices) ||
    indices.some((/** @type {number} */ t) => !Number.isInteger(t) || t < 0 || t >= count)
  ) {
    fail(`timeIndices must be an array of time indices in [0, ${count - 1}]`);
  }
  if (typeof json.grid !== "object" || json.grid === null || !Array.isArray(json.levels)) fail("lacks grid or levels");
  if (typeof json.provenance !== "object" || json.provenance === null) fail("lacks provenance");
  if (typeof json.variables !== "object" || json.variables === null || Object.keys(json.variables).length === 0) {
    fail("variables must name at least one variable");
  }
  for (const [name, entry] of Object.entries(json.variables)) {
    const v = /** @type {any} */ (entry);
    const q = v?.quantization;
    if (!Array.isArray(q) || q.length !== count) fail(`variables.${name}.quantization must hold one entry per time`);
    for (const t of indices) {
      if (!(Number.isFinite(q[t]?.offset) && Number.isFinite(q[t]?.scale))) {
        fail(`variables.${name}.quantization[${t}] must be { offset, scale } (time step ${t} is this part's)`);
      }
    }
    for (const key of ["min", "max", "maxError"]) {
      if (!Number.isFinite(v[key])) fail(`variables.${name}.${key} must be a number`);
    }
  }
  if (json.track !== undefined && (!Array.isArray(json.track?.points) || json.track.points.length !== count)) {
    fail("track.points must hold one entry per time");
  }
}
