// Fake NetCDF files in the two common layouts, with fields given as formulas of the
// physical coordinates (t in hours since 2017-08-22T00Z), shared by the field and build tests.
import { DataError } from "../../../../data-tools/errors.js";
import type { FieldDependencies } from "../../../../data-tools/dataset/field.js";
import { pressureToHeightM } from "../../../../data-tools/dataset/vertical.js";
import { coordinate, fakeFile, range, rolesByStandardName, type FakeFile, type FakeVariable } from "./fake-netcdf.js";

export type Formula = (t: number, level: number, lat: number, lon: number) => number;
export const windU: Formula = (t, level, lat, lon) => 10 + 0.1 * lat - 0.05 * lon + 0.01 * level + 0.1 * t;
export const windV: Formula = (t, level, lat, lon) => -5 + 0.2 * lat + 0.03 * lon - 0.005 * level - 0.05 * t;
export const omega: Formula = (t, level, lat, lon) => 0.002 * lat - 0.001 * lon + 0.0001 * level - 0.001 * t;
const HOURS_1800 = (Date.UTC(2017, 7, 22) - Date.UTC(1800, 0, 1)) / 3_600_000;

/** openField's dependencies serving the given fake files. */
export const fakeDeps = (files: FakeFile[]): FieldDependencies => ({
  openNetCDF: async (path: string) => {
    const file = files.find((candidate) => candidate.path === path);
    if (!file) throw new DataError(path, "no such file");
    // The fake has the reader's shape; its element type names are looser than the reader's union.
    return file as unknown as Awaited<ReturnType<FieldDependencies["openNetCDF"]>>;
  },
  detectRoles: rolesByStandardName,
});

/** NCEP style: one variable per file, global −180..177.5 grid, north→south, levels 200, 500, 850 hPa. */
export function ncepFile(path: string, name: string, standardName: string, formula: Formula) {
  const lon = range(-180, 2.5, 144);
  const lat = range(90, -2.5, 73);
  const level = [200, 500, 850];
  const time = [HOURS_1800, HOURS_1800 + 6];
  return fakeFile(path, { time: 2, level: 3, lat: 73, lon: 144 }, [
    coordinate("time", time, { units: "hours since 1800-1-1 00:00:0.0" }),
    coordinate("level", level, { units: "millibar" }),
    coordinate("lat", lat, { units: "degrees_north" }),
    coordinate("lon", lon, { units: "degrees_east" }),
    {
      name,
      dimensions: ["time", "level", "lat", "lon"],
      attributes: { units: "m/s", standard_name: standardName },
      values: ([t, k, y, x]) => formula(time[t] - HOURS_1800, level[k], lat[y], lon[x]),
    },
  ]);
}

/** The dimensions of era5File's data variables: an unusual order on purpose. */
export const ERA5_DIMS = ["longitude", "latitude", "valid_time", "pressure_level"];

/**
 * ERA5 style (lon, lat, time, level) with omega and geopotential; 110…115° E, 25…21° N, 1000/850/500 hPa, 0/6/12 h.
 * @param omegaValues replaces the omega formula of `w` (index order as ERA5_DIMS)
 */
export function era5File(path = "era5.nc", extra: FakeVariable[] = [], omegaValues?: FakeVariable["values"]) {
  const lon = range(110, 0.5, 11);
  const lat = range(25, -0.5, 9);
  const level = [1000, 850, 500];
  const field =
    (formula: Formula) =>
    ([x, y, t, k]: number[]) =>
      formula(t * 6, level[k], lat[y], lon[x]);
  return fakeFile(path, { longitude: 11, latitude: 9, valid_time: 3, pressure_level: 3 }, [
    coordinate(
      "valid_time",
      [0, 6, 12].map((hours) => 1503360000 + hours * 3600),
      {
        units: "seconds since 1970-01-01",
        standard_name: "time",
      },
    ),
    coordinate("pressure_level", level, { units: "hPa", standard_name: "air_pressure" }),
    coordinate("latitude", lat, { units: "degrees_north", standard_name: "latitude" }),
    coordinate("longitude", lon, { units: "degrees_east", standard_name: "longitude" }),
    {
      name: "u",
      dimensions: ERA5_DIMS,
      attributes: { standard_name: "eastward_wind", units: "m s**-1" },
      values: field(windU),
    },
    {
      name: "v",
      dimensions: ERA5_DIMS,
      attributes: { standard_name: "northward_wind", units: "m s**-1" },
      values: field(windV),
    },
    {
      name: "w",
      dimensions: ERA5_DIMS,
      attributes: { standard_name: "lagrangian_tendency_of_air_pressure", units: "Pa s**-1" },
      values: omegaValues ?? field(omega),
    },
    {
      name: "z",
      dimensions: ERA5_DIMS,
      attributes: { standard_name: "geopotential", units: "m**2 s**-2" },
      // 9.80665 × (ISA height + 100 m): the heights must come out 100 m above the ISA ones.
      values: ([, , , k]) => 9.80665 * (pressureToHeightM(level[k]) + 100),
    },
    ...extra,
  ]);
}
