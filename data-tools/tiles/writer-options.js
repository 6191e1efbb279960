// @ts-check
// The checks writeTileSet makes on its options before it touches the disk.
// The command line builds these options from NetCDF files, so a failure here
// is a bug in the caller, reported as one line that names the option.
import { UsageError } from "../errors.js";
import { HEIGHT_SOURCES, ROLES } from "./manifest.js";

const ISO_UTC = /^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}(:\d{2}(\.\d+)?)?Z$/;
// Variable names become folder names and URL segments.
const SAFE_NAME = /^[A-Za-z0-9_][A-Za-z0-9_.-]*$/;

/**
 * @typedef {import("./manifest.js").Grid} Grid
 * @typedef {import("./manifest.js").Role} Role
 * @typedef {{ name: string, units: string, role: Role, longName?: string, standardName?: string }} VariableSpec
 */

/**
 * Throws a UsageError for the first option that is wrong.
 * @param {{ outDir: string, grid: Grid, times: string[], variables: VariableSpec[], bits: number,
 *   readSlab: unknown }} options
 * @throws {UsageError}
 */
export function checkWriterOptions(options) {
  if (typeof options.outDir !== "string" || options.outDir === "") fail("--out must name a folder");
  if (options.bits !== 8 && options.bits !== 16) fail(`--bits must be 8 or 16, got ${options.bits}`);
  if (typeof options.readSlab !== "function") fail("writeTileSet: readSlab must be a function");
  checkGrid(options.grid);
  checkTimes(options.times);
  checkVariables(options.variables);
}

/** @param {Grid} grid */
function checkGrid(grid) {
  for (const key of /** @type {const} */ (["longitude", "latitude"])) {
    const axis = grid[key];
    if (!Number.isFinite(axis.start))
      fail(`writeTileSet: grid.${key}.start must be a finite number, got ${axis.start}`);
    if (!(axis.step > 0 && Number.isFinite(axis.step))) {
      fail(
        `writeTileSet: grid.${key}.step must be a positive number of degrees (west→east, south→north), got ${axis.step}`,
      );
    }
    if (!(Number.isInteger(axis.count) && axis.count > 0)) {
      fail(`writeTileSet: grid.${key}.count must be a positive integer, got ${axis.count}`);
    }
  }
  const heights = grid.heights;
  if (heights.length === 0) fail("writeTileSet: grid.heights is empty; a single-level field has one height");
  for (let k = 0; k < heights.length; k++) {
    if (!Number.isFinite(heights[k])) fail(`writeTileSet: grid.heights[${k}] is ${heights[k]}, not a number of metres`);
    if (k > 0 && !(heights[k] > heights[k - 1])) {
      fail(
        `writeTileSet: grid.heights must be strictly ascending, but [${k - 1}] = ${heights[k - 1]} and [${k}] = ${heights[k]}`,
      );
    }
  }
  if (grid.vertical.values.length !== heights.length) {
    fail(
      `writeTileSet: grid.vertical.values has ${grid.vertical.values.length} levels, grid.heights ${heights.length}`,
    );
  }
  if (!HEIGHT_SOURCES.includes(grid.vertical.heightSource)) {
    fail(
      `writeTileSet: grid.vertical.heightSource must be one of ${HEIGHT_SOURCES.join(", ")}, got "${grid.vertical.heightSource}"`,
    );
  }
}

/** @param {string[]} times */
function checkTimes(times) {
  if (times.length === 0) fail("writeTileSet: times is empty; a tile set has at least one time step");
  for (let t = 0; t < times.length; t++) {
    if (!ISO_UTC.test(times[t]))
      fail(`writeTileSet: times[${t}] is "${times[t]}", not an ISO-8601 UTC time like 2017-08-22T00:00:00Z`);
    if (t > 0 && !(Date.parse(times[t]) > Date.parse(times[t - 1]))) {
      fail(`writeTileSet: times must be strictly ascending, but [${t - 1}] = ${times[t - 1]} and [${t}] = ${times[t]}`);
    }
  }
}

/** @param {VariableSpec[]} variables */
function checkVariables(variables) {
  if (variables.length === 0) fail("writeTileSet: variables is empty");
  const seen = new Set();
  for (const [i, variable] of variables.entries()) {
    if (!SAFE_NAME.test(variable.name)) {
      fail(
        `writeTileSet: variables[${i}].name "${variable.name}" must be letters, digits, "_", "." or "-" (it names a folder)`,
      );
    }
    if (seen.has(variable.name)) fail(`writeTileSet: variable "${variable.name}" is listed twice`);
    seen.add(variable.name);
    if (!ROLES.includes(variable.role)) {
      fail(`writeTileSet: variables[${i}].role must be one of ${ROLES.join(", ")}, got "${variable.role}"`);
    }
    if (typeof variable.units !== "string") fail(`writeTileSet: variables[${i}].units must be a string`);
  }
}

/**
 * @param {string} message
 * @returns {never}
 */
function fail(message) {
  throw new UsageError(message);
}
