// @ts-check
// The data variables of all input files together, and which of them play the
// roles the tiles need. u in one file and v in another is common (NCEP
// distributes uwnd.nc and vwnd.nc); the same variable in two files is not.
import { DataError, UsageError } from "../errors.js";

/** @typedef {import("./types.js").NetCDFFile} NetCDFFile */
/** @typedef {import("./types.js").NetCDFVariable} NetCDFVariable */

/**
 * @typedef {object} Entry
 * @property {NetCDFFile} file
 * @property {NetCDFVariable} variable
 * @property {string | undefined} role the detected (or overridden) role
 */

/**
 * @typedef {{ u?: string, v?: string, w?: string, speed?: string, z?: string }} RoleOverrides
 * Variable names given with --u, --v, --w, --speed, --z.
 */

/**
 * @typedef {object} Resolved
 * @property {Entry} u
 * @property {Entry} v
 * @property {Entry | undefined} w
 * @property {Entry | undefined} speed
 * @property {Entry | undefined} z
 * @property {Entry[]} scalars further variables to tile (--vars)
 */

/** Detected roles that can fill each slot, in order of preference. */
const SLOT_ROLES = /** @type {Record<keyof RoleOverrides, string[]>} */ ({
  u: ["u"],
  v: ["v"],
  w: ["w", "omega"],
  speed: ["speed"],
  z: ["geopotential", "geopotential-height", "geopotential_height"],
});

/**
 * Whether a variable holds data rather than a coordinate, bounds or a label.
 * @param {NetCDFVariable} variable
 */
function isDataVariable(variable) {
  const isCoordinate = variable.dimensions.length === 1 && variable.dimensions[0] === variable.name;
  return !isCoordinate && variable.dimensions.length >= 2 && !/^(char|string)$/i.test(variable.type);
}

/**
 * Lists the data variables of the files, refusing a name that two files define.
 * @param {NetCDFFile[]} files
 * @param {(file: NetCDFFile) => Record<string, string>} detectRoles
 * @returns {Map<string, Entry[]>} by variable name; more than one entry = found in several files
 */
export function catalogue(files, detectRoles) {
  /** @type {Map<string, Entry[]>} */
  const entries = new Map();
  for (const file of files) {
    const roles = detectRoles(file);
    for (const variable of file.variables) {
      if (!isDataVariable(variable)) continue;
      const list = entries.get(variable.name) ?? [];
      list.push({ file, variable, role: roles[variable.name] });
      entries.set(variable.name, list);
    }
  }
  return entries;
}

/**
 * One entry by name, refusing a name defined in two files.
 * @param {Map<string, Entry[]>} entries
 * @param {string} name
 * @returns {Entry | undefined}
 */
function single(entries, name) {
  const list = entries.get(name);
  if (!list) return undefined;
  if (list.length > 1) {
    throw new DataError(
      list.map((entry) => entry.file.path).join(", "),
      `variable "${name}" is in more than one file (${list[0].file.path} and ${list[1].file.path}); pass only one of them`,
    );
  }
  return list[0];
}

/**
 * "u (a.nc), v (b.nc)" for messages.
 * @param {Map<string, Entry[]>} entries
 */
export function describeVariables(entries) {
  const names = [...entries.entries()].map(([name, list]) => {
    const role = list[0].role ? ` [${list[0].role}]` : "";
    return `${name}${role} (${list.map((entry) => entry.file.path).join(", ")})`;
  });
  return names.length ? names.join(", ") : "no data variables";
}

/**
 * The entry for one role slot: the --flag's variable, or the one variable detected in that role.
 * @param {Map<string, Entry[]>} entries
 * @param {keyof RoleOverrides} slot
 * @param {string | undefined} override
 * @param {string} files for messages
 */
function resolveSlot(entries, slot, override, files) {
  if (override !== undefined) {
    const entry = single(entries, override);
    if (!entry)
      throw new UsageError(
        `build: --${slot} ${override}: no such data variable in ${files} (they have: ${describeVariables(entries)})`,
      );
    return entry;
  }
  for (const role of SLOT_ROLES[slot]) {
    const names = [...entries.entries()]
      .filter(([, list]) => list.some((entry) => entry.role === role))
      .map(([name]) => name);
    if (names.length > 1) {
      throw new DataError(
        files,
        `${names.map((name) => `"${name}"`).join(" and ")} both look like ${role}; pick one with --${slot} NAME`,
      );
    }
    if (names.length === 1) return single(entries, names[0]);
  }
  return undefined;
}

/**
 * Picks the variables to read: u, v, w and speed when present, geopotential for heights, and --vars.
 * @param {Map<string, Entry[]>} entries
 * @param {RoleOverrides} overrides
 * @param {string[]} vars --vars names: role names (u, v, w, speed) or variables to tile as scalars
 * @param {string} files the input paths joined, for messages
 * @returns {Resolved}
 */
export function resolveVariables(entries, overrides, vars, files) {
  const u = resolveSlot(entries, "u", overrides.u, files);
  const v = resolveSlot(entries, "v", overrides.v, files);
  if (!u || !v) {
    const missing = !u && !v ? "u and v" : !u ? "u" : "v";
    throw new DataError(
      files,
      `no ${missing} wind component found (the files have: ${describeVariables(entries)}); name them with --u NAME --v NAME`,
    );
  }
  const w = resolveSlot(entries, "w", overrides.w, files);
  const speed = resolveSlot(entries, "speed", overrides.speed, files);
  const z = resolveSlot(entries, "z", overrides.z, files);
  const taken = new Set([u, v, w, speed].map((entry) => entry?.variable.name));
  /** @type {Entry[]} */
  const scalars = [];
  for (const name of vars) {
    if (["u", "v", "w", "speed"].includes(name) || taken.has(name)) continue;
    const entry = single(entries, name);
    if (!entry)
      throw new UsageError(
        `build: --vars ${name}: no such data variable in ${files} (they have: ${describeVariables(entries)})`,
      );
    scalars.push(entry);
    taken.add(name);
  }
  if (vars.includes("w") && !w)
    throw new DataError(
      files,
      `--vars w: no vertical velocity found (the files have: ${describeVariables(entries)}); name it with --w NAME`,
    );
  return { u, v, w, speed, z, scalars };
}
