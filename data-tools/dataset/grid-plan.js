// @ts-check
// The output grid of a build: the horizontal crop, the time steps and the
// vertical levels, worked out on the u variable and checked against every
// other variable read (they must share the grid; files are not regridded).
import { DataError, UsageError } from "../errors.js";
import {
  classifyDimension,
  dimensionLayout,
  findVariable,
  textAttribute,
  scalarVerticalCoordinateOf,
  verticalKind,
} from "./coordinates.js";
import { selectLatitude, selectLongitude } from "./horizontal.js";
import { readPlannedSlab } from "./slab.js";
import { cfTimesToMs, selectTimeRange } from "./time.js";
import { chooseLevels, geopotentialHeightsM, pressureToHeightM, singleLevelHeightM } from "./vertical.js";

/** @typedef {import("./catalogue.js").Entry} Entry */
/** @typedef {import("./coordinates.js").DimensionLayout} DimensionLayout */
/** @typedef {import("./slab.js").SlabPlan} SlabPlan */
/** @typedef {import("./types.js").Grid} Grid */
/** @typedef {import("./horizontal.js").Bbox} Bbox */

/**
 * @typedef {object} GridOptions
 * @property {Bbox} [bbox]
 * @property {{ startMs: number, endMs: number }} [timeRange]
 * @property {number[]} [levels] level values in the file's vertical units
 * @property {number} [maxHeightM]
 * @property {Record<string, number>} [select] index along each extra dimension
 */

/**
 * @typedef {object} GridPlan
 * @property {Grid} grid before any resampling
 * @property {number[]} timesMs the selected source times
 * @property {number[]} timeIndices their stored indices
 * @property {number[] | undefined} pressuresHpa pressure of each output level, on pressure levels
 * @property {(entry: Entry) => SlabPlan} planFor the slab plan of a variable on this grid
 * @property {string[]} conversions provenance notes
 */

/**
 * The name and values of the coordinate along one axis of a variable.
 * @param {Entry} entry
 * @param {number} dimension index in the variable's dimensions
 */
async function coordinate(entry, dimension) {
  const name = entry.variable.dimensions[dimension];
  const variable = findVariable(entry.file, name);
  if (!variable || variable.dimensions.length !== 1) {
    throw new DataError(entry.file.path, `dimension "${name}" of "${entry.variable.name}" has no coordinate variable`);
  }
  return { name, variable, values: await entry.file.readCoordinate(name) };
}

/**
 * The times of a variable in epoch ms: its time dimension, or a scalar time variable of its file.
 * @param {Entry} entry
 * @param {DimensionLayout} layout
 */
async function entryTimesMs(entry, layout) {
  const { file } = entry;
  if (layout.time !== -1) {
    const time = await coordinate(entry, layout.time);
    const units = textAttribute(time.variable, "units") ?? "";
    return cfTimesToMs(time.values, units, textAttribute(time.variable, "calendar"), file.path, time.name);
  }
  const scalar = file.variables.find(
    (variable) => variable.dimensions.length === 0 && classifyDimension(file, variable.name) === "time",
  );
  if (!scalar)
    throw new DataError(file.path, `"${entry.variable.name}" has no time dimension and the file no time variable`);
  const units = textAttribute(scalar, "units") ?? "";
  return cfTimesToMs(
    await file.readCoordinate(scalar.name),
    units,
    textAttribute(scalar, "calendar"),
    file.path,
    scalar.name,
  );
}

/**
 * Refuses a variable whose coordinate differs from u's.
 * @param {ArrayLike<number>} expected u's values
 * @param {ArrayLike<number>} actual
 * @param {Entry} reference
 * @param {Entry} entry
 * @param {string} what
 */
function checkSame(expected, actual, reference, entry, what) {
  const same =
    expected.length === actual.length &&
    Array.from(expected).every(
      (value, index) => Math.abs(value - actual[index]) <= 1e-6 * Math.max(1, Math.abs(value)),
    );
  if (!same) {
    throw new DataError(
      `${entry.file.path}, ${reference.file.path}`,
      `"${entry.variable.name}" and "${reference.variable.name}" are on different grids (${what} differs); ` +
        `files are not regridded`,
    );
  }
}

/**
 * All coordinates of a variable that the grid depends on.
 * @param {Entry} entry
 * @param {DimensionLayout} layout
 */
async function entryCoordinates(entry, layout) {
  return {
    longitude: await coordinate(entry, layout.longitude),
    latitude: await coordinate(entry, layout.latitude),
    vertical: layout.vertical === -1 ? undefined : await coordinate(entry, layout.vertical),
    timesMs: await entryTimesMs(entry, layout),
  };
}

/**
 * The index to read along each extra dimension of a variable.
 * @param {Entry} entry
 * @param {DimensionLayout} layout
 * @param {Record<string, number>} select
 */
function extraIndices(entry, layout, select) {
  /** @type {Record<string, number>} */
  const chosen = {};
  for (const extra of layout.extra) {
    const index = select[extra.name] ?? (extra.size === 1 ? 0 : undefined);
    if (index === undefined) {
      throw new DataError(
        entry.file.path,
        `"${entry.variable.name}" has an extra dimension "${extra.name}" of size ${extra.size}; ` +
          `pick one index with --select ${extra.name}=INDEX (0…${extra.size - 1})`,
      );
    }
    if (!Number.isInteger(index) || index < 0 || index >= extra.size) {
      throw new UsageError(`build: --select ${extra.name}=${index} is out of range (0…${extra.size - 1})`);
    }
    chosen[extra.name] = index;
  }
  return chosen;
}

/**
 * Works out the output grid.
 * @param {Entry} reference the u variable
 * @param {Entry[]} others every other variable that will be read (v, w, speed, scalars, geopotential)
 * @param {Entry | undefined} geopotential for heights on pressure levels
 * @param {GridOptions} options
 * @returns {Promise<GridPlan>}
 */
export async function planGrid(reference, others, geopotential, options) {
  const select = options.select ?? {};
  const layouts = new Map([reference, ...others].map((entry) => [entry, dimensionLayout(entry.file, entry.variable)]));
  const layoutOf = (/** @type {Entry} */ entry) => /** @type {DimensionLayout} */ (layouts.get(entry));
  const base = await entryCoordinates(reference, layoutOf(reference));
  for (const entry of others) {
    const own = await entryCoordinates(entry, layoutOf(entry));
    checkSame(base.longitude.values, own.longitude.values, reference, entry, "longitude");
    checkSame(base.latitude.values, own.latitude.values, reference, entry, "latitude");
    checkSame(base.vertical?.values ?? [], own.vertical?.values ?? [], reference, entry, "vertical levels");
    checkSame(base.timesMs, own.timesMs, reference, entry, "time");
  }
  const known = new Set([...layouts.values()].flatMap((layout) => layout.extra.map((extra) => extra.name)));
  for (const name of Object.keys(select)) {
    if (!known.has(name)) throw new UsageError(`build: --select ${name}: no variable read has a dimension "${name}"`);
  }
  const file = reference.file.path;
  const longitude = selectLongitude(base.longitude.values, options.bbox, file, base.longitude.name);
  const latitude = selectLatitude(base.latitude.values, options.bbox, file, base.latitude.name);
  const { first, count } = selectTimeRange(base.timesMs, options.timeRange, file);
  const timeIndices = Array.from({ length: count }, (_, index) => first + index);
  const extraIndex = new Map([...layouts].map(([entry, layout]) => [entry, extraIndices(entry, layout, select)]));
  /** @type {(entry: Entry, levels: number[]) => SlabPlan} */
  const plan = (entry, levels) => ({
    file: entry.file,
    variable: entry.variable,
    layout: layoutOf(entry),
    columns: longitude.indices,
    rows: latitude.indices,
    levels,
    extraIndex: /** @type {Record<string, number>} */ (extraIndex.get(entry)),
  });
  const vertical = await planVertical(base.vertical, reference, geopotential, options, (entry, levels) =>
    readPlannedSlab(plan(entry, levels), timeIndices[0]),
  );
  const notes = [longitude.conversion, latitude.conversion, ...vertical.conversions];
  return {
    grid: { longitude: longitude.axis, latitude: latitude.axis, heights: vertical.heights, vertical: vertical.axis },
    timesMs: timeIndices.map((index) => base.timesMs[index]),
    timeIndices,
    pressuresHpa: vertical.pressuresHpa,
    planFor: (entry) => plan(entry, vertical.levels),
    conversions: /** @type {string[]} */ (notes.filter(Boolean)),
  };
}

/**
 * The value of the variable's CF scalar vertical coordinate (coordinates.js), or undefined without one.
 * @param {Entry} entry
 */
async function scalarVerticalCoordinate(entry) {
  const scalar = scalarVerticalCoordinateOf(entry.file, entry.variable);
  if (scalar === undefined) return undefined;
  const [value] = await entry.file.read(scalar.name);
  if (!Number.isFinite(value)) {
    throw new DataError(entry.file.path, `scalar coordinate "${scalar.name}" of "${entry.variable.name}" has no value`);
  }
  return { ...scalar, value: Number(value) };
}

/**
 * The one level of a variable on a scalar vertical coordinate: its height from the standard atmosphere (a
 * pressure; a single-level file has no geopotential on that level) or its value (a height).
 * @param {{ name: string, value: number, kind: import("./coordinates.js").VerticalKind }} scalar
 * @param {import("./vertical.js").LevelSelection} selection
 * @param {string} file
 */
function scalarLevel(scalar, selection, file) {
  const { name, value, kind } = scalar;
  const pressureHpa = kind.kind === "pressure" ? value * kind.toHpa : undefined;
  const heightM = kind.kind === "pressure" ? pressureToHeightM(value * kind.toHpa) : value * kind.toM;
  const levels = chooseLevels([value], [heightM], selection, file, { name, units: kind.units });
  return {
    levels,
    heights: [heightM],
    axis: /** @type {Grid["vertical"]} */ ({
      name,
      units: kind.units,
      values: [value],
      heightSource: pressureHpa === undefined ? "height" : "standard-atmosphere",
    }),
    pressuresHpa: pressureHpa === undefined ? undefined : [pressureHpa],
    conversions: [
      `height: the scalar coordinate "${name}" = ${value} ${kind.units}` +
        (pressureHpa === undefined ? "" : `, ${Math.round(heightM)} m in the standard atmosphere`),
    ],
  };
}

/**
 * Heights and the chosen levels.
 * @param {{ name: string, variable: import("./types.js").NetCDFVariable, values: Float64Array } | undefined} axis
 * @param {Entry} reference
 * @param {Entry | undefined} geopotential
 * @param {GridOptions} options
 * @param {(entry: Entry, levels: number[]) => Promise<Float32Array>} readFirstStep
 */
async function planVertical(axis, reference, geopotential, options, readFirstStep) {
  const file = reference.file.path;
  const selection = { levels: options.levels, maxHeightM: options.maxHeightM };
  if (!axis) {
    const scalar = await scalarVerticalCoordinate(reference);
    if (scalar !== undefined) return scalarLevel(scalar, selection, file);
    const heightM = singleLevelHeightM(reference.variable.name);
    const levels = chooseLevels([heightM], [heightM], selection, file, { name: "single level", units: "m" });
    return {
      levels,
      heights: [heightM],
      axis: /** @type {Grid["vertical"]} */ ({
        name: "height",
        units: "m",
        values: [heightM],
        heightSource: "single-level",
      }),
      pressuresHpa: undefined,
      conversions: [`height: single level, ${heightM} m from the variable name "${reference.variable.name}"`],
    };
  }
  const kind = verticalKind(axis.variable, file, axis.name);
  const values = Array.from(axis.values);
  /** @type {number[]} */
  let heightsM;
  /** @type {Grid["vertical"]["heightSource"]} */
  let heightSource;
  const conversions = [];
  if (kind.kind === "height") {
    heightsM = values.map((value) => value * kind.toM);
    heightSource = "height";
  } else if (geopotential) {
    const all = values.map((_, index) => index);
    // Geopotential height (m, gpm) is already a height; geopotential (m2 s-2) is divided by g0.
    const zUnits = textAttribute(geopotential.variable, "units")?.trim() ?? "";
    const isGeopotential = !/^(m|gpm|metres?|meters?)$/i.test(zUnits);
    const slab = await readFirstStep(geopotential, all);
    heightsM = geopotentialHeightsM(
      slab,
      all.length,
      isGeopotential,
      geopotential.file.path,
      geopotential.variable.name,
    );
    heightSource = "geopotential";
    conversions.push(
      `height: pressure levels to metres from "${geopotential.variable.name}"` +
        (isGeopotential ? " as z/g0 (g0 = 9.80665 m s-2)" : "") +
        ", mean per level over the domain at the first time step",
    );
  } else {
    heightsM = values.map((value) => pressureToHeightM(value * kind.toHpa));
    heightSource = "standard-atmosphere";
    conversions.push("height: pressure levels to metres with the standard atmosphere (no geopotential in the input)");
  }
  const levels = chooseLevels(values, heightsM, selection, file, { name: axis.name, units: kind.units });
  return {
    levels,
    heights: levels.map((index) => heightsM[index]),
    axis: { name: axis.name, units: kind.units, values: levels.map((index) => values[index]), heightSource },
    pressuresHpa: kind.kind === "pressure" ? levels.map((index) => values[index] * kind.toHpa) : undefined,
    conversions,
  };
}
