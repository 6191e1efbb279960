// @ts-check
// GRIB2 reader: presents the pressure-level wind fields of a GRIB2 file (ECMWF open data, GFS) the
// way cfgrib presents them as NetCDF: dimensions valid_time, isobaricInhPa, latitude, longitude and
// variables named by ecCodes' short names with CF attributes. Opening reads the section headers only;
// a slab decodes the messages it covers and nothing else.
import { open } from "node:fs/promises";
import { basename } from "node:path";
import { DataError } from "../errors.js";
import { GribProblem, conversionHint, indexMessages } from "./grib2-sections.js";
import { PACKINGS, packingProblem, unpackField } from "./grib2-unpack.js";

export { conversionHint };

/** @typedef {import("./grib2-sections.js").Field} Field */
/** @typedef {import("./grib2-sections.js").LatLonGrid} LatLonGrid */

/**
 * The parameters read, by discipline/category/number, as ecCodes names them: the winds and heights
 * the tiles need, and the scalars of pressure-level forecasts that `--vars` can tile.
 */
const PARAMETERS = new Map([
  ["0/2/2", { name: "u", units: "m s-1", standard_name: "eastward_wind", long_name: "U component of wind" }],
  ["0/2/3", { name: "v", units: "m s-1", standard_name: "northward_wind", long_name: "V component of wind" }],
  [
    "0/2/8",
    {
      name: "w",
      units: "Pa s-1",
      standard_name: "lagrangian_tendency_of_air_pressure",
      long_name: "Vertical velocity",
    },
  ],
  [
    "0/2/9",
    { name: "wz", units: "m s-1", standard_name: "upward_air_velocity", long_name: "Geometric vertical velocity" },
  ],
  ["0/3/4", { name: "z", units: "m2 s-2", standard_name: "geopotential", long_name: "Geopotential" }],
  ["0/3/5", { name: "gh", units: "gpm", standard_name: "geopotential_height", long_name: "Geopotential height" }],
  ["0/0/0", { name: "t", units: "K", standard_name: "air_temperature", long_name: "Temperature" }],
  ["0/1/0", { name: "q", units: "kg kg-1", standard_name: "specific_humidity", long_name: "Specific humidity" }],
  ["0/1/1", { name: "r", units: "%", standard_name: "relative_humidity", long_name: "Relative humidity" }],
  [
    "0/2/12",
    { name: "vo", units: "s-1", standard_name: "atmosphere_relative_vorticity", long_name: "Vorticity (relative)" },
  ],
  ["0/2/13", { name: "d", units: "s-1", standard_name: "divergence_of_wind", long_name: "Divergence" }],
]);

/** Table 4.5: an isobaric surface, in Pa. */
const ISOBARIC = 100;
/** Table 4.5: no second surface (a level, not a layer). */
const NO_SURFACE = 255;
/** Grids larger than this (a 0.02° global grid) are taken for corrupt headers rather than allocated. */
const MAX_POINTS = 2 ** 27;

const CENTRES = new Map([
  [7, ["kwbc", "US National Weather Service - NCEP"]],
  [98, ["ecmf", "European Centre for Medium-Range Weather Forecasts"]],
]);

/** @param {number} ms */
const isoTime = (ms) => new Date(ms).toISOString().replace(/:00\.000Z$/, "Z");

/** @param {Field} field */
const parameterKey = (field) => `${field.discipline}/${field.product.category}/${field.product.number}`;

/**
 * Why a field of a parameter the tool reads cannot be used, or undefined.
 * @param {string} path
 * @param {Field} field
 */
function fieldProblem(path, field) {
  const { grid, product, representation } = field;
  if (grid.template !== 0) {
    return `its grid is template 3.${grid.template}; only regular latitude/longitude grids (3.0) are read: ${conversionHint(path)}`;
  }
  if (grid.points > MAX_POINTS) return `its grid of ${grid.points} points is implausibly large`;
  if (product.template !== 0) {
    return `its product template is 4.${product.template} (only 4.0, a field at one time, is read; 4.1 is an ensemble member, 4.8 a time-processed field): ${conversionHint(path)}`;
  }
  if (product.timeUnitProblem) return product.timeUnitProblem;
  if (product.surfaceType !== ISOBARIC || product.secondSurfaceType !== NO_SURFACE) {
    const name = basename(path);
    return `its level is of type ${product.surfaceType} (table 4.5), not an isobaric surface (100); only pressure levels are read: keep them with "grib_copy -w typeOfLevel=isobaricInhPa ${name} levels-${name}"`;
  }
  if (!(/** @type {number} */ (product.surfaceValue) > 0)) return "its pressure level is missing or not positive";
  const problem = packingProblem(representation);
  return problem && !PACKINGS.has(representation.template) ? `${problem}: ${conversionHint(path)}` : problem;
}

/**
 * Sorts the fields into one (time × level) grid per variable.
 * @param {string} path
 * @param {Field[]} all
 */
function arrange(path, all) {
  const fields = all.filter((field) => PARAMETERS.has(parameterKey(field)));
  if (fields.length === 0) {
    const found = [...new Set(all.map(parameterKey))].join(", ");
    throw new DataError(
      path,
      `holds no field the tool reads: none of its GRIB2 parameters (discipline/category/number ${found}) is ${[...PARAMETERS.values()].map(({ name }) => name).join(", ")}`,
    );
  }
  const first = fields[0];
  for (const field of fields) {
    const problem = fieldProblem(path, field);
    if (problem) throw new DataError(path, `GRIB message ${field.message} (${describe(field)}): ${problem}`);
    if (/** @type {LatLonGrid} */ (field.grid).key !== /** @type {LatLonGrid} */ (first.grid).key) {
      throw new DataError(
        path,
        `GRIB message ${field.message} (${describe(field)}) is on another grid than message ${first.message}; regrid or split the file (cdo, grib_copy)`,
      );
    }
  }
  const timeOf = (/** @type {Field} */ field) =>
    field.identification.referenceTimeMs + /** @type {number} */ (field.product.forecastSeconds) * 1000;
  const levelOf = (/** @type {Field} */ field) => /** @type {number} */ (field.product.surfaceValue) / 100;
  const times = [...new Set(fields.map(timeOf))].sort((a, b) => a - b);
  const levels = [...new Set(fields.map(levelOf))].sort((a, b) => b - a);
  /** @type {Map<string, (Field | undefined)[]>} */
  const byVariable = new Map();
  for (const field of fields) {
    const name = /** @type {{ name: string }} */ (PARAMETERS.get(parameterKey(field))).name;
    const cells = byVariable.get(name) ?? new Array(times.length * levels.length).fill(undefined);
    byVariable.set(name, cells);
    const cell = times.indexOf(timeOf(field)) * levels.length + levels.indexOf(levelOf(field));
    const earlier = cells[cell];
    if (earlier) {
      throw new DataError(
        path,
        `GRIB message ${field.message} repeats message ${earlier.message} (${describe(field)}); keep one forecast per file`,
      );
    }
    cells[cell] = field;
  }
  for (const [name, cells] of byVariable) {
    const gap = cells.indexOf(undefined);
    if (gap !== -1) {
      const level = levels[gap % levels.length];
      const time = isoTime(times[Math.floor(gap / levels.length)]);
      throw new DataError(
        path,
        `${name} has no message for ${level} hPa at ${time}; every variable needs every level (${levels.join(", ")} hPa) at every time (${times.length})`,
      );
    }
  }
  return { times, levels, byVariable, grid: /** @type {LatLonGrid} */ (first.grid), fields };
}

/** "u, 500 hPa, 2017-08-22T06:00Z" or "0/2/2" where the level or time is not known. @param {Field} field */
function describe(field) {
  const parameter = PARAMETERS.get(parameterKey(field));
  const { product, identification } = field;
  const parts = [parameter ? parameter.name : parameterKey(field)];
  if (product.surfaceType === ISOBARIC && product.surfaceValue) parts.push(`${product.surfaceValue / 100} hPa`);
  if (Number.isFinite(product.forecastSeconds)) {
    parts.push(isoTime(identification.referenceTimeMs + /** @type {number} */ (product.forecastSeconds) * 1000));
  }
  return parts.join(", ");
}

/**
 * Opens a GRIB2 file of pressure-level fields on one regular latitude/longitude grid.
 * @param {string} path
 * @returns {Promise<import("./types.js").RawFile>}
 * @throws {DataError} when a message is cut, corrupt, or uses what is not read (the message names it)
 */
export async function openGRIB2(path) {
  const handle = await open(path, "r");
  /** @param {number} byte @param {number} length */
  const read = async (byte, length) => {
    const bytes = new Uint8Array(length);
    let done = 0;
    while (done < length) {
      const { bytesRead } = await handle.read(bytes, done, length - done, byte + done);
      if (bytesRead === 0) throw new DataError(path, `ends at byte ${byte + done}; was it cut while being read?`);
      done += bytesRead;
    }
    return bytes;
  };
  try {
    const fileBytes = (await handle.stat()).size;
    const { times, levels, byVariable, grid, fields } = arrange(path, await indexMessages(path, read, fileBytes));
    /** @type {import("./types.js").Dimension[]} */
    const dimensions = [
      { name: "valid_time", size: times.length, unlimited: false },
      { name: "isobaricInhPa", size: levels.length, unlimited: false },
      { name: "latitude", size: grid.nj, unlimited: false },
      { name: "longitude", size: grid.ni, unlimited: false },
    ];
    /** @type {Record<string, number[]>} */
    const coordinates = {
      valid_time: times.map((ms) => ms / 1000),
      isobaricInhPa: levels,
      latitude: grid.latitudes,
      longitude: grid.longitudes,
    };
    /** @type {import("./types.js").Variable[]} */
    const variables = [
      coordinate("valid_time", times.length, {
        units: "seconds since 1970-01-01",
        standard_name: "time",
        long_name: "time",
        calendar: "proleptic_gregorian",
      }),
      coordinate("isobaricInhPa", levels.length, {
        units: "hPa",
        standard_name: "air_pressure",
        long_name: "pressure",
        positive: "down",
        stored_direction: "decreasing",
      }),
      coordinate("latitude", grid.nj, { units: "degrees_north", standard_name: "latitude", long_name: "latitude" }),
      coordinate("longitude", grid.ni, { units: "degrees_east", standard_name: "longitude", long_name: "longitude" }),
      ...[...PARAMETERS.values()]
        .filter(({ name }) => byVariable.has(name))
        .map(({ name, ...attributes }) => ({
          name,
          dimensions: dimensions.map((dimension) => dimension.name),
          shape: dimensions.map((dimension) => dimension.size),
          type: /** @type {const} */ ("float"),
          attributes: { ...attributes, _FillValue: NaN },
        })),
    ];
    const centreNumber = fields[0].identification.centre;
    const centre = CENTRES.get(centreNumber);
    const referenceTimes = [...new Set(fields.map((field) => field.identification.referenceTimeMs))];
    return {
      path,
      format: "grib2",
      dimensions,
      globalAttributes: {
        Conventions: "CF-1.7",
        GRIB_edition: 2,
        GRIB_centre: centre ? centre[0] : String(centreNumber),
        ...(centre ? { institution: centre[1] } : {}),
        forecast_reference_time: referenceTimes.map(isoTime).join(", "),
        packing: [...new Set(fields.map((field) => PACKINGS.get(field.representation.template)))].join(", "),
      },
      variables,
      readSlab: async (variable, start, count) => {
        if (variable.name in coordinates) {
          return Float64Array.from(coordinates[variable.name].slice(start[0], start[0] + count[0]));
        }
        const cells = /** @type {Field[]} */ (byVariable.get(variable.name));
        return readFields(path, read, cells, levels.length, grid, start, count);
      },
      close: () => handle.close(),
    };
  } catch (error) {
    await handle.close();
    throw error;
  }
}

/**
 * @param {string} name
 * @param {number} size
 * @param {Record<string, string>} attributes
 * @returns {import("./types.js").Variable}
 */
function coordinate(name, size, attributes) {
  return { name, dimensions: [name], shape: [size], type: "double", attributes };
}

/**
 * Decodes the messages a (time, level, latitude, longitude) slab covers and cuts the window out of each.
 * @param {string} path
 * @param {(byte: number, length: number) => Promise<Uint8Array>} read
 * @param {Field[]} cells time-major, one field per (time, level)
 * @param {number} levelCount
 * @param {LatLonGrid} grid
 * @param {number[]} start
 * @param {number[]} count
 */
async function readFields(path, read, cells, levelCount, grid, start, count) {
  const [t0, k0, y0, x0] = start;
  const [nt, nk, ny, nx] = count;
  const out = new Float32Array(nt * nk * ny * nx);
  let at = 0;
  for (let t = t0; t < t0 + nt; t++) {
    for (let k = k0; k < k0 + nk; k++) {
      const field = cells[t * levelCount + k];
      const values = await decode(path, read, field, grid.points);
      for (let y = y0; y < y0 + ny; y++, at += nx) {
        out.set(values.subarray(y * grid.ni + x0, y * grid.ni + x0 + nx), at);
      }
    }
  }
  return out;
}

/**
 * @param {string} path
 * @param {(byte: number, length: number) => Promise<Uint8Array>} read
 * @param {Field} field
 * @param {number} points
 */
async function decode(path, read, field, points) {
  const bitmap = field.bitmap && (await read(field.bitmap.byte, Math.min(field.bitmap.length, Math.ceil(points / 8))));
  const data = await read(field.data.byte, field.data.length);
  try {
    return unpackField(field.representation, data, bitmap, points);
  } catch (error) {
    if (error instanceof GribProblem) {
      throw new DataError(path, `GRIB message ${field.message} (${describe(field)}): ${error.message}`);
    }
    throw error;
  }
}
