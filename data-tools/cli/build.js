// @ts-check
// typhoon-tiles build INPUT... --out DIR: NetCDF files or Zarr stores in, a texture tile set out.
// Opening and normalising the data is data-tools/dataset/, writing the tiles
// data-tools/tiles/; this file reads the flags, wires Ctrl-C to an abort, shows
// progress and prints the one summary line.
import { stat } from "node:fs/promises";
import { basename, isAbsolute, relative, resolve, sep } from "node:path";
import { UsageError } from "../errors.js";
import { openField } from "../dataset/field.js";
import { parseBbox, parseLevels, parseSelect, parseTimeRange, parseVars } from "../dataset/options.js";
import { openNetCDF } from "../readers/open.js";
import { detectRoles } from "../readers/roles.js";
import { writeTileSet } from "../tiles/writer.js";
import { SHARED_FLAGS, formatHelp, parseArgs } from "./args.js";
import { createProgress } from "./progress.js";
import { planTrack } from "../track/track-option.js";
import { parseShard } from "../tiles/shard.js";
import { isRemote } from "../readers/zarr-store.js";

const USAGE = "typhoon-tiles build INPUT... --out DIR [options]   (NetCDF or GRIB2 files, Zarr folders or URLs)";

/** @type {Record<string, import("./args.js").FlagSpec>} */
const FLAGS = {
  out: { type: "string", valueName: "DIR", description: "tile set folder to write (required)" },
  force: SHARED_FLAGS.force,
  bbox: { type: "string", valueName: "W,S,E,N", description: "crop, degrees; W > E crosses 180° (170,0,-170,30)" },
  time: { type: "string", valueName: "START/END", description: "ISO UTC time range, inclusive" },
  levels: {
    type: "string",
    valueName: "LIST",
    description: "vertical levels to keep, in the file's units (1000,850,500)",
  },
  "max-height": { type: "number", valueName: "M", description: "keep the levels up to this height, metres" },
  resolution: { type: "number", valueName: "DEG", description: "resample the horizontal grid to this step, degrees" },
  precision: { type: "number", valueName: "8|16", description: "bits per sample", default: 16 },
  "time-step": { type: "number", valueName: "HOURS", description: "interpolate linearly in time to this interval" },
  vars: { type: "string", valueName: "LIST", description: "further variables to tile (u, v, w, speed always)" },
  select: { type: "string", valueName: "DIM=I,...", description: "index along an extra dimension (number=0)" },
  u: { type: "string", valueName: "NAME", description: "the eastward wind variable (default: detected)" },
  v: { type: "string", valueName: "NAME", description: "the northward wind variable (default: detected)" },
  w: { type: "string", valueName: "NAME", description: "the vertical velocity, m s-1 or omega Pa s-1" },
  speed: { type: "string", valueName: "NAME", description: "the wind speed (default: detected, else hypot(u, v))" },
  z: { type: "string", valueName: "NAME", description: "geopotential or its height, for level heights" },
  track: {
    type: "string",
    valueName: "auto|FILE",
    description: "the storm's track in the manifest: found in the wind, or a best track (IBTrACS, ATCF, CSV)",
  },
  "track-level": { type: "number", valueName: "LEVEL", description: "with --track auto: the level, file units" },
  "track-storm": { type: "string", valueName: "ID", description: "the storm of an IBTrACS file (SID, NAME:SEASON)" },
  shard: {
    type: "string",
    valueName: "I/N",
    description: "write part I of N (a block of the time steps) for typhoon-tiles merge",
  },
  provenance: {
    type: "string",
    valueName: "names|full",
    description: "source files in the manifest: relative to here, else the name alone; full: absolute paths",
    default: "names",
  },
};

/**
 * What build depends on, replaceable in tests.
 * @typedef {object} BuildDependencies
 * @property {import("../dataset/field.js").FieldDependencies["openNetCDF"]} openNetCDF
 * @property {import("../dataset/field.js").FieldDependencies["detectRoles"]} detectRoles
 * @property {typeof writeTileSet} writeTileSet
 * @property {(path: string) => Promise<number>} fileSize bytes, for the input rate
 * @property {{ write: (text: string) => unknown }} stdout the summary line
 * @property {import("./progress.js").ProgressStream} stderr the progress bar (drawn only on a TTY)
 * @property {{ on: (event: "SIGINT" | "SIGTERM", listener: () => void) => unknown, off: (event: "SIGINT" | "SIGTERM", listener: () => void) => unknown }} signals
 *   where SIGINT and SIGTERM arrive (process)
 */

/** @type {BuildDependencies} */
const DEFAULTS = {
  openNetCDF,
  detectRoles,
  writeTileSet,
  fileSize: async (path) => (await stat(path)).size,
  stdout: process.stdout,
  stderr: process.stderr,
  signals: process,
};

/**
 * Parses the arguments of `build` into the input paths, the flags, the openField options and the bits.
 * @param {string[]} argv the arguments after "build"
 * @throws {UsageError} for an unknown flag or an impossible value
 */
export function parseBuildArgs(argv) {
  const { positional, values } = parseArgs(argv, FLAGS, "build");
  const shard = values.shard === undefined ? undefined : parseShard(String(values.shard));
  return { positional, values, shard, ...fieldOptions(values) };
}

/**
 * The openField options and bits from parsed flags.
 * @param {Record<string, any>} values
 */
function fieldOptions(values) {
  if (values.provenance !== "names" && values.provenance !== "full") {
    throw new UsageError(`build: --provenance must be names or full, got ${values.provenance}`);
  }
  if (values.precision !== 8 && values.precision !== 16) {
    throw new UsageError(`build: --precision must be 8 or 16, got ${values.precision}`);
  }
  for (const flag of ["resolution", "time-step"]) {
    if (values[flag] !== undefined && !(values[flag] > 0)) {
      throw new UsageError(`build: --${flag} must be a positive number, got ${values[flag]}`);
    }
  }
  if (values["max-height"] !== undefined && !(values["max-height"] >= 0)) {
    throw new UsageError(`build: --max-height must be 0 or more metres, got ${values["max-height"]}`);
  }
  /** @type {import("../dataset/field.js").FieldOptions} */
  const options = {
    bbox: values.bbox === undefined ? undefined : parseBbox(values.bbox),
    timeRange: values.time === undefined ? undefined : parseTimeRange(values.time),
    levels: values.levels === undefined ? undefined : parseLevels(values.levels),
    maxHeightM: values["max-height"],
    resolutionDeg: values.resolution,
    timeStepHours: values["time-step"],
    vars: values.vars === undefined ? [] : parseVars(values.vars),
    select: values.select === undefined ? {} : parseSelect(values.select),
    roles: { u: values.u, v: values.v, w: values.w, speed: values.speed, z: values.z },
  };
  return { options, bits: /** @type {8 | 16} */ (values.precision) };
}

/**
 * Runs `typhoon-tiles build`.
 * @param {string[]} argv the arguments after "build"
 * @param {Partial<BuildDependencies>} [overrides] for tests
 * @returns {Promise<void>}
 * @throws {UsageError | import("../errors.js").DataError} bad flags or bad data, one line each
 */
export async function run(argv, overrides = {}) {
  const deps = { ...DEFAULTS, ...overrides };
  const { positional, values, options, bits, shard } = parseBuildArgs(argv);
  if (values.help) {
    deps.stdout.write(`${formatHelp(USAGE, FLAGS)}\n`);
    return;
  }
  if (positional.length === 0) throw new UsageError(`build: no input file given (usage: ${USAGE})`);
  if (values.out === undefined) throw new UsageError("build: --out DIR is required (the tile set folder to write)");
  for (const flag of ["track-level", "track-storm"]) {
    if (values[flag] !== undefined && values.track === undefined) {
      throw new UsageError(`build: --${flag} goes with --track (auto or a track file)`);
    }
  }
  const controller = new AbortController();
  /** @param {string} name */
  const interrupt = (name) => {
    const error = Object.assign(new Error(`interrupted by ${name}`), { name: "AbortError", code: "ABORT_ERR" });
    controller.abort(error);
  };
  const onInt = () => interrupt("SIGINT");
  const onTerm = () => interrupt("SIGTERM");
  deps.signals.on("SIGINT", onInt);
  deps.signals.on("SIGTERM", onTerm);
  const startMs = Date.now();
  /** @type {import("../dataset/types.js").NetCDFFile[]} */
  const opened = [];
  const openInput = async (/** @type {string} */ path) => {
    const file = await deps.openNetCDF(path);
    opened.push(file);
    return file;
  };
  // A Zarr store is read in part: its input is the bytes fetched, shown as they arrive.
  const fetchedBytes = () => opened.reduce((sum, file) => sum + (file.bytesRead?.() ?? 0), 0);
  const detail = () => {
    if (!opened.some((file) => file.bytesRead)) return "";
    const megabytes = fetchedBytes() / 1e6;
    return `${megabytes.toFixed(1)} MB read (${(megabytes / Math.max((Date.now() - startMs) / 1000, 0.001)).toFixed(1)} MB/s)`;
  };
  const progress = createProgress(deps.stderr, "tiles", Date.now, detail);
  /** @type {Awaited<ReturnType<typeof openField>> | undefined} */
  let field;
  try {
    field = await openField(positional, options, { ...deps, openNetCDF: openInput });
    const track =
      values.track === undefined
        ? undefined
        : await planTrack({ track: values.track, level: values["track-level"], storm: values["track-storm"] }, field);
    const result = await deps.writeTileSet({
      outDir: values.out,
      force: values.force === true,
      grid: field.grid,
      times: field.times,
      variables: field.variables,
      readSlab: field.readSlab,
      bits,
      provenance: {
        ...field.provenance,
        sources: field.provenance.sources.map((source) => ({
          ...source,
          file:
            values.provenance === "full" && !isRemote(source.file) ? resolve(source.file) : publishedName(source.file),
        })),
        options: {
          ...field.provenance.options,
          bits,
          ...(values.track === undefined ? {} : { track: values.track === "auto" ? "auto" : basename(values.track) }),
        },
      },
      onProgress: progress.update,
      signal: controller.signal,
      onSlab: track?.onSlab,
      track: track?.track,
      shard,
    });
    progress.finish();
    const sizes = await Promise.all(
      opened.map((file) => (file.bytesRead ? file.bytesRead() : deps.fileSize(file.path))),
    );
    const inputBytes = sizes.reduce((a, b) => a + b, 0);
    const part = shard === undefined ? "" : ` (part ${shard.index} of ${shard.count}, for typhoon-tiles merge)`;
    deps.stdout.write(`${summaryLine(result, field.variables, inputBytes, Date.now() - startMs)}${part}\n`);
  } catch (error) {
    progress.finish();
    throw controller.signal.aborted ? controller.signal.reason : error;
  } finally {
    deps.signals.off("SIGINT", onInt);
    deps.signals.off("SIGTERM", onTerm);
    await field?.close();
  }
}

/**
 * A source file as a published manifest names it: relative to the working directory where it lies under it, else
 * its name alone, so that no absolute path of the building machine (a home folder, a user name) goes on the web.
 * @param {string} file as the user named it
 */
export function publishedName(file) {
  if (isRemote(file)) return publicUrl(file);
  const within = relative(process.cwd(), resolve(file));
  if (within !== "" && !within.startsWith("..") && !isAbsolute(within)) return within.split(sep).join("/");
  return basename(file);
}

/**
 * A store's URL as a manifest may publish it: without credentials or a query (a presigned URL's signature).
 * @param {string} url
 */
function publicUrl(url) {
  const parsed = new URL(url);
  parsed.username = "";
  parsed.password = "";
  parsed.search = "";
  parsed.hash = "";
  return parsed.href;
}

/**
 * "wrote tiles/: 96 tiles, 1.2 MB in 0.8 s (input 0.3 MB, 0.4 MB/s); worst quantization error: u 0.00031 m s-1, …"
 * @param {{ outDir: string, tileCount: number, bytesWritten: number, maxErrors: Record<string, number> }} result
 * @param {import("../dataset/types.js").FieldVariable[]} variables
 * @param {number} inputBytes
 * @param {number} elapsedMs
 */
export function summaryLine(result, variables, inputBytes, elapsedMs) {
  const seconds = Math.max(elapsedMs, 1) / 1000;
  const mb = (/** @type {number} */ bytes) => (bytes / 1e6).toFixed(1);
  const errors = variables
    .map((variable) => `${variable.name} ${result.maxErrors[variable.name].toPrecision(2)} ${variable.units}`.trimEnd())
    .join(", ");
  return (
    `wrote ${result.outDir}: ${result.tileCount} tiles, ${mb(result.bytesWritten)} MB in ${seconds.toFixed(1)} s ` +
    `(input ${mb(inputBytes)} MB, ${(inputBytes / 1e6 / seconds).toFixed(1)} MB/s); ` +
    `worst quantization error: ${errors}`
  );
}
