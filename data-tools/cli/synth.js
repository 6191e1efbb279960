// @ts-check
// typhoon-tiles synth: writes the embedded sample, a synthetic Super Typhoon
// Hato (2017), as an ERA5-like NetCDF file.
import { existsSync, statSync } from "node:fs";
import { dirname } from "node:path";
import { UsageError } from "../errors.js";
import { SAMPLE_DEFAULTS, writeSample } from "../synth/sample.js";
import { SHARED_FLAGS, formatHelp, parseArgs } from "./args.js";

const COMMAND = "synth";
const FORMATS = /** @type {const} */ (["netcdf3", "netcdf3-64bit", "netcdf4"]);
const FORMAT_NAMES = { netcdf3: "NetCDF3 classic", "netcdf3-64bit": "NetCDF3 64-bit offset", netcdf4: "netCDF-4" };
const MIN_RESOLUTION_DEG = 0.01;
const MAX_RESOLUTION_DEG = 5;
const MAX_TIMES = 10_000;
const HOUR_MS = 3_600_000;

/** @param {number} timeMs */
const isoHour = (timeMs) => new Date(timeMs).toISOString().slice(0, 16) + "Z";

/** @type {Record<string, import("./args.js").FlagSpec>} */
const FLAGS = {
  out: { type: "string", description: "the NetCDF file to write (required)", valueName: "FILE.nc" },
  bbox: {
    type: "string",
    description: "domain, degrees east and north",
    valueName: "W,S,E,N",
    default: Object.values(SAMPLE_DEFAULTS.bbox).join(","),
  },
  resolution: {
    type: "number",
    description: "grid spacing, degrees",
    valueName: "DEG",
    default: SAMPLE_DEFAULTS.resolutionDeg,
  },
  levels: {
    type: "string",
    description: "pressure levels, hPa",
    valueName: "P1,P2,...",
    default: SAMPLE_DEFAULTS.levelsHpa.join(","),
  },
  start: {
    type: "string",
    description: "first time (UTC unless it names a zone)",
    valueName: "ISO",
    default: isoHour(SAMPLE_DEFAULTS.startMs),
  },
  end: {
    type: "string",
    description: "last time (UTC unless it names a zone)",
    valueName: "ISO",
    default: isoHour(SAMPLE_DEFAULTS.endMs),
  },
  step: { type: "number", description: "hours between times", valueName: "HOURS", default: SAMPLE_DEFAULTS.stepHours },
  format: { type: "string", description: FORMATS.join(" | "), valueName: "FORMAT", default: SAMPLE_DEFAULTS.format },
  packing: {
    type: "string",
    description: "float (float32) | int16 (scale_factor/add_offset, as the CDS's legacy NetCDF)",
    valueName: "PACKING",
    default: "float",
  },
  deflate: {
    type: "number",
    description:
      "netcdf4 only: zlib level 1–9 of each field's chunk (one per field and time, as the CDS writes), 0 none",
    valueName: "LEVEL",
    default: 0,
  },
  force: SHARED_FLAGS.force,
};

/** @param {string} message */
const usageError = (message) => new UsageError(`${COMMAND}: ${message}`);

/** @param {string} raw */
function parseBbox(raw) {
  const parts = raw.split(",").map((part) => Number(part.trim()));
  if (parts.length !== 4 || parts.some((part) => !Number.isFinite(part))) {
    throw usageError(`--bbox must be four numbers W,S,E,N, got "${raw}"`);
  }
  const [westDeg, southDeg, eastDeg, northDeg] = parts;
  if (southDeg < -90 || northDeg > 90 || southDeg >= northDeg) {
    throw usageError(`--bbox needs -90 <= S < N <= 90, got S=${southDeg} N=${northDeg}`);
  }
  if (westDeg < -180 || eastDeg > 360 || westDeg >= eastDeg || eastDeg - westDeg > 360) {
    throw usageError(`--bbox needs W < E within -180..360 and at most 360° apart, got W=${westDeg} E=${eastDeg}`);
  }
  return { westDeg, southDeg, eastDeg, northDeg };
}

/**
 * @param {number} resolutionDeg
 * @param {{ westDeg: number, southDeg: number, eastDeg: number, northDeg: number }} bbox
 */
function checkResolution(resolutionDeg, bbox) {
  if (!(resolutionDeg >= MIN_RESOLUTION_DEG && resolutionDeg <= MAX_RESOLUTION_DEG)) {
    throw usageError(
      `--resolution must be between ${MIN_RESOLUTION_DEG} and ${MAX_RESOLUTION_DEG} degrees, got ${resolutionDeg}`,
    );
  }
  const smallestSpanDeg = Math.min(bbox.eastDeg - bbox.westDeg, bbox.northDeg - bbox.southDeg);
  if (resolutionDeg > smallestSpanDeg) {
    throw usageError(
      `--resolution ${resolutionDeg}° is wider than the --bbox (${smallestSpanDeg}° across); the grid needs 2 points per axis`,
    );
  }
}

/** @param {string} raw */
function parseLevels(raw) {
  const levels = raw.split(",").map((part) => Number(part.trim()));
  for (const level of levels) {
    if (!Number.isInteger(level) || level < 1 || level > 1100) {
      throw usageError(`--levels must be whole hPa between 1 and 1100, got "${raw}"`);
    }
  }
  if (new Set(levels).size !== levels.length) throw usageError(`--levels has a level twice: "${raw}"`);
  return levels;
}

/**
 * @param {string} raw
 * @param {string} flag
 */
function parseTime(raw, flag) {
  // Date.parse reads a date-time without a zone as local time; the tool's times are UTC.
  const timeMs = Date.parse(/T\d\d:\d\d(:\d\d(\.\d+)?)?$/.test(raw) ? `${raw}Z` : raw);
  if (!Number.isFinite(timeMs))
    throw usageError(`--${flag} must be an ISO 8601 time such as 2017-08-23T03:00Z, got "${raw}"`);
  if (timeMs % HOUR_MS !== 0)
    throw usageError(`--${flag} must be on a whole hour (the file stores whole hours), got "${raw}"`);
  return timeMs;
}

/**
 * Reads and checks every option; throws a UsageError naming the first bad one.
 * @param {Record<string, any>} values from parseArgs
 */
function sampleOptions(values) {
  if (typeof values.out !== "string" || values.out === "") throw usageError("--out FILE.nc is required");
  if (!FORMATS.includes(values.format))
    throw usageError(`--format must be one of ${FORMATS.join(", ")}, got "${values.format}"`);
  if (values.packing !== "float" && values.packing !== "int16")
    throw usageError(`--packing must be float or int16, got "${values.packing}"`);
  if (!(Number.isInteger(values.deflate) && values.deflate >= 0 && values.deflate <= 9))
    throw usageError(`--deflate must be a whole number from 0 to 9, got ${values.deflate}`);
  if (values.deflate > 0 && values.format !== "netcdf4")
    throw usageError(`--deflate needs --format netcdf4 (NetCDF3 has no compression), got --format ${values.format}`);
  const bbox = parseBbox(values.bbox);
  checkResolution(values.resolution, bbox);
  const startMs = parseTime(values.start, "start");
  const endMs = parseTime(values.end, "end");
  if (endMs < startMs) throw usageError(`--end ${values.end} is before --start ${values.start}`);
  const stepHours = values.step;
  if (!(Number.isInteger(stepHours) && stepHours > 0))
    throw usageError(`--step must be a whole number of hours > 0, got ${stepHours}`);
  if ((endMs - startMs) / (stepHours * HOUR_MS) >= MAX_TIMES) {
    throw usageError(`--start/--end/--step give more than ${MAX_TIMES} times; use a larger --step`);
  }
  const directory = dirname(values.out);
  if (!existsSync(directory) || !statSync(directory).isDirectory())
    throw usageError(`--out: folder ${directory} does not exist`);
  if (existsSync(values.out) && !values.force)
    throw usageError(`--out ${values.out} exists; pass --force to overwrite it`);
  return {
    bbox,
    resolutionDeg: values.resolution,
    levelsHpa: parseLevels(values.levels),
    startMs,
    endMs,
    stepHours,
    format: /** @type {import("../synth/sample.js").SampleFormat} */ (values.format),
    packing: /** @type {"float" | "int16"} */ (values.packing),
    deflateLevel: values.deflate,
  };
}

/**
 * Runs `typhoon-tiles synth`: writes the sample and prints one summary line.
 * @example await run(["--out", "hato.nc", "--levels", "850,500"])
 * @param {string[]} argv the arguments after "synth"
 */
export async function run(argv) {
  const { positional, values } = parseArgs(argv, FLAGS, COMMAND);
  if (values.help) {
    console.log(formatHelp("typhoon-tiles synth --out FILE.nc [options]", FLAGS));
    return;
  }
  if (positional.length > 0) throw usageError(`unexpected argument "${positional[0]}" (the output goes in --out)`);
  const options = sampleOptions(values);
  const grid = await writeSample(values.out, { ...options, history: ["typhoon-tiles synth", ...argv].join(" ") });
  const megabytes = (statSync(values.out).size / 1e6).toFixed(1);
  const dims = `time ${grid.timesMs.length} × level ${grid.levelsHpa.length} × latitude ${grid.latitudesDeg.length} × longitude ${grid.longitudesDeg.length}`;
  console.log(`wrote ${values.out} (${megabytes} MB, ${FORMAT_NAMES[options.format]}): ${dims}`);
}
