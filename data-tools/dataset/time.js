// @ts-check
// CF time coordinates ("<unit> since <reference>") to ISO-8601 UTC strings, and
// the --time range selection. Both ERA5 conventions appear in the wild: the new
// CDS writes int64 "seconds since 1970-01-01", the old one int32 "hours since
// 1900-01-01 00:00:00.0"; NCEP writes "hours since 1800-1-1 00:00:0.0".
import { DataError } from "../errors.js";

const MS_PER_UNIT = /** @type {Record<string, number>} */ ({
  second: 1000,
  minute: 60_000,
  hour: 3_600_000,
  day: 86_400_000,
});

const UNIT_ALIASES = /** @type {Record<string, string>} */ ({
  s: "second",
  sec: "second",
  secs: "second",
  second: "second",
  seconds: "second",
  min: "minute",
  mins: "minute",
  minute: "minute",
  minutes: "minute",
  h: "hour",
  hr: "hour",
  hrs: "hour",
  hour: "hour",
  hours: "hour",
  d: "day",
  day: "day",
  days: "day",
});

// Calendars on which every day has 86400 s from the reference on: the others
// (noleap, 360_day, …) would put the steps on different dates.
const GREGORIAN = new Set(["standard", "gregorian", "proleptic_gregorian", "utc"]);

/**
 * Parses a reference date such as "1900-01-01 00:00:00.0", "1800-1-1 00:00:0.0",
 * "1970-01-01", "2017-08-22T00:00:00Z" or with a "+08:00" zone, to epoch milliseconds.
 * @param {string} text
 * @returns {number | undefined} undefined when it is not a date
 */
export function parseReferenceDate(text) {
  const match =
    /^(-?\d{1,4})-(\d{1,2})-(\d{1,2})(?:[ T](\d{1,2}):(\d{1,2})(?::(\d{1,2}(?:\.\d*)?))?)?\s*(Z|UTC|[+-]\d{1,2}(?::?\d{2})?)?$/i.exec(
      text.trim(),
    );
  if (!match) return undefined;
  const [, year, month, day, hour = "0", minute = "0", second = "0", zone] = match;
  const date = new Date(0);
  // setUTCFullYear, because Date.UTC maps the years 0–99 onto 1900–1999.
  date.setUTCFullYear(Number(year), Number(month) - 1, Number(day));
  date.setUTCHours(Number(hour), Number(minute), 0, Math.round(Number(second) * 1000));
  let offsetMinutes = 0;
  if (zone && /^[+-]/.test(zone)) {
    const digits = zone.slice(1).replace(":", "");
    const hours = Number(digits.length <= 2 ? digits : digits.slice(0, -2));
    const minutes = digits.length <= 2 ? 0 : Number(digits.slice(-2));
    offsetMinutes = (zone[0] === "-" ? -1 : 1) * (hours * 60 + minutes);
  }
  if (Number(month) < 1 || Number(month) > 12 || Number(day) < 1 || Number(day) > 31) return undefined;
  return date.getTime() - offsetMinutes * 60_000;
}

/**
 * Reads CF time units.
 * @param {string} units e.g. "hours since 1900-01-01 00:00:00.0"
 * @param {string | undefined} calendar the variable's calendar attribute
 * @param {string} where "file: variable" for messages
 * @returns {{ msPerUnit: number, referenceMs: number }}
 */
export function parseTimeUnits(units, calendar, where) {
  const match = /^\s*(\w+)\s+since\s+(.+)$/i.exec(units);
  const unit = match ? UNIT_ALIASES[match[1].toLowerCase()] : undefined;
  const referenceMs = match ? parseReferenceDate(match[2]) : undefined;
  if (!match || unit === undefined || referenceMs === undefined) {
    throw new Error(`${where}: time units "${units}" are not "<seconds|minutes|hours|days> since <date>"`);
  }
  if (calendar !== undefined && !GREGORIAN.has(calendar.toLowerCase())) {
    throw new Error(`${where}: calendar "${calendar}" is not supported (only standard/gregorian/proleptic_gregorian)`);
  }
  return { msPerUnit: MS_PER_UNIT[unit], referenceMs };
}

/**
 * Epoch milliseconds to "YYYY-MM-DDTHH:MM:SSZ" (whole seconds: float hours
 * such as 1031088.0000001 must not print as .000Z noise).
 * @param {number} ms
 */
export function isoFromMs(ms) {
  return new Date(Math.round(ms / 1000) * 1000).toISOString().replace(/\.\d{3}Z$/, "Z");
}

/** The largest distance from 1970-01-01 a JavaScript Date can hold, ms. */
const MAX_DATE_MS = 8.64e15;

/**
 * Converts a time coordinate to epoch milliseconds, checking it is strictly ascending.
 * @param {ArrayLike<number>} values as stored (int64 arrives as float64: exact below 2^53)
 * @param {string} units
 * @param {string | undefined} calendar
 * @param {string} file for messages
 * @param {string} name the coordinate variable
 * @returns {number[]} milliseconds since 1970-01-01T00:00:00Z, rounded to the second
 */
export function cfTimesToMs(values, units, calendar, file, name) {
  let parsed;
  try {
    parsed = parseTimeUnits(units, calendar, name);
  } catch (error) {
    throw new DataError(file, /** @type {Error} */ (error).message);
  }
  const times = Array.from(
    values,
    (value) => Math.round((parsed.referenceMs + value * parsed.msPerUnit) / 1000) * 1000,
  );
  for (let index = 0; index < times.length; index++) {
    if (!Number.isFinite(times[index])) {
      throw new DataError(file, `time coordinate "${name}" has a missing value at index ${index}`);
    }
    // Beyond ±275,000 years from 1970 a date does not exist (ECMAScript's range); only a corrupted value gets there.
    if (Math.abs(times[index]) > MAX_DATE_MS) {
      throw new DataError(
        file,
        `time coordinate "${name}" has ${values[index]} ${units} at index ${index}, outside any calendar date`,
      );
    }
    if (index > 0 && times[index] <= times[index - 1]) {
      const what = times[index] === times[index - 1] ? "a duplicated" : "a decreasing";
      throw new DataError(
        file,
        `time coordinate "${name}" has ${what} value at index ${index} (${isoFromMs(times[index])})`,
      );
    }
  }
  return times;
}

/**
 * The indices of the times inside [startMs, endMs] (inclusive).
 * @param {number[]} timesMs ascending
 * @param {{ startMs: number, endMs: number } | undefined} range undefined = all
 * @param {string} file for messages
 * @returns {{ first: number, count: number }}
 */
export function selectTimeRange(timesMs, range, file) {
  if (!range) return { first: 0, count: timesMs.length };
  const first = timesMs.findIndex((time) => time >= range.startMs);
  let last = -1;
  for (let index = timesMs.length - 1; index >= 0; index--) {
    if (timesMs[index] <= range.endMs) {
      last = index;
      break;
    }
  }
  if (first === -1 || last < first) {
    const covers = `${isoFromMs(timesMs[0])} … ${isoFromMs(timesMs[timesMs.length - 1])}`;
    throw new DataError(
      file,
      `--time ${isoFromMs(range.startMs)}/${isoFromMs(range.endMs)} selects no time step (the data covers ${covers})`,
    );
  }
  return { first, count: last - first + 1 };
}
