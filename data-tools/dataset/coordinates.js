// @ts-check
// Which dimension of a variable is longitude, latitude, vertical, time or
// something else, and the checks every coordinate must pass (monotonic, no
// duplicates, regular where the tiles need it). Attributes are trusted before
// names: CF standard_name, then axis, then units, then the usual names.
import { DataError } from "../errors.js";
import { ROLE_BY_NAME, ROLE_BY_STANDARD_NAME } from "../readers/roles.js";

/** @typedef {import("./types.js").NetCDFFile} NetCDFFile */
/** @typedef {import("./types.js").NetCDFVariable} NetCDFVariable */
/** @typedef {"longitude" | "latitude" | "vertical" | "time"} Axis */

/**
 * @typedef {object} DimensionLayout
 * @property {number} longitude index of the longitude dimension in the variable's dimensions
 * @property {number} latitude
 * @property {number} vertical -1 without a vertical dimension
 * @property {number} time -1 without a time dimension
 * @property {{ name: string, index: number, size: number }[]} extra any other dimension (ensemble member, expver, …)
 */

const AXES = /** @type {Record<string, Axis>} */ ({ X: "longitude", Y: "latitude", Z: "vertical", T: "time" });
const AXIS_ROLES = new Set(["longitude", "latitude", "vertical", "time"]);

/**
 * A coordinate axis from the shared role tables of readers/roles.js, or undefined for a data role.
 * @param {Readonly<Record<string, string>>} table
 * @param {string} key
 * @returns {Axis | undefined}
 */
function axisFrom(table, key) {
  const role = Object.hasOwn(table, key) ? table[key] : undefined;
  return role !== undefined && AXIS_ROLES.has(role) ? /** @type {Axis} */ (role) : undefined;
}

/** Factors from the pressure units found in reanalysis files to hPa. */
const PRESSURE_TO_HPA = /** @type {Record<string, number>} */ ({
  hpa: 1,
  mbar: 1,
  mb: 1,
  millibar: 1,
  millibars: 1,
  pa: 0.01,
  kpa: 10,
});
/** Factors from height units to metres. */
const HEIGHT_TO_M = /** @type {Record<string, number>} */ ({
  m: 1,
  metre: 1,
  metres: 1,
  meter: 1,
  meters: 1,
  km: 1000,
});

/**
 * The variable named `name` of a file, or undefined.
 * @param {NetCDFFile} file
 * @param {string} name
 */
export function findVariable(file, name) {
  return file.variables.find((variable) => variable.name === name);
}

/**
 * A string attribute, or undefined.
 * @param {NetCDFVariable | undefined} variable
 * @param {string} name
 */
export function textAttribute(variable, name) {
  const value = variable?.attributes[name];
  return typeof value === "string" ? value : undefined;
}

/**
 * The axis of a dimension, from its coordinate variable's attributes or, failing those, its name.
 * @param {NetCDFFile} file
 * @param {string} dimension
 * @returns {Axis | undefined}
 */
export function classifyDimension(file, dimension) {
  const coordinate = findVariable(file, dimension);
  const standardName = textAttribute(coordinate, "standard_name")?.toLowerCase();
  const byStandardName = standardName ? axisFrom(ROLE_BY_STANDARD_NAME, standardName) : undefined;
  if (byStandardName) return byStandardName;
  const axis = textAttribute(coordinate, "axis")?.toUpperCase();
  if (axis && AXES[axis]) return AXES[axis];
  const units = textAttribute(coordinate, "units")?.toLowerCase().replace(/\s+/g, "") ?? "";
  if (/^degrees?_?e(ast)?$/.test(units)) return "longitude";
  if (/^degrees?_?n(orth)?$/.test(units)) return "latitude";
  if (/since/.test(units)) return "time";
  if (PRESSURE_TO_HPA[units] !== undefined && coordinate?.dimensions.length === 1) return "vertical";
  return axisFrom(ROLE_BY_NAME, dimension.toLowerCase());
}

/**
 * Finds the role of each dimension of a data variable.
 * @param {NetCDFFile} file
 * @param {NetCDFVariable} variable
 * @returns {DimensionLayout}
 */
export function dimensionLayout(file, variable) {
  /** @type {Record<Axis, number>} */
  const found = { longitude: -1, latitude: -1, vertical: -1, time: -1 };
  /** @type {DimensionLayout["extra"]} */
  const extra = [];
  const listed = `(${variable.dimensions.join(", ")})`;
  variable.dimensions.forEach((dimension, index) => {
    const axis = classifyDimension(file, dimension);
    if (axis === undefined) {
      extra.push({ name: dimension, index, size: variable.shape[index] });
      return;
    }
    if (found[axis] !== -1) {
      const other = variable.dimensions[found[axis]];
      throw new DataError(
        file.path,
        `unknown dimension order for "${variable.name}" ${listed}: both "${other}" and "${dimension}" look like ${axis}`,
      );
    }
    found[axis] = index;
  });
  for (const axis of /** @type {const} */ (["longitude", "latitude"])) {
    if (found[axis] === -1) {
      throw new DataError(
        file.path,
        `unknown dimension order for "${variable.name}" ${listed}: no dimension is recognisable as ${axis} ` +
          `(by standard_name, axis, units or name)`,
      );
    }
  }
  return { ...found, extra };
}

/**
 * Checks that a coordinate is strictly monotonic and finite.
 * @param {ArrayLike<number>} values
 * @param {string} file
 * @param {string} name
 * @returns {boolean} true when descending
 */
export function checkMonotonic(values, file, name) {
  for (let index = 0; index < values.length; index++) {
    if (!Number.isFinite(values[index])) {
      throw new DataError(file, `coordinate "${name}" has a missing value at index ${index}`);
    }
  }
  if (values.length < 2) return false;
  const descending = values[1] < values[0];
  for (let index = 1; index < values.length; index++) {
    const delta = values[index] - values[index - 1];
    if (delta === 0) {
      throw new DataError(file, `coordinate "${name}" has a duplicated value ${values[index]} at index ${index}`);
    }
    if (delta < 0 !== descending) {
      throw new DataError(
        file,
        `coordinate "${name}" is not monotonic (at index ${index}: ${values[index - 1]} then ${values[index]})`,
      );
    }
  }
  return descending;
}

/**
 * A longitude coordinate that is monotonic modulo 360, one contiguous grid stored with one jump of ∓360 (a crop
 * across the antimeridian in −180…180 storage: 165 … 179.75, −180 … −165, as xarray writes after
 * `((lon + 180) % 360) − 180`), unwrapped into a monotonic one (165 … 195), in the same storage order; undefined
 * when there is no such jump, or when the unwrapped values are not evenly spaced (more than one jump, a jump that
 * skips columns): the coordinate is then checked as it is, and {@link checkMonotonic} refuses it.
 * @param {ArrayLike<number>} values
 * @returns {{ values: Float64Array, index: number } | undefined} index: the first value moved by 360
 */
export function unwrapLongitude(values) {
  if (values.length < 3) return undefined;
  const deltas = Array.from({ length: values.length - 1 }, (_, i) => values[i + 1] - values[i]);
  const ascending = deltas.filter((d) => d > 0).length >= deltas.length / 2;
  const breaks = deltas.map((d, i) => ((ascending ? d < 0 : d > 0) ? i : -1)).filter((i) => i >= 0);
  if (breaks.length !== 1) return undefined;
  const at = breaks[0];
  const step = deltas[at === 0 ? 1 : 0];
  // East of the jump moves by +360 either way: 165 … 195 stored west to east, 195 … 165 east to west.
  const unwrapped = Float64Array.from(values, (value, i) => (ascending === i > at ? value + 360 : value));
  const regular = deltas.every(
    (_, i) => Math.abs(unwrapped[i + 1] - unwrapped[i] - step) <= Math.max(1e-3 * Math.abs(step), 1e-5),
  );
  return regular ? { values: unwrapped, index: at + 1 } : undefined;
}

/**
 * Checks that a horizontal coordinate is monotonic and regularly spaced.
 * @param {ArrayLike<number>} values
 * @param {string} file
 * @param {string} name
 * @returns {{ first: number, step: number, count: number, descending: boolean }}
 *   step > 0 in degrees; the ascending values are first' + i × step where first' is the smallest value
 */
export function checkRegular(values, file, name) {
  const descending = checkMonotonic(values, file, name);
  const count = values.length;
  if (count < 2) {
    throw new DataError(
      file,
      `coordinate "${name}" has ${count} value(s); a grid needs at least 2 along each horizontal axis`,
    );
  }
  // The step of the grid is the mean one: float32 coordinates carry rounding in every value.
  const step = Math.abs(values[count - 1] - values[0]) / (count - 1);
  const firstStep = Math.abs(values[1] - values[0]);
  const tolerance = Math.max(1e-3 * firstStep, 1e-5);
  for (let index = 1; index < count; index++) {
    const delta = Math.abs(values[index] - values[index - 1]);
    if (Math.abs(delta - firstStep) > tolerance) {
      throw new DataError(
        file,
        `coordinate "${name}" is not regularly spaced (step ${delta} at index ${index}, ${firstStep} before)`,
      );
    }
  }
  return { first: Math.min(values[0], values[count - 1]), step, count, descending };
}

/**
 * @typedef {{ kind: "pressure", toHpa: number, units: string } | { kind: "height", toM: number, units: string }} VerticalKind
 */

/**
 * What a vertical coordinate measures, from its units, or undefined when they are neither a pressure nor a height
 * (for a CF scalar coordinate, which may as well be a time or a label).
 * @param {NetCDFVariable | undefined} coordinate
 * @returns {VerticalKind | undefined}
 */
export function verticalKindOf(coordinate) {
  const units = textAttribute(coordinate, "units") ?? "";
  const key = units.toLowerCase().trim();
  if (PRESSURE_TO_HPA[key] !== undefined) return { kind: "pressure", toHpa: PRESSURE_TO_HPA[key], units };
  if (HEIGHT_TO_M[key] !== undefined) return { kind: "height", toM: HEIGHT_TO_M[key], units };
  return undefined;
}

/**
 * What a vertical coordinate measures, from its units.
 * @param {NetCDFVariable | undefined} coordinate
 * @param {string} file
 * @param {string} name
 * @returns {VerticalKind}
 */
export function verticalKind(coordinate, file, name) {
  const kind = verticalKindOf(coordinate);
  if (kind !== undefined) return kind;
  throw new DataError(
    file,
    `vertical coordinate "${name}" has units "${textAttribute(coordinate, "units") ?? ""}", neither a pressure (hPa, Pa, millibars) nor a height (m, km)`,
  );
}

/**
 * A CF scalar coordinate that places `variable` vertically: a variable without dimensions, named in its
 * `coordinates` attribute, whose units are a pressure or a height (NCEP/NCAR's 200 hPa monthly means:
 * `uwnd:coordinates = "level"`, `level = 200 hPa`). The first such one; undefined without.
 * @param {NetCDFFile} file
 * @param {NetCDFVariable} variable
 */
export function scalarVerticalCoordinateOf(file, variable) {
  for (const name of (textAttribute(variable, "coordinates") ?? "").split(/\s+/).filter(Boolean)) {
    const coordinate = findVariable(file, name);
    if (coordinate === undefined || coordinate.shape.length !== 0) continue;
    const kind = verticalKindOf(coordinate);
    if (kind !== undefined) return { name, kind };
  }
  return undefined;
}
