// @ts-check
// The build's option strings (--bbox, --time, --levels, --select, --vars) to
// the structured options of openField. Every refusal names the option, what
// was expected and what came.
import { UsageError } from "../errors.js";
import { parseReferenceDate } from "./time.js";

/**
 * Splits "a,b,c" and refuses empty items.
 * @param {string} text
 * @param {string} flag for messages
 */
function list(text, flag) {
  const items = text.split(",").map((item) => item.trim());
  if (items.some((item) => item === "")) throw new UsageError(`build: --${flag} "${text}" has an empty item`);
  return items;
}

/**
 * @param {string} text
 * @param {string} flag
 * @param {string} expected for messages
 */
function numbers(text, flag, expected) {
  return list(text, flag).map((item) => {
    const value = Number(item);
    if (!Number.isFinite(value)) throw new UsageError(`build: --${flag} expects ${expected}, got "${text}"`);
    return value;
  });
}

/**
 * --bbox W,S,E,N in degrees; W > E crosses the antimeridian (170,0,-170,30).
 * @param {string} text
 * @returns {import("./horizontal.js").Bbox}
 */
export function parseBbox(text) {
  const expected = "W,S,E,N in degrees (e.g. 105,10,130,30 or 170,0,-170,30 across 180°)";
  const values = numbers(text, "bbox", expected);
  if (values.length !== 4) throw new UsageError(`build: --bbox expects ${expected}, got "${text}"`);
  const [west, south, east, north] = values;
  if (south < -90 || north > 90 || south >= north) {
    throw new UsageError(`build: --bbox "${text}": latitudes must satisfy −90 ≤ S < N ≤ 90`);
  }
  if (west < -180 || west > 360 || east < -180 || east > 360 || west === east) {
    throw new UsageError(`build: --bbox "${text}": longitudes must lie in −180…360 and W ≠ E`);
  }
  return { west, south, east, north };
}

/**
 * An ISO date or date-time, UTC unless it carries a zone ("2017-08-22", "2017-08-22T06:00", "2017-08-22T06:00Z").
 * @param {string} text
 * @param {string} whole the option's value, for messages
 */
function instantMs(text, whole) {
  const ms = parseReferenceDate(text);
  if (ms === undefined || Number.isNaN(ms)) {
    throw new UsageError(
      `build: --time expects START/END as ISO dates (e.g. 2017-08-22T00:00Z/2017-08-23T18:00Z), got "${whole}"`,
    );
  }
  return ms;
}

/**
 * --time START/END (inclusive), or a single instant.
 * @param {string} text
 * @returns {{ startMs: number, endMs: number }}
 */
export function parseTimeRange(text) {
  const parts = text.split("/");
  if (parts.length > 2) throw new UsageError(`build: --time expects START/END, got "${text}"`);
  const startMs = instantMs(parts[0], text);
  const endMs = parts.length === 2 ? instantMs(parts[1], text) : startMs;
  if (endMs < startMs) throw new UsageError(`build: --time "${text}": END is before START`);
  return { startMs, endMs };
}

/**
 * --levels 1000,850,500 in the file's vertical units.
 * @param {string} text
 */
export function parseLevels(text) {
  return numbers(text, "levels", "a comma-separated list of level values in the file's units (e.g. 1000,850,500)");
}

/**
 * --select number=0,expver=1: an index along each extra dimension.
 * @param {string} text
 * @returns {Record<string, number>}
 */
export function parseSelect(text) {
  /** @type {Record<string, number>} */
  const select = {};
  for (const item of list(text, "select")) {
    const match = /^([^=\s]+)=(\d+)$/.exec(item);
    if (!match) throw new UsageError(`build: --select expects DIM=INDEX[,DIM=INDEX…] (e.g. number=0), got "${item}"`);
    select[match[1]] = Number(match[2]);
  }
  return select;
}

/**
 * --vars t,q: further variables to tile (u, v, w and speed are tiled anyway).
 * @param {string} text
 */
export function parseVars(text) {
  return list(text, "vars");
}
