// @ts-check
// The embedded sample: the synthetic Hato sampled on an ERA5-like grid and
// written as NetCDF, laid out as ERA5 pressure-level files from the Copernicus
// Climate Data Store (legacy NetCDF) are, so that the rest of the pipeline
// meets the conventions of real downloads.
import { hatoStormAt, evaluateStorm } from "./hato.js";
import { writeNetcdf3 } from "./netcdf3-writer.js";
import { writeNetcdf4 } from "./netcdf4-writer.js";

/**
 * @typedef {import("./netcdf-schema.js").NcSchema} NcSchema
 * @typedef {import("./netcdf-schema.js").NcData} NcData
 * @typedef {"netcdf3" | "netcdf3-64bit" | "netcdf4"} SampleFormat
 */

/**
 * What to sample.
 * @typedef {object} SampleOptions
 * @property {{ westDeg: number, southDeg: number, eastDeg: number, northDeg: number }} bbox degrees east and north
 * @property {number} resolutionDeg grid spacing, degrees, both axes
 * @property {number[]} levelsHpa pressure levels, hPa, any order
 * @property {number} startMs first time, UTC ms, on a whole hour
 * @property {number} endMs last time, UTC ms (included when a whole number of steps from the start)
 * @property {number} stepHours whole hours between times
 * @property {SampleFormat} format
 * @property {"float" | "int16"} [packing] how the fields are stored: float32 (default), or int16 with
 *   `scale_factor`/`add_offset` as the CDS delivered ERA5 until 2024
 * @property {number} [deflateLevel] NetCDF4 only: zlib level of the fields' chunks (one per field and time), 0 none
 * @property {string} [history] the file's `history` attribute (the command that made it)
 */

/**
 * The sample's grid.
 * @typedef {object} SampleGrid
 * @property {Float64Array} longitudesDeg ascending, as ERA5
 * @property {Float64Array} latitudesDeg descending (north first), as ERA5
 * @property {number[]} levelsHpa ascending pressure (top first), as ERA5's legacy NetCDF
 * @property {number[]} timesMs ascending
 */

/** The defaults of `typhoon-tiles synth`: Hato's approach to and landfall near Macau. */
export const SAMPLE_DEFAULTS = Object.freeze({
  bbox: Object.freeze({ westDeg: 105, southDeg: 10, eastDeg: 130, northDeg: 30 }),
  resolutionDeg: 0.25,
  levelsHpa: Object.freeze([1000, 975, 950, 925, 900, 850, 800, 700, 600, 500, 400, 300, 250, 200]),
  startMs: Date.UTC(2017, 7, 22, 0),
  endMs: Date.UTC(2017, 7, 24, 0),
  stepHours: 3,
  format: /** @type {SampleFormat} */ ("netcdf3"),
});

const HOUR_MS = 3_600_000;
/** ERA5's time origin: "hours since 1900-01-01 00:00:00.0". */
const EPOCH_1900_MS = Date.UTC(1900, 0, 1);

/**
 * `count` values start, start ± step, … rounded to 1e-9° so that 0.25° steps
 * give the exact decimal coordinates ERA5 has.
 * @param {number} startDeg
 * @param {number} stepDeg signed
 * @param {number} count
 */
function axis(startDeg, stepDeg, count) {
  return Float64Array.from({ length: count }, (_, index) => Math.round((startDeg + index * stepDeg) * 1e9) / 1e9);
}

/**
 * Points of the grid: every resolution step from the west and north edges
 * that stays inside the box (a tolerance of 1e-9 steps keeps the far edge).
 * @param {Pick<SampleOptions, "bbox" | "resolutionDeg" | "levelsHpa" | "startMs" | "endMs" | "stepHours">} options
 * @returns {SampleGrid}
 */
export function sampleGrid(options) {
  const { bbox, resolutionDeg } = options;
  const pointsAlong = (/** @type {number} */ spanDeg) => Math.floor(spanDeg / resolutionDeg + 1e-9) + 1;
  const timeCount = Math.floor((options.endMs - options.startMs) / (options.stepHours * HOUR_MS)) + 1;
  return {
    longitudesDeg: axis(bbox.westDeg, resolutionDeg, pointsAlong(bbox.eastDeg - bbox.westDeg)),
    latitudesDeg: axis(bbox.northDeg, -resolutionDeg, pointsAlong(bbox.northDeg - bbox.southDeg)),
    levelsHpa: [...options.levelsHpa].sort((a, b) => a - b),
    timesMs: Array.from({ length: timeCount }, (_, index) => options.startMs + index * options.stepHours * HOUR_MS),
  };
}

/** @param {string} value */
const text = (value) => /** @type {const} */ ({ type: "char", value });

/**
 * The four-dimensional variables: name, attributes, which model output fills them, and the range an int16
 * packing covers. The legacy CDS chose each file's scale from its data range; a fixed physical range keeps the
 * writer one pass (records are computed as they are written) at a step still finer than ERA5's own precision.
 */
const FIELDS = /** @type {const} */ ([
  ["z", "Geopotential", "m**2 s**-2", "geopotential", "geopotentialM2PerS2", [-10_000, 500_000]],
  ["t", "Temperature", "K", "air_temperature", "temperatureK", [150, 350]],
  ["u", "U component of wind", "m s**-1", "eastward_wind", "uMps", [-150, 150]],
  ["v", "V component of wind", "m s**-1", "northward_wind", "vMps", [-150, 150]],
  ["w", "Vertical velocity", "Pa s**-1", "lagrangian_tendency_of_air_pressure", "omegaPaPerS", [-30, 30]],
]);

/** int16 codes of a packed variable: 65532 steps across its range, so none lands on the fill code −32767. */
const PACKED_FILL = -32767;

/**
 * @param {readonly [number, number]} range
 * @returns {{ scale: number, offset: number }}
 */
function packingOf([low, high]) {
  return { scale: (high - low) / 65532, offset: (high + low) / 2 };
}

/**
 * The file's dimensions, variables and attributes.
 * @param {SampleGrid} grid
 * @param {string} history
 * @param {"float" | "int16"} [packing]
 * @returns {NcSchema}
 */
export function sampleSchema(grid, history, packing = "float") {
  const attributes = (/** @type {Record<string, string>} */ values) =>
    Object.entries(values).map(([name, value]) => ({ name, ...text(value) }));
  const fourD = ["time", "level", "latitude", "longitude"];
  return {
    dimensions: [
      { name: "longitude", size: grid.longitudesDeg.length },
      { name: "latitude", size: grid.latitudesDeg.length },
      { name: "level", size: grid.levelsHpa.length },
      { name: "time", size: null },
    ],
    attributes: attributes({
      Conventions: "CF-1.6",
      title: "Synthetic Super Typhoon Hato (2017) on ERA5-like pressure levels",
      source: "Holland (1980) vortex along the JTWC best track of Hato; Rm from Willoughby et al. (2006)",
      comment: "SYNTHETIC DATA from a parametric model, not an observation or a reanalysis. Made for testing.",
      history,
    }),
    variables: [
      {
        name: "longitude",
        type: "float",
        dimensions: ["longitude"],
        attributes: attributes({ units: "degrees_east", long_name: "longitude" }),
      },
      {
        name: "latitude",
        type: "float",
        dimensions: ["latitude"],
        attributes: attributes({ units: "degrees_north", long_name: "latitude" }),
      },
      {
        name: "level",
        type: "int",
        dimensions: ["level"],
        attributes: attributes({ units: "millibars", long_name: "pressure_level" }),
      },
      {
        name: "time",
        type: "int",
        dimensions: ["time"],
        attributes: attributes({
          units: "hours since 1900-01-01 00:00:00.0",
          long_name: "time",
          calendar: "gregorian",
        }),
      },
      ...FIELDS.map(([name, longName, units, standardName, , range]) => {
        const described = attributes({ units, long_name: longName, standard_name: standardName });
        if (packing === "float")
          return { name, type: /** @type {const} */ ("float"), dimensions: fourD, attributes: described };
        const { scale, offset } = packingOf(range);
        return {
          name,
          type: /** @type {const} */ ("short"),
          dimensions: fourD,
          attributes: [
            { name: "scale_factor", type: /** @type {const} */ ("double"), value: [scale] },
            { name: "add_offset", type: /** @type {const} */ ("double"), value: [offset] },
            { name: "_FillValue", type: /** @type {const} */ ("short"), value: [PACKED_FILL] },
            { name: "missing_value", type: /** @type {const} */ ("short"), value: [PACKED_FILL] },
            ...described,
          ],
        };
      }),
    ],
  };
}

/**
 * The records, one per time, computed when pulled. The arrays are reused from
 * one record to the next, so memory stays one time step.
 * @param {SampleGrid} grid
 * @param {"float" | "int16"} [packing]
 * @returns {Generator<Record<string, NcData>>}
 */
export function* sampleRecords(grid, packing = "float") {
  const { longitudesDeg, latitudesDeg, levelsHpa } = grid;
  const cellCount = levelsHpa.length * latitudesDeg.length * longitudesDeg.length;
  const arrays = FIELDS.map(() => new Float32Array(cellCount));
  const packed = packing === "int16" ? FIELDS.map(() => new Int16Array(cellCount)) : undefined;
  const packings = FIELDS.map((field) => packingOf(field[5]));
  const time = new Int32Array(1);
  for (const timeMs of grid.timesMs) {
    const storm = hatoStormAt(timeMs);
    let cell = 0;
    for (const pressureHpa of levelsHpa) {
      for (const latitudeDeg of latitudesDeg) {
        for (const longitudeDeg of longitudesDeg) {
          const sample = evaluateStorm(storm, longitudeDeg, latitudeDeg, pressureHpa);
          FIELDS.forEach((field, index) => (arrays[index][cell] = sample[field[4]]));
          cell++;
        }
      }
    }
    time[0] = Math.round((timeMs - EPOCH_1900_MS) / HOUR_MS);
    if (packed) {
      FIELDS.forEach((_, index) => {
        const { scale, offset } = packings[index];
        const [values, codes] = [arrays[index], packed[index]];
        for (let at = 0; at < cellCount; at++) {
          codes[at] = Math.max(-32766, Math.min(32766, Math.round((values[at] - offset) / scale)));
        }
      });
    }
    const stored = packed ?? arrays;
    yield Object.fromEntries([["time", time], ...FIELDS.map((field, index) => [field[0], stored[index]])]);
  }
}

/**
 * Samples the synthetic Hato and writes it as NetCDF; atomic (no partial file
 * on failure), deterministic (the same options give the same bytes).
 * Performance: O(cells × times); the default (1.9 million cells, 39 MB) takes about 1.5 s on one core.
 * @example await writeSample("hato.nc", { ...SAMPLE_DEFAULTS, levelsHpa: [850, 500] })
 * @param {string} path
 * @param {SampleOptions} options
 * @returns {Promise<SampleGrid>}
 */
export async function writeSample(path, options) {
  const grid = sampleGrid(options);
  const schema = sampleSchema(grid, options.history ?? "typhoon-tiles synth", options.packing);
  const content = {
    fixed: {
      longitude: Float32Array.from(grid.longitudesDeg),
      latitude: Float32Array.from(grid.latitudesDeg),
      level: Int32Array.from(grid.levelsHpa),
    },
    records: sampleRecords(grid, options.packing),
  };
  if (options.format === "netcdf4") await writeNetcdf4(path, schema, content, { deflateLevel: options.deflateLevel });
  else
    await writeNetcdf3(path, schema, content, {
      format: options.format === "netcdf3-64bit" ? "64bit-offset" : "classic",
    });
  return grid;
}
