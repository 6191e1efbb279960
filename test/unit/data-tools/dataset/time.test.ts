import { DataError } from "../../../../data-tools/errors.js";
import { cfTimesToMs, isoFromMs, parseReferenceDate, selectTimeRange } from "../../../../data-tools/dataset/time.js";

const HATO_MS = Date.UTC(2017, 7, 22, 0, 0, 0);
const iso = (ms: number[]) => ms.map(isoFromMs);

describe("CF time units", () => {
  test("new CDS: int64 seconds since 1970-01-01", () => {
    // int64 reaches us as float64 (exact below 2^53), as readCoordinate returns it.
    const seconds = [1503360000n, 1503381600n].map(Number);
    const times = cfTimesToMs(seconds, "seconds since 1970-01-01", "proleptic_gregorian", "a.nc", "valid_time");
    expect(iso(times)).toEqual(["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"]);
  });

  test("legacy CDS: int32 hours since 1900-01-01 00:00:00.0", () => {
    const hours1900 = (HATO_MS - Date.UTC(1900, 0, 1)) / 3_600_000;
    const times = cfTimesToMs(
      [hours1900, hours1900 + 12],
      "hours since 1900-01-01 00:00:00.0",
      "gregorian",
      "a.nc",
      "time",
    );
    expect(iso(times)).toEqual(["2017-08-22T00:00:00Z", "2017-08-22T12:00:00Z"]);
  });

  test("NCEP: float hours since 1800-1-1 00:00:0.0, days and minutes", () => {
    const hours1800 = (HATO_MS - Date.UTC(1800, 0, 1)) / 3_600_000;
    expect(iso(cfTimesToMs([hours1800], "hours since 1800-1-1 00:00:0.0", undefined, "u.nc", "time"))).toEqual([
      "2017-08-22T00:00:00Z",
    ]);
    expect(iso(cfTimesToMs([1.25], "days since 2017-08-21", undefined, "u.nc", "time"))).toEqual([
      "2017-08-22T06:00:00Z",
    ]);
    expect(iso(cfTimesToMs([90], "minutes since 2017-08-22T00:00:00Z", undefined, "u.nc", "time"))).toEqual([
      "2017-08-22T01:30:00Z",
    ]);
  });

  test("a reference with a zone offset is converted to UTC", () => {
    expect(parseReferenceDate("2017-08-22 08:00:00 +08:00")).toBe(HATO_MS);
    expect(parseReferenceDate("0001-01-01")).toBe(Date.UTC(2000, 0, 1) - 730119 * 86_400_000);
  });

  test("a value outside any calendar date (a corrupted coordinate, found by the Zarr fuzz) is refused", () => {
    expect(() => cfTimesToMs([0, 3e12], "hours since 1900-01-01", undefined, "t.zarr", "time")).toThrow(
      't.zarr: time coordinate "time" has 3000000000000 hours since 1900-01-01 at index 1, outside any calendar date',
    );
  });

  test("float noise in hours does not reach the ISO string", () => {
    expect(iso(cfTimesToMs([6.0000000001], "hours since 2017-08-22", undefined, "a.nc", "time"))).toEqual([
      "2017-08-22T06:00:00Z",
    ]);
  });

  test.each([
    ["hours after 1900-01-01", undefined, /time units "hours after 1900-01-01"/],
    ["fortnights since 1900-01-01", undefined, /not "<seconds\|minutes\|hours\|days> since <date>"/],
    ["hours since 1900-01-01", "noleap", /calendar "noleap" is not supported/],
  ])("units %s (calendar %s) are refused with the file named", (units, calendar, message) => {
    expect(() => cfTimesToMs([0], units, calendar, "bad.nc", "time")).toThrow(DataError);
    expect(() => cfTimesToMs([0], units, calendar, "bad.nc", "time")).toThrow(/^bad\.nc: /);
    expect(() => cfTimesToMs([0], units, calendar, "bad.nc", "time")).toThrow(message);
  });

  test("duplicated or decreasing times are refused", () => {
    expect(() => cfTimesToMs([0, 6, 6], "hours since 2017-08-22", undefined, "d.nc", "time")).toThrow(
      'd.nc: time coordinate "time" has a duplicated value at index 2 (2017-08-22T06:00:00Z)',
    );
    expect(() => cfTimesToMs([6, 0], "hours since 2017-08-22", undefined, "d.nc", "time")).toThrow(
      /a decreasing value/,
    );
  });
});

describe("--time selection", () => {
  const times = [0, 6, 12, 18].map((hours) => HATO_MS + hours * 3_600_000);

  test("keeps the steps inside the inclusive range", () => {
    const range = { startMs: HATO_MS + 5 * 3_600_000, endMs: HATO_MS + 12 * 3_600_000 };
    expect(selectTimeRange(times, range, "a.nc")).toEqual({ first: 1, count: 2 });
    expect(selectTimeRange(times, undefined, "a.nc")).toEqual({ first: 0, count: 4 });
  });

  test("a range outside the data names the file and what the data covers", () => {
    const range = { startMs: Date.UTC(2018, 0, 1), endMs: Date.UTC(2018, 0, 2) };
    expect(() => selectTimeRange(times, range, "a.nc")).toThrow(
      "a.nc: --time 2018-01-01T00:00:00Z/2018-01-02T00:00:00Z selects no time step " +
        "(the data covers 2017-08-22T00:00:00Z … 2017-08-22T18:00:00Z)",
    );
  });
});
