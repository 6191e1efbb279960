// @ts-check
// Which variable of a NetCDF file plays which part (eastward wind, latitude, vertical axis...).
// CF standard names decide first; files without them (NCEP, WRF, hand-made) fall back on units
// and the names those sources use. Shared by `inspect` and the tile build.

/**
 * What a variable is to this tool. `omega` is vertical velocity in pressure per time (Pa s-1, as
 * ERA5's `w`); `w` is geometric (m s-1). `extra` is a coordinate of a dimension the tool has no
 * use for.
 * @typedef {"u" | "v" | "w" | "omega" | "speed" | "geopotential" | "geopotential-height" | "longitude" | "latitude" | "vertical" | "time" | "ensemble" | "extra"} Role
 */

/** Roles by CF standard_name; also the source of truth for coordinate axes (dataset/coordinates.js). */
/** @type {Readonly<Record<string, Role>>} */
export const ROLE_BY_STANDARD_NAME = {
  eastward_wind: "u",
  northward_wind: "v",
  lagrangian_tendency_of_air_pressure: "omega",
  upward_air_velocity: "w",
  wind_speed: "speed",
  geopotential: "geopotential",
  geopotential_height: "geopotential-height",
  longitude: "longitude",
  grid_longitude: "longitude",
  latitude: "latitude",
  grid_latitude: "latitude",
  time: "time",
  air_pressure: "vertical",
  height: "vertical",
  altitude: "vertical",
  height_above_mean_sea_level: "vertical",
  model_level_number: "vertical",
  realization: "ensemble",
};

/** Lower-cased names used by ERA5 (CDS and ARCO-ERA5), NCEP/NCAR, CMIP, GRIB conversions and WRF post-processing. */
/** @type {Readonly<Record<string, Role>>} */
export const ROLE_BY_NAME = {
  u: "u",
  uwnd: "u",
  u10: "u",
  u100: "u",
  ua: "u",
  ugrd: "u",
  u_component_of_wind: "u",
  v: "v",
  vwnd: "v",
  v10: "v",
  v100: "v",
  va: "v",
  vgrd: "v",
  v_component_of_wind: "v",
  omega: "omega",
  wap: "omega",
  vertical_velocity: "omega",
  wa: "w",
  ws: "speed",
  speed: "speed",
  wspd: "speed",
  si10: "speed",
  z: "geopotential",
  geopotential: "geopotential",
  hgt: "geopotential-height",
  zg: "geopotential-height",
  gh: "geopotential-height",
  lon: "longitude",
  longitude: "longitude",
  lat: "latitude",
  latitude: "latitude",
  time: "time",
  valid_time: "time",
  level: "vertical",
  lev: "vertical",
  plev: "vertical",
  pressure_level: "vertical",
  isobaricinhpa: "vertical",
  height: "vertical",
  altitude: "vertical",
  number: "ensemble",
  member: "ensemble",
  ensemble: "ensemble",
  realization: "ensemble",
};

/**
 * Unit text reduced to a comparable form: "m s**-1", "m s^-1" and "m/s" all become "m s-1".
 * @param {import("./types.js").AttributeValue | undefined} units
 */
function normalUnits(units) {
  if (typeof units !== "string") return "";
  return units
    .trim()
    .toLowerCase()
    .replace(/\*\*|\^/g, "")
    .replace(/\s*\/\s*([a-z]+)(\d?)/g, (_, unit, power) => ` ${unit}-${power || "1"}`)
    .replace(/\s+/g, " ");
}

/**
 * A role from units alone, for axes and the quantities whose units settle the question.
 * @param {string} units normalised
 * @returns {Role | null}
 */
function roleFromUnits(units) {
  if (/^degrees?_?(east|e)$/.test(units)) return "longitude";
  if (/^degrees?_?(north|n)$/.test(units)) return "latitude";
  if (/^[a-z]+ since /.test(units)) return "time";
  if (/^(h?pa|mbar|millibars?|hectopascals?)$/.test(units)) return "vertical";
  return null;
}

/**
 * Settles the vertical-velocity and geopotential cases where the name alone is ambiguous: ERA5
 * calls omega `w`, and `z` can be geopotential (m2 s-2) or its height (m).
 * @param {Role} role
 * @param {string} units normalised
 * @returns {Role}
 */
function refineByUnits(role, units) {
  if ((role === "w" || role === "omega") && units !== "") return /^h?pa s-1$/.test(units) ? "omega" : "w";
  if ((role === "geopotential" || role === "geopotential-height") && units !== "") {
    return /^m2 s-2$/.test(units) ? "geopotential" : /^(m|gpm)$/.test(units) ? "geopotential-height" : role;
  }
  return role;
}

/**
 * @param {import("./types.js").Variable} variable
 * @returns {Role | null}
 */
function roleOf(variable) {
  const isCoordinate = variable.shape.length === 1 && variable.dimensions[0] === variable.name;
  const units = normalUnits(variable.attributes.units);
  const standardName = variable.attributes.standard_name;
  let role = typeof standardName === "string" ? ROLE_BY_STANDARD_NAME[standardName] : undefined;
  if (role === undefined && isCoordinate) role = roleFromUnits(units) ?? undefined;
  if (role === undefined) {
    const lower = variable.name.toLowerCase();
    role = lower === "w" ? "w" : Object.hasOwn(ROLE_BY_NAME, lower) ? ROLE_BY_NAME[lower] : undefined;
  }
  if (role === undefined) return isCoordinate ? "extra" : null;
  const isAxisRole = ["longitude", "latitude", "vertical", "time", "ensemble"].includes(role);
  // An axis role only makes sense for a coordinate variable; a scalar `number` is no ensemble axis.
  if (isAxisRole !== isCoordinate) return isCoordinate ? "extra" : null;
  return refineByUnits(role, units);
}

/**
 * Detects the role of each variable of a file: CF `standard_name` first, then units for
 * coordinate variables, then common names (u/uwnd/U/u10, v/vwnd/V/v10, w/omega, ws/speed, z/hgt).
 * Axis roles are given only to coordinate variables (1-D, named after their dimension).
 *
 * @example
 * detectRoles(await openNetCDF("era5.nc")); // { u: "u", v: "v", w: "omega", latitude: "latitude", ... }
 *
 * @param {{ variables: import("./types.js").Variable[] }} file an open NetCDF file
 * @returns {Record<string, Role>} variables with no recognised role are left out
 */
export function detectRoles(file) {
  /** @type {Record<string, Role>} */
  const roles = {};
  for (const variable of file.variables) {
    const role = roleOf(variable);
    if (role !== null) roles[variable.name] = role;
  }
  return roles;
}
