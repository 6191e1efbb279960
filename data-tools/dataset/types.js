// @ts-check
// Shapes shared by the dataset modules. The NetCDF ones are the reader's
// (data-tools/readers/types.js): this folder needs only that contract, so its
// tests run against an in-memory file as well as real ones.

/** @typedef {import("../readers/types.js").NetCDFFile} NetCDFFile */
/** @typedef {import("../readers/types.js").Variable} NetCDFVariable */

/**
 * A regular axis of the output grid (cell centres).
 * @typedef {{ start: number, step: number, count: number }} RegularAxis
 */

/**
 * @typedef {object} VerticalAxis
 * @property {string} name the file's vertical coordinate name ("height" for a single level)
 * @property {string} units the file's units of `values`
 * @property {number[]} values level values in the file's units, height-ascending
 * @property {"geopotential" | "standard-atmosphere" | "height" | "single-level"} heightSource
 */

/**
 * The normalised grid handed to the tile writer.
 * @typedef {object} Grid
 * @property {RegularAxis} longitude west→east, degrees; may run past 180
 * @property {RegularAxis} latitude south→north, degrees
 * @property {number[]} heights metres, strictly ascending
 * @property {VerticalAxis} vertical
 */

/**
 * @typedef {"u" | "v" | "w" | "speed" | "scalar"} TileRole
 */

/**
 * A variable of the normalised field.
 * @typedef {{ name: string, units: string, role: TileRole, longName?: string, standardName?: string }} FieldVariable
 */

/**
 * @typedef {object} Provenance
 * @property {{ file: string, format: string, variables: string[] }[]} sources
 * @property {string[]} conversions
 * @property {Record<string, unknown>} options
 */

export {};
