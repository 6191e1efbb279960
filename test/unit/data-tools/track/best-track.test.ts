// Best-track files as agencies publish them, read into fixes: IBTrACS v04 CSV (its header and units row), ATCF
// b-decks (a fix repeated per wind radius), a plain CSV; each read back exactly against the JTWC best track of Hato
// the synthetic storm follows; and the files the reader must refuse, each with the line at fault.
import { HATO_TRACK } from "../../../../data-tools/synth/track.js";
import { readBestTrack } from "../../../../data-tools/track/best-track.js";

const KNOT_MPS = 1852 / 3600;
const knots = (mps: number) => Math.round(mps / KNOT_MPS);
const iso = (ms: number) => new Date(ms).toISOString();

/** The fixes as the reader returns them, from HATO_TRACK. */
const expected = HATO_TRACK.map((f) => ({
  timeMs: f.timeMs,
  latitudeDeg: f.latitudeDeg,
  longitudeDeg: f.longitudeDeg,
  maxWindMps: f.maxWindMps,
  pressureHpa: f.centralPressureHpa,
}));

// IBTrACS v04's first columns, with USA_WIND and USA_PRES where they come in the real files' order.
const IBTRACS_HEADER =
  "SID,SEASON,NUMBER,BASIN,SUBBASIN,NAME,ISO_TIME,NATURE,LAT,LON,WMO_WIND,WMO_PRES,WMO_AGENCY,TRACK_TYPE,DIST2LAND," +
  "LANDFALL,IFLAG,USA_AGENCY,USA_ATCF_ID,USA_LAT,USA_LON,USA_RECORD,USA_SSHS,USA_WIND,USA_PRES";
const IBTRACS_UNITS =
  " ,Year, , , , , , ,degrees_north,degrees_east,kts,mb, , ,km,km, , , ,degrees_north,degrees_east, ,1,kts,mb";

function ibtracsRow(sid: string, name: string, f: (typeof HATO_TRACK)[number]): string {
  const time = iso(f.timeMs).replace("T", " ").replace(".000Z", "");
  // WMO_WIND / WMO_PRES blank (the agency gave none at these times): the reader falls back to USA_WIND / USA_PRES.
  return (
    `${sid},2017,60,WP,MM,${name},${time},TS,${f.latitudeDeg},${f.longitudeDeg}, , ,,main,100,100,O___________,` +
    `jtwc_wp,WP152017,${f.latitudeDeg},${f.longitudeDeg},,1,${knots(f.maxWindMps)},${f.centralPressureHpa}`
  );
}

function atcfLines(f: (typeof HATO_TRACK)[number]): string[] {
  const d = new Date(f.timeMs);
  const stamp = `${d.getUTCFullYear()}${String(d.getUTCMonth() + 1).padStart(2, "0")}${String(d.getUTCDate()).padStart(2, "0")}${String(d.getUTCHours()).padStart(2, "0")}`;
  const lat = `${Math.round(f.latitudeDeg * 10)}N`;
  const lon = `${Math.round(f.longitudeDeg * 10)}E`;
  const head = `WP, 15, ${stamp},   , BEST,   0, ${lat.padStart(4)}, ${lon.padStart(5)}, ${String(knots(f.maxWindMps)).padStart(3)}, ${f.centralPressureHpa}, TY`;
  // One line per wind radius (34, 50, 64 kt), the fix repeated on each.
  return [34, 50, 64].map((radius) => `${head}, ${radius}, NEQ,   60,   50,   40,   50, 1004,  180,  20`);
}

test("IBTrACS CSV: header and units row, USA winds where WMO's are blank, read exactly", () => {
  const text = [IBTRACS_HEADER, IBTRACS_UNITS, ...HATO_TRACK.map((f) => ibtracsRow("2017229N19130", "HATO", f))].join(
    "\n",
  );
  const track = readBestTrack("hato.csv", text);
  expect(track.format).toBe("IBTrACS");
  expect(track.storm).toBe("2017229N19130 (HATO 2017)");
  expect(track.fixes).toEqual(expected);
});

test("IBTrACS with several storms: refused, naming them, unless --track-storm picks one", () => {
  const other = HATO_TRACK.slice(0, 3).map((f) => ibtracsRow("2017230N15140", "PAKHAR", { ...f, longitudeDeg: 140 }));
  const text = [
    IBTRACS_HEADER,
    IBTRACS_UNITS,
    ...HATO_TRACK.map((f) => ibtracsRow("2017229N19130", "HATO", f)),
    ...other,
  ].join("\n");
  expect(() => readBestTrack("wp.csv", text)).toThrow(
    /wp\.csv: holds 2 storms \(2017229N19130 \(HATO 2017\), 2017230N15140 \(PAKHAR 2017\)\); pick one with --track-storm SID or NAME:SEASON/,
  );
  expect(readBestTrack("wp.csv", text, { storm: "2017229N19130" }).fixes).toEqual(expected);
  expect(readBestTrack("wp.csv", text, { storm: "pakhar:2017" }).fixes).toHaveLength(3);
  expect(() => readBestTrack("wp.csv", text, { storm: "NORU:2017" })).toThrow(/holds no storm "NORU:2017"/);
});

test("ATCF b-deck: tenths of degrees with hemispheres, one fix from its three wind-radius lines, read exactly", () => {
  const track = readBestTrack("bwp152017.dat", HATO_TRACK.flatMap(atcfLines).join("\n"));
  expect(track.format).toBe("ATCF b-deck");
  expect(track.storm).toBe("WP15");
  expect(track.fixes).toEqual(expected);
  // Southern and western hemispheres are negative.
  const south = readBestTrack("b.dat", "SH, 07, 2019031200,   , BEST,   0,  155S, 1702W,  65,  975, TY");
  expect(south.fixes[0]).toMatchObject({ latitudeDeg: -15.5, longitudeDeg: -170.2 });
});

test("a plain CSV with time, lat and lon (wind and pressure optional)", () => {
  const text = "time,lat,lon\n2017-08-23T00:00:00Z,21.5,114.5\n2017-08-22T18:00:00Z,21.0,115.9\n";
  const track = readBestTrack("t.csv", text);
  expect(track.format).toBe("CSV");
  // Sorted by time.
  expect(track.fixes).toEqual([
    { timeMs: Date.UTC(2017, 7, 22, 18), latitudeDeg: 21, longitudeDeg: 115.9 },
    { timeMs: Date.UTC(2017, 7, 23), latitudeDeg: 21.5, longitudeDeg: 114.5 },
  ]);
});

test("files the reader refuses, each naming the file, and the line where there is one", () => {
  expect(() => readBestTrack("a.txt", "hello\nworld")).toThrow(/a\.txt: not a track file this tool reads/);
  expect(() => readBestTrack("a.csv", "time,lat,lon\n")).toThrow(/a\.csv: holds no track fix/);
  expect(() => readBestTrack("a.csv", "time,lat,lon\nyesterday,20,120\n")).toThrow(
    /a\.csv: line 2: time must be an ISO 8601 UTC time, got "yesterday"/,
  );
  expect(() => readBestTrack("a.csv", "time,lat,lon\n2017-08-23T00:00:00Z,95,120\n")).toThrow(
    /a\.csv: line 2: position 95, 120 is not a latitude/,
  );
  expect(() =>
    readBestTrack("a.csv", "time,lat,lon\n2017-08-23T00:00:00Z,20,120\n2017-08-23T00:00:00Z,21,121\n"),
  ).toThrow(/a\.csv: line 3: a second position for 2017-08-23T00:00:00\.000Z \(21, 121; before: 20, 120\)/);
  expect(() => readBestTrack("b.dat", "WP, 15, 2017082300,   , BEST,   0, 215X, 1145E,  90,  956")).toThrow(
    /b\.dat: line 1: position "215X" is not tenths of a degree with N or S/,
  );
  expect(() => readBestTrack("b.dat", "WP, 15, 2017083124,   , BEST,   0, 215N, 1145E,  90,  956")).toThrow(
    /b\.dat: line 1: "2017083124" is not a date and hour YYYYMMDDHH/,
  );
  const twoTechniques = [
    "WP, 15, 2017082300,   , BEST,   0, 215N, 1145E,  90,  956",
    "WP, 15, 2017082300,   , CARQ,   0, 216N, 1144E,  90,  956",
  ].join("\n");
  expect(() => readBestTrack("b.dat", twoTechniques)).toThrow(/holds analyses of 2 techniques \(BEST, CARQ\)/);
});
