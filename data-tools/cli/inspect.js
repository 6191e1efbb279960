// @ts-check
// typhoon-tiles inspect: a short `ncdump -h` that also says what the build would make of each
// variable, so a user can see why a file is or is not accepted before a long build.
import { UsageError } from "../errors.js";
import { openNetCDF } from "../readers/open.js";
import { detectRoles } from "../readers/roles.js";
import { scalarVerticalCoordinateOf } from "../dataset/coordinates.js";
import { formatHelp, parseArgs } from "./args.js";

/** @type {Record<string, import("./args.js").FlagSpec>} */
const FLAGS = {
  json: { type: "boolean", description: "print one JSON document: an array with one object per file" },
};

const USAGE = "typhoon-tiles inspect FILE... [--json]";

/**
 * @typedef {object} InspectedVariable
 * @property {string} name
 * @property {string[]} dimensions
 * @property {number[]} shape
 * @property {import("../readers/types.js").NetCDFType} type
 * @property {string | null} units
 * @property {string | null} standardName
 * @property {string | null} longName
 * @property {import("../readers/roles.js").Role | null} role
 * @property {string | null} scalarLevel its CF scalar vertical coordinate ("level = 200 millibar"), the level build
 *   gives a variable without a vertical dimension
 */

/**
 * @typedef {object} InspectedFile
 * @property {string} path
 * @property {import("../readers/types.js").NetCDFFile["format"]} format
 * @property {import("../readers/types.js").Dimension[]} dimensions
 * @property {InspectedVariable[]} variables
 * @property {Record<string, import("../readers/types.js").AttributeValue>} globalAttributes
 */

/**
 * @param {import("../readers/types.js").AttributeValue | undefined} value
 */
function text(value) {
  return typeof value === "string" ? value : null;
}

/**
 * @param {string} path
 * @returns {Promise<InspectedFile>}
 */
async function inspectFile(path) {
  const file = await openNetCDF(path);
  try {
    const roles = detectRoles(file);
    return {
      path,
      format: file.format,
      dimensions: file.dimensions,
      variables: await Promise.all(
        file.variables.map(async (variable) => ({
          name: variable.name,
          dimensions: variable.dimensions,
          shape: variable.shape,
          type: variable.type,
          units: text(variable.attributes.units),
          standardName: text(variable.attributes.standard_name),
          longName: text(variable.attributes.long_name),
          role: roles[variable.name] ?? null,
          scalarLevel: await scalarLevelOf(file, variable),
        })),
      ),
      globalAttributes: file.globalAttributes,
    };
  } finally {
    await file.close();
  }
}

/**
 * The CF scalar vertical coordinate named in a variable's `coordinates` attribute, as "name = value units".
 * @param {import("../readers/types.js").NetCDFFile} file
 * @param {import("../readers/types.js").Variable} variable
 */
async function scalarLevelOf(file, variable) {
  const scalar = scalarVerticalCoordinateOf(file, variable);
  if (scalar === undefined) return null;
  const [value] = await file.read(scalar.name);
  return `${scalar.name} = ${value} ${scalar.kind.units}`.trim();
}

/**
 * Lines of a table with left-aligned columns.
 * @param {string[][]} rows
 */
function table(rows) {
  const widths = rows[0].map((_, column) => Math.max(...rows.map((row) => row[column].length)));
  return rows.map((row) =>
    row
      .map((cell, column) => cell.padEnd(widths[column]))
      .join("  ")
      .trimEnd(),
  );
}

/**
 * @param {InspectedFile} inspected
 */
function formatText(inspected) {
  const lines = [`${inspected.path}  (${inspected.format})`, "  dimensions:"];
  for (const dimension of inspected.dimensions) {
    const size = dimension.unlimited ? `UNLIMITED (${dimension.size} now)` : String(dimension.size);
    lines.push(`    ${dimension.name} = ${size}`);
  }
  lines.push("  variables:");
  const rows = [["name(dimensions)", "type", "units", "standard_name", "role", "level"]];
  for (const variable of inspected.variables) {
    rows.push([
      `${variable.name}(${variable.dimensions.join(", ")})`,
      variable.type,
      variable.units ?? "-",
      variable.standardName ?? "-",
      variable.role ?? "-",
      variable.scalarLevel ?? "",
    ]);
  }
  lines.push(...table(rows).map((line) => `    ${line}`));
  return lines.join("\n");
}

/**
 * Runs `typhoon-tiles inspect`: prints format, dimensions, variables and detected roles of each
 * file. Every file is read before anything is printed, so a bad file yields only its error line.
 * @param {string[]} argv arguments after `inspect`
 * @returns {Promise<void>}
 * @throws {UsageError} for unknown flags or no file
 * @throws {import("../errors.js").DataError} for a file that is missing or not NetCDF
 */
export async function run(argv) {
  const { positional, values } = parseArgs(argv, FLAGS, "inspect");
  if (values.help) {
    console.log(formatHelp(USAGE, FLAGS));
    return;
  }
  if (positional.length === 0) throw new UsageError(`inspect: name at least one NetCDF file (usage: ${USAGE})`);
  const inspected = [];
  for (const path of positional) inspected.push(await inspectFile(path));
  if (values.json) console.log(JSON.stringify(inspected, null, 2));
  else console.log(inspected.map(formatText).join("\n\n"));
}
