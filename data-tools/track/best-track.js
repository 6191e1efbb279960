// @ts-check
// Best-track files as agencies publish them (`typhoon-tiles build --track FILE`): IBTrACS CSV (NOAA's global
// archive), ATCF b-decks (JTWC and NHC), and a plain CSV of time, latitude and longitude. Each is read into fixes,
// oldest first; anything the tool cannot read with certainty is a DataError naming the file and the line.
import { DataError } from "../errors.js";

const KNOT_MPS = 1852 / 3600;

/**
 * One fix of a track.
 * @typedef {object} TrackFix
 * @property {number} timeMs UTC, milliseconds since 1970
 * @property {number} latitudeDeg degrees north
 * @property {number} longitudeDeg degrees east, −180 … 360
 * @property {number} [maxWindMps] the agency's maximum sustained wind, m/s
 * @property {number} [pressureHpa] minimum central pressure, hPa
 */

/**
 * @typedef {object} BestTrack
 * @property {"IBTrACS" | "ATCF b-deck" | "CSV"} format
 * @property {string} storm the storm's identifier where the file names one (IBTrACS SID and NAME, ATCF basin and
 *   number), else ""
 * @property {TrackFix[]} fixes oldest first, one per time
 */

/**
 * Reads a best track from `text`, the contents of `file` (named in errors). `storm` picks one storm of an IBTrACS
 * file holding several (its SID, or its NAME with the season: "HATO:2017").
 * @param {string} file
 * @param {string} text
 * @param {{ storm?: string }} [options]
 * @returns {BestTrack}
 * @throws {DataError} for a file in none of the formats, a malformed line, or several storms with none picked
 */
export function readBestTrack(file, text, options = {}) {
  const lines = text.replace(/^\uFEFF/, "").split(/\r?\n/);
  const first = lines.find((line) => line.trim() !== "") ?? "";
  const header = splitCsv(first).map((cell) => cell.trim().toUpperCase());
  if (header.includes("SID") && header.includes("ISO_TIME")) return readIbtracs(file, lines, header, options.storm);
  if (/^[A-Z]{2},\s*\d+,\s*\d{10},/.test(first.trim())) return readAtcf(file, lines);
  if (header.includes("TIME")) return readPlainCsv(file, lines, header);
  throw new DataError(
    file,
    "not a track file this tool reads: expected IBTrACS CSV (a header with SID and ISO_TIME), an ATCF b-deck " +
      '(lines like "WP, 15, 2017082300, , BEST, 0, 215N, 1145E, …") or a CSV with columns time, latitude, longitude',
  );
}

/** Cells of one CSV line (no quoted commas in these formats; quotes are stripped). */
function splitCsv(/** @type {string} */ line) {
  return line.split(",").map((cell) => cell.trim().replace(/^"(.*)"$/, "$1"));
}

/**
 * @param {string} file
 * @param {number} lineNumber 1-based
 * @param {string} text
 * @param {string} what
 */
function numberAt(file, lineNumber, text, what) {
  const value = Number(text);
  if (text === "" || !Number.isFinite(value)) {
    throw new DataError(file, `line ${lineNumber}: ${what} must be a number, got "${text}"`);
  }
  return value;
}

/** An optional number: blank (IBTrACS' missing value) gives undefined. */
function optionalNumber(/** @type {string | undefined} */ text) {
  if (text === undefined || text.trim() === "") return undefined;
  const value = Number(text);
  return Number.isFinite(value) ? value : undefined;
}

/**
 * A time as these files write it, UTC: ISO 8601 with or without "T" and "Z" ("2017-08-23 00:00:00").
 * @param {string} file
 * @param {number} lineNumber
 * @param {string} text
 */
function timeAt(file, lineNumber, text) {
  const iso = text.trim().replace(" ", "T");
  const ms = Date.parse(/[zZ]|[+-]\d\d:?\d\d$/.test(iso) ? iso : `${iso}Z`);
  if (!/^\d{4}-\d\d-\d\d/.test(iso) || Number.isNaN(ms)) {
    throw new DataError(file, `line ${lineNumber}: time must be an ISO 8601 UTC time, got "${text}"`);
  }
  return ms;
}

/**
 * @param {string} file
 * @param {number} lineNumber
 * @param {number} latitudeDeg
 * @param {number} longitudeDeg
 */
function checkPosition(file, lineNumber, latitudeDeg, longitudeDeg) {
  if (!(Math.abs(latitudeDeg) <= 90) || !(longitudeDeg >= -180 && longitudeDeg <= 360)) {
    throw new DataError(
      file,
      `line ${lineNumber}: position ${latitudeDeg}, ${longitudeDeg} is not a latitude in −90 … 90 and a longitude in −180 … 360`,
    );
  }
}

/**
 * Fixes sorted by time, one per time (a line repeating a time at the same place is dropped: ATCF repeats a fix per
 * wind radius; at another place it is an error).
 * @param {string} file
 * @param {{ fix: TrackFix, line: number }[]} rows
 */
function byTime(file, rows) {
  if (rows.length === 0) throw new DataError(file, "holds no track fix");
  rows.sort((a, b) => a.fix.timeMs - b.fix.timeMs || a.line - b.line);
  /** @type {TrackFix[]} */
  const fixes = [];
  for (const { fix, line } of rows) {
    const previous = fixes[fixes.length - 1];
    if (previous !== undefined && previous.timeMs === fix.timeMs) {
      if (previous.latitudeDeg === fix.latitudeDeg && previous.longitudeDeg === fix.longitudeDeg) continue;
      throw new DataError(
        file,
        `line ${line}: a second position for ${new Date(fix.timeMs).toISOString()} (${fix.latitudeDeg}, ` +
          `${fix.longitudeDeg}; before: ${previous.latitudeDeg}, ${previous.longitudeDeg})`,
      );
    }
    fixes.push(fix);
  }
  return fixes;
}

/**
 * IBTrACS v04 CSV: a header, a row of units, then one row per fix; blank cells are missing values. Winds are
 * WMO_WIND (the responsible agency's) where given, else USA_WIND, in knots; pressure WMO_PRES, else USA_PRES.
 * @param {string} file
 * @param {string[]} lines
 * @param {string[]} header
 * @param {string | undefined} storm
 * @returns {BestTrack}
 */
function readIbtracs(file, lines, header, storm) {
  const column = (/** @type {string} */ name) => header.indexOf(name);
  const [sid, name, season, time, lat, lon] = ["SID", "NAME", "SEASON", "ISO_TIME", "LAT", "LON"].map(column);
  if (lat < 0 || lon < 0 || time < 0) throw new DataError(file, "IBTrACS header has no ISO_TIME, LAT and LON columns");
  const wind = [column("WMO_WIND"), column("USA_WIND")];
  const pressure = [column("WMO_PRES"), column("USA_PRES")];
  /** @type {Map<string, { label: string, rows: { fix: TrackFix, line: number }[] }>} */
  const storms = new Map();
  const firstLine = lines.findIndex((line) => line.trim() !== "");
  for (let n = firstLine + 1; n < lines.length; n++) {
    const line = lines[n];
    if (line.trim() === "") continue;
    const cells = splitCsv(line);
    // The units row under the header ("Year", "degrees_north", …).
    if (n === firstLine + 1 && cells[lat] === "degrees_north") continue;
    const id = cells[sid] ?? "";
    const label = `${id} (${cells[name] ?? ""} ${cells[season] ?? ""})`.replace(/\s+\)/, ")");
    const picked =
      storm === undefined ||
      storm.toUpperCase() === id.toUpperCase() ||
      storm.toUpperCase() === `${cells[name] ?? ""}:${cells[season] ?? ""}`.toUpperCase();
    if (!picked) continue;
    const fix = {
      timeMs: timeAt(file, n + 1, cells[time] ?? ""),
      latitudeDeg: numberAt(file, n + 1, cells[lat] ?? "", "LAT"),
      longitudeDeg: numberAt(file, n + 1, cells[lon] ?? "", "LON"),
      ...windAndPressure(cells, wind, pressure),
    };
    checkPosition(file, n + 1, fix.latitudeDeg, fix.longitudeDeg);
    if (!storms.has(id)) storms.set(id, { label, rows: [] });
    storms.get(id)?.rows.push({ fix, line: n + 1 });
  }
  if (storms.size === 0) {
    throw new DataError(
      file,
      storm === undefined ? "holds no track fix" : `holds no storm "${storm}" (SID or NAME:SEASON)`,
    );
  }
  if (storms.size > 1) {
    const labels = [...storms.values()].map((s) => s.label);
    throw new DataError(
      file,
      `holds ${storms.size} storms (${labels.slice(0, 5).join(", ")}${labels.length > 5 ? ", …" : ""}); pick one ` +
        "with --track-storm SID or NAME:SEASON",
    );
  }
  const [[id, only]] = [...storms.entries()];
  return { format: "IBTrACS", storm: only.label || id, fixes: byTime(file, only.rows) };
}

/**
 * @param {string[]} cells
 * @param {number[]} windColumns knots, first given wins
 * @param {number[]} pressureColumns hPa, first given wins
 */
function windAndPressure(cells, windColumns, pressureColumns) {
  const first = (/** @type {number[]} */ columns) =>
    columns.map((c) => (c < 0 ? undefined : optionalNumber(cells[c]))).find((v) => v !== undefined);
  const knots = first(windColumns);
  const hpa = first(pressureColumns);
  return {
    ...(knots !== undefined && knots > 0 ? { maxWindMps: knots * KNOT_MPS } : {}),
    ...(hpa !== undefined && hpa > 0 ? { pressureHpa: hpa } : {}),
  };
}

/**
 * ATCF b-deck: BASIN, CY, YYYYMMDDHH, TECHNUM, TECH, TAU, LAT (tenths, N/S), LON (tenths, E/W), VMAX kt, MSLP hPa,
 * …; a fix repeats on one line per wind radius. Only the analyses (TAU 0) of one technique are read.
 * @param {string} file
 * @param {string[]} lines
 * @returns {BestTrack}
 */
function readAtcf(file, lines) {
  /** @type {{ fix: TrackFix, line: number }[]} */
  const rows = [];
  const techniques = new Set();
  let storm = "";
  lines.forEach((line, n) => {
    if (line.trim() === "") return;
    const cells = splitCsv(line);
    if (cells.length < 8 || !/^\d{10}$/.test(cells[2])) {
      throw new DataError(file, `line ${n + 1}: not an ATCF record (BASIN, CY, YYYYMMDDHH, …): "${line.trim()}"`);
    }
    if (numberAt(file, n + 1, cells[5], "TAU") !== 0) return;
    techniques.add(cells[4]);
    storm = `${cells[0]}${cells[1].padStart(2, "0")}`;
    const d = cells[2];
    const timeMs = Date.UTC(+d.slice(0, 4), +d.slice(4, 6) - 1, +d.slice(6, 8), +d.slice(8, 10));
    // Date.UTC rolls 2017083124 over into September: a date that does not come back as written is malformed.
    if (new Date(timeMs).toISOString().replace(/[-T:]/g, "").slice(0, 10) !== d) {
      throw new DataError(file, `line ${n + 1}: "${d}" is not a date and hour YYYYMMDDHH`);
    }
    const latitudeDeg = hemisphere(file, n + 1, cells[6], "N", "S");
    const longitudeDeg = hemisphere(file, n + 1, cells[7], "E", "W");
    checkPosition(file, n + 1, latitudeDeg, longitudeDeg);
    const knots = optionalNumber(cells[8]);
    const hpa = optionalNumber(cells[9]);
    rows.push({
      fix: {
        timeMs,
        latitudeDeg,
        longitudeDeg,
        ...(knots !== undefined && knots > 0 ? { maxWindMps: knots * KNOT_MPS } : {}),
        ...(hpa !== undefined && hpa > 0 ? { pressureHpa: hpa } : {}),
      },
      line: n + 1,
    });
  });
  if (techniques.size > 1) {
    throw new DataError(
      file,
      `holds analyses of ${techniques.size} techniques (${[...techniques].join(", ")}): a b-deck has one (BEST)`,
    );
  }
  return { format: "ATCF b-deck", storm, fixes: byTime(file, rows) };
}

/** "215N" → 21.5, "1145E" → 114.5, "15S" → −1.5. */
function hemisphere(
  /** @type {string} */ file,
  /** @type {number} */ lineNumber,
  /** @type {string} */ text,
  /** @type {string} */ positive,
  /** @type {string} */ negative,
) {
  const match = /^(\d+)([A-Z])$/.exec(text);
  if (match === null || (match[2] !== positive && match[2] !== negative)) {
    throw new DataError(
      file,
      `line ${lineNumber}: position "${text}" is not tenths of a degree with ${positive} or ${negative}`,
    );
  }
  const value = Number(match[1]) / 10;
  return match[2] === positive ? value : -value;
}

/**
 * A CSV with a header naming `time` (ISO 8601 UTC), `latitude` or `lat`, `longitude` or `lon` (degrees), and
 * optionally `max_wind_mps` (m/s) and `pressure_hpa`.
 * @param {string} file
 * @param {string[]} lines
 * @param {string[]} header upper case
 * @returns {BestTrack}
 */
function readPlainCsv(file, lines, header) {
  const column = (/** @type {string[]} */ names) => header.findIndex((cell) => names.includes(cell));
  const time = column(["TIME"]);
  const lat = column(["LATITUDE", "LAT"]);
  const lon = column(["LONGITUDE", "LON"]);
  if (lat < 0 || lon < 0)
    throw new DataError(file, "CSV header needs columns time, latitude (or lat), longitude (or lon)");
  const wind = column(["MAX_WIND_MPS"]);
  const pressure = column(["PRESSURE_HPA"]);
  /** @type {{ fix: TrackFix, line: number }[]} */
  const rows = [];
  const headerLine = lines.findIndex((line) => line.trim() !== "");
  for (let n = headerLine + 1; n < lines.length; n++) {
    if (lines[n].trim() === "") continue;
    const cells = splitCsv(lines[n]);
    const fix = {
      timeMs: timeAt(file, n + 1, cells[time] ?? ""),
      latitudeDeg: numberAt(file, n + 1, cells[lat] ?? "", "latitude"),
      longitudeDeg: numberAt(file, n + 1, cells[lon] ?? "", "longitude"),
    };
    checkPosition(file, n + 1, fix.latitudeDeg, fix.longitudeDeg);
    const windMps = wind < 0 ? undefined : optionalNumber(cells[wind]);
    const hpa = pressure < 0 ? undefined : optionalNumber(cells[pressure]);
    rows.push({
      fix: {
        ...fix,
        ...(windMps !== undefined ? { maxWindMps: windMps } : {}),
        ...(hpa !== undefined ? { pressureHpa: hpa } : {}),
      },
      line: n + 1,
    });
  }
  return { format: "CSV", storm: "", fixes: byTime(file, rows) };
}
