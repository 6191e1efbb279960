// @ts-check
// openField: from NetCDF paths and build options to the normalised field the
// tile writer consumes (grid, times, variables, readSlab). Slabs are read one
// time step at a time and only the last one of each variable is kept, so peak
// memory is about one time step of the variables read, whatever the file size.
import { DataError } from "../errors.js";
import { textAttribute } from "./coordinates.js";
import { catalogue, resolveVariables } from "./catalogue.js";
import { planGrid } from "./grid-plan.js";
import { OMEGA_CONVERSION, isPressureTendency, omegaToW } from "./omega.js";
import { readPlannedSlab } from "./slab.js";
import { resampleSlab, resampledAxis } from "./resample.js";
import { temporalReader, targetTimes } from "./temporal.js";
import { isoFromMs } from "./time.js";

/** @typedef {import("./types.js").NetCDFFile} NetCDFFile */
/** @typedef {import("./types.js").FieldVariable} FieldVariable */
/** @typedef {import("./types.js").Grid} Grid */
/** @typedef {import("./types.js").Provenance} Provenance */
/** @typedef {import("./catalogue.js").Entry} Entry */
/** @typedef {import("./catalogue.js").RoleOverrides} RoleOverrides */

/**
 * @typedef {import("./grid-plan.js").GridOptions & {
 *   resolutionDeg?: number,
 *   timeStepHours?: number,
 *   vars?: string[],
 *   roles?: RoleOverrides,
 * }} FieldOptions
 */

/**
 * @typedef {object} FieldDependencies
 * @property {(path: string) => Promise<NetCDFFile>} openNetCDF
 * @property {(file: NetCDFFile) => Record<string, string>} detectRoles
 */

/**
 * @typedef {object} Field
 * @property {Grid} grid
 * @property {string[]} times ISO-8601 UTC
 * @property {FieldVariable[]} variables
 * @property {(variable: string | { name: string }, timeIndex: number) => Promise<Float32Array>} readSlab
 *   nx × ny × nz, index x + nx·(y + ny·z), NaN = missing
 * @property {Provenance} provenance
 * @property {() => Promise<void>} close
 */

/**
 * A tiled variable and how to produce its slab at a source time index.
 * @typedef {{ meta: FieldVariable, entry?: Entry, derive?: "speed", omega?: boolean }} Source
 */

/**
 * Opens the input files and prepares the normalised field.
 * @param {string[]} paths NetCDF files; variables may be spread over them
 * @param {FieldOptions} options
 * @param {FieldDependencies} deps the reader (data-tools/readers/) and its role detection
 * @returns {Promise<Field>}
 * @example
 * const field = await openField(["uwnd.nc", "vwnd.nc"], { bbox: { west: 170, south: 0, east: -170, north: 30 } }, deps);
 * const u0 = await field.readSlab("u", 0);
 */
export async function openField(paths, options, deps) {
  /** @type {NetCDFFile[]} */
  const files = [];
  const close = async () => {
    for (const file of files) await file.close();
  };
  try {
    for (const path of paths) files.push(await deps.openNetCDF(path));
    return await prepare(files, options, deps, close);
  } catch (error) {
    await close();
    throw error;
  }
}

/**
 * @param {NetCDFFile[]} files
 * @param {FieldOptions} options
 * @param {FieldDependencies} deps
 * @param {() => Promise<void>} close
 * @returns {Promise<Field>}
 */
async function prepare(files, options, deps, close) {
  const names = files.map((file) => file.path).join(", ");
  const entries = catalogue(files, deps.detectRoles);
  const resolved = resolveVariables(entries, options.roles ?? {}, options.vars ?? [], names);
  const sources = describeSources(resolved);
  const read = [resolved.u, resolved.v, resolved.w, resolved.speed, ...resolved.scalars, resolved.z].filter(
    (entry) => entry !== undefined,
  );
  const unique = [...new Set(read)];
  const plan = await planGrid(resolved.u, unique.slice(1), resolved.z, options);
  const conversions = [...plan.conversions];
  if (sources.some((source) => source.omega)) {
    if (!plan.pressuresHpa) {
      throw new DataError(
        names,
        `"${resolved.w?.variable.name}" is omega (Pa s-1) but the levels are not pressure levels`,
      );
    }
    conversions.push(OMEGA_CONVERSION);
  }
  if (!resolved.speed) conversions.push("speed: derived as hypot(u, v)");
  let grid = plan.grid;
  if (options.resolutionDeg !== undefined) {
    const step = options.resolutionDeg;
    grid = {
      ...grid,
      longitude: resampledAxis(grid.longitude, step, "longitude"),
      latitude: resampledAxis(grid.latitude, step, "latitude"),
    };
    conversions.push(`horizontal: resampled bilinearly to ${step}° (missing cells left out of the weights)`);
  }
  const readStored = storedReader(sources, plan, grid);
  let timesMs = plan.timesMs;
  let readTimed = readStored;
  if (options.timeStepHours !== undefined) {
    timesMs = targetTimes(plan.timesMs, options.timeStepHours);
    readTimed = temporalReader(plan.timesMs, timesMs, readStored);
    conversions.push(
      `time: linear interpolation to ${options.timeStepHours} h steps (Eq. 13) between the source steps`,
    );
  }
  const readSlab = lastSlabCache(sources, timesMs.length, async (source, timeIndex, read) => {
    if (source.derive !== "speed") return readTimed(source.meta.name, timeIndex);
    // From the u and v as tiled (resampled, interpolated), so that speed = |(u, v)| holds in the tiles too.
    const u = await read("u", timeIndex);
    const v = await read("v", timeIndex);
    const speed = new Float32Array(u.length);
    // sqrt(u² + v²) in float64: exact to float32 for any wind (Math.hypot's overflow guard costs 3× here).
    for (let index = 0; index < speed.length; index++) {
      const east = u[index];
      const north = v[index];
      speed[index] = Math.sqrt(east * east + north * north);
    }
    return speed;
  });
  return {
    grid,
    times: timesMs.map(isoFromMs),
    variables: sources.map((source) => source.meta),
    readSlab: (variable, timeIndex) => readSlab(typeof variable === "string" ? variable : variable.name, timeIndex),
    provenance: { sources: provenanceSources(files, unique), conversions, options: plainOptions(options) },
    close,
  };
}

/**
 * The tiled variables: u, v, speed (read or derived), w and the scalars. Speed
 * comes right after u and v so that, when it is derived, the two can be let go
 * before w is read (see lastSlabCache).
 * @param {import("./catalogue.js").Resolved} resolved
 * @returns {Source[]}
 */
function describeSources(resolved) {
  /** @type {(entry: Entry, role: FieldVariable["role"], name: string) => FieldVariable} */
  const meta = (entry, role, name) => {
    const longName = textAttribute(entry.variable, "long_name");
    const standardName = textAttribute(entry.variable, "standard_name");
    return {
      name,
      role,
      units: textAttribute(entry.variable, "units") ?? "",
      ...(longName ? { longName } : {}),
      ...(standardName ? { standardName } : {}),
    };
  };
  /** @type {Source[]} */
  const sources = [
    { meta: meta(resolved.u, "u", "u"), entry: resolved.u },
    { meta: meta(resolved.v, "v", "v"), entry: resolved.v },
  ];
  if (resolved.speed) {
    sources.push({ meta: meta(resolved.speed, "speed", "speed"), entry: resolved.speed });
  } else {
    const units = sources[0].meta.units;
    sources.push({
      meta: { name: "speed", role: "speed", units, longName: "wind speed", standardName: "wind_speed" },
      derive: "speed",
    });
  }
  if (resolved.w) {
    const omega = resolved.w.role === "omega" || isPressureTendency(textAttribute(resolved.w.variable, "units"));
    const base = meta(resolved.w, "w", "w");
    const converted = {
      name: "w",
      role: /** @type {const} */ ("w"),
      units: "m s-1",
      longName: "upward air velocity",
      standardName: "upward_air_velocity",
    };
    sources.push({ meta: omega ? converted : base, entry: resolved.w, omega });
  }
  for (const entry of resolved.scalars) sources.push({ meta: meta(entry, "scalar", entry.variable.name), entry });
  return sources;
}

/**
 * Reads, converts and resamples the slab of a stored variable at a selected source time.
 * @param {Source[]} sources
 * @param {import("./grid-plan.js").GridPlan} plan
 * @param {Grid} grid the output grid (after resampling)
 * @returns {(name: string, timeIndex: number) => Promise<Float32Array>}
 */
function storedReader(sources, plan, grid) {
  const byName = new Map(sources.map((source) => [source.meta.name, source]));
  return async (name, timeIndex) => {
    const entry = /** @type {Entry} */ (byName.get(name)?.entry);
    let slab = await readPlannedSlab(plan.planFor(entry), plan.timeIndices[timeIndex]);
    checkHasValues(slab, entry, plan.timesMs[timeIndex]);
    if (byName.get(name)?.omega) omegaToW(slab, /** @type {number[]} */ (plan.pressuresHpa));
    if (grid !== plan.grid) slab = resampleSlab(slab, plan.grid, grid);
    return slab;
  };
}

/**
 * Checks the arguments of readSlab and keeps the u and v slabs of the current
 * time step, so that those read for the u and v tiles serve the derived speed
 * too, and lets them go once speed is made. Nothing else is kept: memory stays
 * about three slabs (u, v and speed), whatever the number of variables.
 * @param {Source[]} sources
 * @param {number} timeCount
 * @param {(source: Source, timeIndex: number, read: (name: string, timeIndex: number) => Promise<Float32Array>) => Promise<Float32Array>} produce
 * @returns {(name: string, timeIndex: number) => Promise<Float32Array>}
 */
function lastSlabCache(sources, timeCount, produce) {
  /** @type {Map<string, { timeIndex: number, slab: Float32Array }>} */
  const last = new Map();
  const byName = new Map(sources.map((source) => [source.meta.name, source]));
  const kept = new Set(sources.some((source) => source.derive === "speed") ? ["u", "v"] : []);
  /** @type {(name: string, timeIndex: number) => Promise<Float32Array>} */
  const read = async (name, timeIndex) => {
    const source = byName.get(name);
    if (!source) throw new RangeError(`readSlab: no variable "${name}" (have ${[...byName.keys()].join(", ")})`);
    if (!(Number.isInteger(timeIndex) && timeIndex >= 0 && timeIndex < timeCount)) {
      throw new RangeError(`readSlab: time index ${timeIndex} outside 0…${timeCount - 1}`);
    }
    const cached = last.get(name);
    if (cached && cached.timeIndex === timeIndex) return cached.slab;
    for (const [key, entry] of last) if (entry.timeIndex !== timeIndex) last.delete(key);
    const slab = await produce(source, timeIndex, read);
    if (kept.has(name)) last.set(name, { timeIndex, slab });
    // Speed is the only reader of the kept slabs: after it, nothing holds them.
    if (source.derive === "speed") last.clear();
    return slab;
  };
  return read;
}

/**
 * @param {Float32Array} slab
 * @param {Entry} entry
 * @param {number} timeMs
 */
function checkHasValues(slab, entry, timeMs) {
  for (let index = 0; index < slab.length; index++) if (!Number.isNaN(slab[index])) return;
  throw new DataError(
    entry.file.path,
    `"${entry.variable.name}" has no valid value at ${isoFromMs(timeMs)} in the selected domain (all values missing)`,
  );
}

/**
 * @param {NetCDFFile[]} files
 * @param {Entry[]} read the entries that are read
 * @returns {Provenance["sources"]}
 */
function provenanceSources(files, read) {
  return files.map((file) => ({
    file: file.path,
    format: file.format,
    variables: read.filter((entry) => entry.file === file).map((entry) => entry.variable.name),
  }));
}

/**
 * The options as JSON-friendly data for the manifest (no functions, no undefined).
 * @param {FieldOptions} options
 * @returns {Record<string, unknown>}
 */
function plainOptions(options) {
  return JSON.parse(JSON.stringify(options));
}
