// @ts-check
// writeTileSet: slabs in, a tile set folder out. It streams one slab (one
// variable at one time) at a time, so peak memory is about one slab, its
// coarsest levels and the few tiles compressing behind it (on libuv's thread
// pool, the second core's work), whatever the number of time steps.
import { mkdir, readFile, writeFile } from "node:fs/promises";
import { dirname, join, resolve } from "node:path";
import { DataError } from "../errors.js";
import { buildManifest, TILE_URL_TEMPLATE, tileUrl } from "./manifest.js";
import { prepareOutput } from "./output.js";
import { encodeTilePng, encodeTilePngAsync } from "./png.js";
import { downsample, extractTile, pyramidLevels, tileRanges, TILE_MAX_COLUMNS } from "./pyramid.js";
import { encodeMeasured, missingCodeFor, quantizationFor } from "./quantize.js";
import { checkWriterOptions } from "./writer-options.js";
import { SHARD_FILE, shardRecord, timeIndicesOf } from "./shard.js";

/**
 * @typedef {import("./manifest.js").Manifest} Manifest
 * @typedef {import("./manifest.js").Grid} Grid
 * @typedef {import("./manifest.js").VariableEntry} VariableEntry
 * @typedef {import("./manifest.js").Source} Source
 * @typedef {import("./pyramid.js").Level} Level
 * @typedef {import("./writer-options.js").VariableSpec} VariableSpec
 * @typedef {{
 *   outDir: string, force?: boolean, grid: Grid, times: string[], variables: VariableSpec[],
 *   readSlab: (variable: string, timeIndex: number) => Promise<Float32Array>,
 *   bits: 8 | 16,
 *   provenance: { sources: Source[], conversions: string[], options: Record<string, unknown> },
 *   onProgress?: (done: number, total: number) => void,
 *   signal?: AbortSignal,
 *   onSlab?: (variable: string, timeIndex: number, slab: Float32Array) => void,
 *   track?: () => import("../track/along-times.js").ManifestTrack | undefined,
 *   shard?: import("./shard.js").Shard,
 * }} WriteTileSetOptions
 * @typedef {{ manifest: Manifest, outDir: string, tileCount: number, bytesWritten: number,
 *   maxErrors: Record<string, number> }} WriteTileSetResult
 */

/**
 * Tiles of small slabs compressing on libuv's thread pool while the next ones are cut: on two cores, two keep the
 * second core busy.
 */
const COMPRESSIONS_IN_FLIGHT = 2;

/**
 * Slabs at least this large are compressed on the main thread, tile by tile, as each is cut (Node's zlib, still
 * native): compressing them behind the next cuts kept more garbage alive at once, and a global 0.25° NetCDF4 file
 * then peaked at 414–448 MB instead of 396–407 MB. Small slabs (a regional file's few tiles a step) gain most from the
 * overlap and cost little memory.
 */
const OVERLAP_MAX_SLAB_BYTES = 16 * 1024 * 1024;

/** Tiles are always written with the current template; the manifest records it. */
const LAYOUT = { tiles: { url: TILE_URL_TEMPLATE } };

/**
 * Writes a tile set: every variable at every time step, quantized to `bits`, as a quadtree pyramid of PNG tiles
 * plus manifest.json (docs/tiles.md). All of it goes into a temporary folder beside outDir that is renamed to outDir
 * at the end; on any error or abort the temporary folder is removed and outDir is left as it was.
 * @example
 * await writeTileSet({ outDir: "tiles", grid, times, variables: [{ name: "u", units: "m s-1", role: "u" }],
 *   readSlab: async (name, t) => slabs[name][t], bits: 16, provenance: { sources, conversions: [], options: {} } });
 * @param {WriteTileSetOptions} options readSlab returns nx × ny × nz values, index x + nx × (y + ny × z), y from the
 *   south, z from the lowest height, NaN = missing; it is called once per variable and time, in time order.
 *   onProgress is called after each tile with (tiles done, tiles in all). signal aborts between tiles. onSlab sees
 *   each slab as it is read (the track finder of --track auto); track gives the manifest's optional track once every
 *   slab is written. shard writes part I of N (`build --shard`): only its block of time steps (timeIndicesOf), with
 *   shard.json in place of manifest.json, for `merge` (merge.js).
 * @returns {Promise<WriteTileSetResult>} maxErrors: per variable, the worst |decoded − exact| over all tiles
 * @throws {import("../errors.js").UsageError} for wrong options or an --out that exists (without force), before any work
 * @throws {DataError} for a slab of the wrong size, all missing, or with infinite values
 */
export async function writeTileSet(options) {
  checkWriterOptions(options);
  options.signal?.throwIfAborted();
  const output = await prepareOutput(options.outDir, { force: options.force });
  try {
    const written = await writeInto(output.tmpDir, options);
    await output.commit();
    return { ...written, outDir: resolve(options.outDir) };
  } catch (error) {
    await output.abort();
    throw error;
  }
}

/**
 * @param {string} dir the temporary folder
 * @param {WriteTileSetOptions} options
 * @returns {Promise<Omit<WriteTileSetResult, "outDir">>}
 */
async function writeInto(dir, options) {
  const { grid, times, variables, bits } = options;
  const levels = pyramidLevels(grid);
  const tilesPerSlab = levels.reduce((sum, level) => sum + level.tilesX * level.tilesY, 0);
  const timeIndices = options.shard ? timeIndicesOf(options.shard, times.length) : times.map((_, t) => t);
  const sink = tileSink(dir, options.outDir, tilesPerSlab * timeIndices.length * variables.length, options.onProgress);
  const tiles = compressionQueue(sink.save, options.signal);
  /** @type {Record<string, VariableEntry>} */
  const entries = {};
  for (const variable of variables) entries[variable.name] = emptyEntry(variable, bits);
  // Slabs are cut in time order while their tiles compress behind (compressionQueue).
  try {
    for (const timeIndex of timeIndices) {
      for (const variable of variables) {
        options.signal?.throwIfAborted();
        const slab = await options.readSlab(variable.name, timeIndex);
        options.onSlab?.(variable.name, timeIndex, slab);
        const where = `variable ${variable.name} at time ${times[timeIndex]}`;
        const q = checkedQuantization(slab, grid, bits, sourceFileOf(options, variable.name), where);
        const entry = entries[variable.name];
        entry.quantization.push({ offset: q.offset, scale: q.scale });
        entry.min = Math.min(entry.min, q.min);
        entry.max = Math.max(entry.max, q.max);
        const slabError = await writeSlab(
          slab,
          q,
          { grid, levels, bits, signal: options.signal },
          (level, x, y) => tileUrl(LAYOUT, variable.name, timeIndex, level, x, y),
          tiles,
        );
        entry.maxError = Math.max(entry.maxError, slabError);
      }
    }
    await tiles.drain();
  } finally {
    await tiles.settle();
  }
  const provenance = await provenanceOf(options);
  const parts = { grid, times, variables: entries, levels, maxColumns: TILE_MAX_COLUMNS, provenance };
  const manifest = buildManifest({ ...parts, track: options.track?.() });
  const json = (/** @type {unknown} */ value) => new TextEncoder().encode(`${JSON.stringify(value, null, 2)}\n`);
  // Written last: a folder with manifest.json is a complete tile set (a part has shard.json instead).
  if (options.shard) {
    const record = shardRecord({ ...parts, shard: options.shard, timeIndices, track: manifest.track });
    await sink.save(SHARD_FILE, json(record), false);
  } else {
    await sink.save("manifest.json", json(manifest), false);
  }
  /** @type {Record<string, number>} */
  const maxErrors = {};
  for (const [name, entry] of Object.entries(entries)) maxErrors[name] = entry.maxError;
  return { manifest, tileCount: sink.count(), bytesWritten: sink.bytes(), maxErrors };
}

/**
 * Cuts every tile of every level of one slab into the compression queue and returns the worst quantization error
 * over those levels. The coarse levels are computed from the slab one at a time and dropped once cut.
 * @param {Float32Array} slab
 * @param {import("./quantize.js").Quantization} q the slab's quantization, used for all its levels
 * @param {{ grid: Grid, levels: Level[], bits: 8 | 16, signal?: AbortSignal }} context
 * @param {(level: number, x: number, y: number) => string} urlOf
 * @param {ReturnType<typeof compressionQueue>} tiles where the tiles go to be compressed and saved
 * @returns {Promise<number>}
 */
async function writeSlab(slab, q, context, urlOf, tiles) {
  const { grid, levels, bits } = context;
  const nz = grid.heights.length;
  let worstError = 0;
  for (const [levelIndex, level] of levels.entries()) {
    const { values, nx, ny } = downsample(slab, grid.longitude.count, grid.latitude.count, nz, level.factor);
    for (const range of tileRanges(level)) {
      context.signal?.throwIfAborted();
      const samples = extractTile(values, nx, ny, nz, range.x0, range.y0, range.width, range.height);
      // The tiles cover the level once, so the worst error over them is the level's.
      const { codes, maxError } = encodeMeasured(samples, q, bits);
      worstError = Math.max(worstError, maxError);
      const image = { width: range.width, height: range.height * nz, codes };
      await tiles.add(urlOf(levelIndex, range.x, range.y), image, slab.byteLength < OVERLAP_MAX_SLAB_BYTES);
    }
  }
  return worstError;
}

/**
 * Tiles on their way to disk, saved in the order they came: those of small slabs each compressed on libuv's thread
 * pool (encodeTilePngAsync) while the writer cuts the next ones, from this slab or the next (`add` waits only when
 * COMPRESSIONS_IN_FLIGHT tiles are compressing), those of large ones compressed at once; `drain` saves the rest; `settle` waits out any still running after
 * a failure, so none outlives the write. `signal` aborts between tiles, as the cutting does.
 * @param {(url: string, bytes: Uint8Array, isTile: boolean) => Promise<void>} save
 * @param {AbortSignal | undefined} signal
 */
function compressionQueue(save, signal) {
  /** @type {Promise<{ url: string, png: Uint8Array }>[]} */
  const compressing = [];
  const saveOldest = async () => {
    const { url, png } = await /** @type {Promise<{ url: string, png: Uint8Array }>} */ (compressing.shift());
    signal?.throwIfAborted();
    await save(url, png, true);
  };
  const drain = async () => {
    while (compressing.length > 0) await saveOldest();
  };
  return {
    /**
     * @param {string} url @param {import("./png.js").TileCodes} image
     * @param {boolean} overlap compress on the thread pool behind the next cuts, else here and now
     */
    async add(url, image, overlap) {
      if (!overlap) {
        await drain();
        signal?.throwIfAborted();
        await save(url, encodeTilePng(image), true);
        return;
      }
      compressing.push(encodeTilePngAsync(image).then((png) => ({ url, png })));
      if (compressing.length >= COMPRESSIONS_IN_FLIGHT) await saveOldest();
    },
    drain,
    async settle() {
      await Promise.allSettled(compressing);
    },
  };
}

/**
 * Writes files under dir, creating folders once each, and counts tiles and bytes.
 * @param {string} dir
 * @param {string} outDir the --out the user named, for errors
 * @param {number} totalTiles
 * @param {((done: number, total: number) => void) | undefined} onProgress
 */
function tileSink(dir, outDir, totalTiles, onProgress) {
  const madeFolders = new Set();
  let tiles = 0;
  let bytes = 0;
  return {
    count: () => tiles,
    bytes: () => bytes,
    /** @param {string} url @param {Uint8Array} content @param {boolean} isTile */
    async save(url, content, isTile) {
      const path = join(dir, url);
      const folder = dirname(path);
      try {
        if (!madeFolders.has(folder)) await mkdir(folder, { recursive: true });
        madeFolders.add(folder);
        await writeFile(path, content);
      } catch (error) {
        throw writeFailure(outDir, url, error);
      }
      bytes += content.length;
      if (!isTile) return;
      tiles++;
      onProgress?.(tiles, totalTiles);
    },
  };
}

/** What the system said, in words, for the errors a disk gives. */
const WRITE_ERRORS = /** @type {Record<string, string>} */ ({
  ENOSPC: "no space left on the device",
  EDQUOT: "disk quota exceeded",
  EROFS: "the file system is read-only",
  EACCES: "permission denied",
  EPERM: "operation not permitted",
  EIO: "input/output error",
  EMFILE: "too many open files",
});

/**
 * A failed write as a one-line error naming the output (the temporary folder is then removed by the caller).
 * @param {string} outDir
 * @param {string} url
 * @param {unknown} error
 */
function writeFailure(outDir, url, error) {
  const code = error && typeof error === "object" && "code" in error ? String(error.code) : "";
  const what = WRITE_ERRORS[code];
  if (!what) return error;
  return new DataError(outDir, `could not write ${url} of the tile set: ${what} (${code}); nothing was written`, {
    cause: error,
  });
}

/**
 * The slab's quantization, after checking the slab is usable.
 * @param {Float32Array} slab
 * @param {Grid} grid
 * @param {8 | 16} bits
 * @param {string} file the source file for error messages
 * @param {string} where "variable … at time …"
 * @returns {import("./quantize.js").Quantization}
 * @throws {DataError}
 */
function checkedQuantization(slab, grid, bits, file, where) {
  const expected = grid.longitude.count * grid.latitude.count * grid.heights.length;
  if (!(slab instanceof Float32Array) || slab.length !== expected) {
    const got = slab instanceof Float32Array ? `${slab.length} values` : "no Float32Array";
    throw new DataError(file, `${where}: read ${got}, expected ${expected} (longitude × latitude × levels)`);
  }
  const q = quantizationFor(slab, bits);
  if (q.validCount === 0) throw new DataError(file, `${where}: all values missing`);
  if (!Number.isFinite(q.min) || !Number.isFinite(q.max)) {
    throw new DataError(file, `${where}: holds infinite values (only NaN marks missing data)`);
  }
  return q;
}

/**
 * @param {VariableSpec} variable
 * @param {8 | 16} bits
 * @returns {VariableEntry}
 */
function emptyEntry(variable, bits) {
  return {
    role: variable.role,
    units: variable.units,
    longName: variable.longName ?? variable.name,
    ...(variable.standardName === undefined ? {} : { standardName: variable.standardName }),
    bits,
    missingCode: missingCodeFor(bits),
    quantization: [],
    maxError: 0,
    min: Infinity,
    max: -Infinity,
  };
}

/**
 * The source file a variable came from, for error messages; the first source when none lists it.
 * @param {WriteTileSetOptions} options
 * @param {string} name
 */
function sourceFileOf(options, name) {
  const sources = options.provenance.sources;
  const source = sources.find((candidate) => candidate.variables.includes(name)) ?? sources[0];
  return source ? source.file : `readSlab("${name}")`;
}

/**
 * @param {WriteTileSetOptions} options
 * @returns {Promise<import("./manifest.js").Provenance>}
 */
async function provenanceOf(options) {
  const pkg = JSON.parse(await readFile(new URL("../../package.json", import.meta.url), "utf8"));
  return {
    tool: "typhoon-tiles",
    toolVersion: String(pkg.version),
    created: new Date().toISOString().replace(/\.\d+Z$/, "Z"),
    sources: options.provenance.sources,
    conversions: options.provenance.conversions,
    // bits last: the manifest records what was written, whatever the caller's options said.
    options: { ...options.provenance.options, bits: options.bits },
  };
}
