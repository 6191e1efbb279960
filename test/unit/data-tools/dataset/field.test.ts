import { DataError, UsageError } from "../../../../data-tools/errors.js";
import { openField } from "../../../../data-tools/dataset/field.js";
import { isaDensityKgM3 } from "../../../../data-tools/dataset/omega.js";
import { pressureToHeightM } from "../../../../data-tools/dataset/vertical.js";
import { coordinate, fakeFile } from "./fake-netcdf.js";
import { ERA5_DIMS, era5File, fakeDeps as deps, ncepFile, omega, windU, windV } from "./fake-fields.js";

const cell = (nx: number, ny: number, x: number, y: number, z: number) => x + nx * (y + ny * z);

describe("openField: u and v in two files on a global −180..180 grid, bbox across 180°", () => {
  const files = () => [
    ncepFile("uwnd.nc", "uwnd", "eastward_wind", windU),
    ncepFile("vwnd.nc", "vwnd", "northward_wind", windV),
  ];
  const bbox = { west: 170, south: 0, east: -170, north: 30 };

  test("the grid runs 170 … 190, south→north, levels by height", async () => {
    const field = await openField(["uwnd.nc", "vwnd.nc"], { bbox }, deps(files()));
    expect(field.grid.longitude).toEqual({ start: 170, step: 2.5, count: 9 });
    expect(field.grid.latitude).toEqual({ start: 0, step: 2.5, count: 13 });
    expect(field.grid.vertical).toEqual({
      name: "level",
      units: "millibar",
      values: [850, 500, 200],
      heightSource: "standard-atmosphere",
    });
    expect(field.grid.heights).toEqual([850, 500, 200].map(pressureToHeightM));
    expect(field.times).toEqual(["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"]);
    expect(field.variables.map((variable) => `${variable.name}:${variable.role}`)).toEqual([
      "u:u",
      "v:v",
      "speed:speed",
    ]);
    expect(field.provenance.conversions).toEqual(
      expect.arrayContaining(["latitude: flipped to south→north", "speed: derived as hypot(u, v)"]),
    );
  });

  test("every cell of u, v and speed equals the formula at its coordinates", async () => {
    const field = await openField(["uwnd.nc", "vwnd.nc"], { bbox }, deps(files()));
    const { longitude, latitude } = field.grid;
    for (const t of [0, 1]) {
      const [u, v, speed] = [
        await field.readSlab("u", t),
        await field.readSlab("v", t),
        await field.readSlab("speed", t),
      ];
      [850, 500, 200].forEach((level, z) => {
        for (let y = 0; y < latitude.count; y++) {
          for (let x = 0; x < longitude.count; x++) {
            const lon = longitude.start + x * longitude.step;
            const stored = lon >= 180 ? lon - 360 : lon; // the file's representation of 170 … 190
            const lat = latitude.start + y * latitude.step;
            const index = cell(longitude.count, latitude.count, x, y, z);
            expect(u[index]).toBeCloseTo(windU(t * 6, level, lat, stored), 4);
            expect(v[index]).toBeCloseTo(windV(t * 6, level, lat, stored), 4);
            expect(speed[index]).toBeCloseTo(Math.hypot(u[index], v[index]), 5);
          }
        }
      });
    }
  });

  test("reads only the bbox: two column ranges, the bbox rows, one time step", async () => {
    const opened = files();
    const field = await openField(["uwnd.nc", "vwnd.nc"], { bbox }, deps(opened));
    opened[0].reads.length = 0;
    await field.readSlab("u", 1);
    expect(opened[0].reads).toEqual([
      { name: "uwnd", start: [1, 0, 24, 140], count: [1, 3, 13, 4] },
      { name: "uwnd", start: [1, 0, 24, 0], count: [1, 3, 13, 5] },
    ]);
    await field.close();
    expect(opened.every((file) => file.closed)).toBe(true);
  });

  test("the same variable in two files is refused, naming both", async () => {
    const twice = [ncepFile("a.nc", "uwnd", "eastward_wind", windU), ncepFile("b.nc", "uwnd", "eastward_wind", windU)];
    await expect(openField(["a.nc", "b.nc"], {}, deps(twice))).rejects.toThrow(
      'variable "uwnd" is in more than one file (a.nc and b.nc); pass only one of them',
    );
  });
});

describe("openField: ERA5 with omega, geopotential and another dimension order", () => {
  test("heights from z/g0, w from omega, every cell checked", async () => {
    const field = await openField(["era5.nc"], {}, deps([era5File()]));
    expect(field.grid.vertical.heightSource).toBe("geopotential");
    [1000, 850, 500].forEach((level, z) =>
      expect(field.grid.heights[z]).toBeCloseTo(pressureToHeightM(level) + 100, 2),
    );
    expect(field.variables.find((variable) => variable.name === "w")).toMatchObject({ role: "w", units: "m s-1" });
    expect(field.provenance.conversions).toContain(
      "w: omega (Pa s-1) to m s-1 as w = −ω/(ρ g), ρ from the standard atmosphere at each level",
    );
    const { longitude, latitude } = field.grid;
    const u = await field.readSlab("u", 2);
    const w = await field.readSlab({ name: "w" }, 2);
    [1000, 850, 500].forEach((level, z) => {
      for (let y = 0; y < latitude.count; y++) {
        for (let x = 0; x < longitude.count; x++) {
          const [lon, lat] = [longitude.start + x * longitude.step, latitude.start + y * latitude.step];
          const index = cell(longitude.count, latitude.count, x, y, z);
          expect(u[index]).toBeCloseTo(windU(12, level, lat, lon), 4);
          const expectedW = -omega(12, level, lat, lon) / (isaDensityKgM3(level) * 9.80665);
          expect(w[index]).toBeCloseTo(expectedW, 6);
        }
      }
    });
  });

  test("--levels, --time, --resolution and --time-step shape the grid and times", async () => {
    const options = {
      levels: [500, 1000],
      timeRange: { startMs: Date.UTC(2017, 7, 22, 6), endMs: Date.UTC(2017, 7, 22, 12) },
      resolutionDeg: 1,
      timeStepHours: 3,
    };
    const field = await openField(["era5.nc"], options, deps([era5File()]));
    expect(field.grid.vertical.values).toEqual([1000, 500]);
    expect(field.grid.longitude).toEqual({ start: 110, step: 1, count: 6 });
    expect(field.grid.latitude).toEqual({ start: 21, step: 1, count: 5 });
    expect(field.times).toEqual(["2017-08-22T06:00:00Z", "2017-08-22T09:00:00Z", "2017-08-22T12:00:00Z"]);
    const u = await field.readSlab("u", 1);
    // 9 h is half-way between the 6 h and 12 h steps: the formula at t = 9 (it is linear in t and space).
    expect(u[cell(6, 5, 2, 3, 1)]).toBeCloseTo(windU(9, 500, 24, 112), 4);
  });

  test("--vars adds a scalar, tiled with its own name and units", async () => {
    const t = {
      name: "t",
      dimensions: ERA5_DIMS,
      attributes: { units: "K", long_name: "Temperature" },
      values: ([x]: number[]) => 280 + x,
    };
    const field = await openField(["era5.nc"], { vars: ["t"] }, deps([era5File("era5.nc", [t])]));
    expect(field.variables.at(-1)).toEqual({ name: "t", role: "scalar", units: "K", longName: "Temperature" });
    expect((await field.readSlab("t", 0))[3]).toBe(283);
  });
});

describe("openField: bad input", () => {
  test("no u/v lists what the files have and the flags to name them", async () => {
    const file = fakeFile("t.nc", { lat: 2, lon: 2 }, [
      coordinate("lat", [0, 1], { units: "degrees_north" }),
      coordinate("lon", [0, 1], { units: "degrees_east" }),
      { name: "t", dimensions: ["lat", "lon"], attributes: {}, values: () => 1 },
    ]);
    const opening = openField(["t.nc"], {}, deps([file]));
    await expect(opening).rejects.toThrow(DataError);
    await expect(openField(["t.nc"], {}, deps([file]))).rejects.toThrow(
      "t.nc: no u and v wind component found (the files have: t (t.nc)); name them with --u NAME --v NAME",
    );
  });

  test("an ensemble dimension names itself and --select; --select picks the member", async () => {
    const member = (formula: typeof windU) => ({
      dimensions: ["number", "valid_time", "pressure_level", "latitude", "longitude"],
      values: ([m, t, , y, x]: number[]) => formula(t * 6, 850, 20 + y, 110 + x) + m,
    });
    const file = fakeFile("ens.nc", { number: 3, valid_time: 1, pressure_level: 1, latitude: 2, longitude: 2 }, [
      coordinate("number", [0, 1, 2], { standard_name: "realization" }),
      coordinate("valid_time", [1503360000], { units: "seconds since 1970-01-01" }),
      coordinate("pressure_level", [850], { units: "hPa" }),
      coordinate("latitude", [20, 21], { units: "degrees_north" }),
      coordinate("longitude", [110, 111], { units: "degrees_east" }),
      { name: "u", attributes: { standard_name: "eastward_wind" }, ...member(windU) },
      { name: "v", attributes: { standard_name: "northward_wind" }, ...member(windV) },
    ]);
    await expect(openField(["ens.nc"], {}, deps([file]))).rejects.toThrow(
      'ens.nc: "u" has an extra dimension "number" of size 3; pick one index with --select number=INDEX (0…2)',
    );
    const field = await openField(["ens.nc"], { select: { number: 2 } }, deps([file]));
    expect((await field.readSlab("u", 0))[0]).toBeCloseTo(windU(0, 850, 20, 110) + 2, 5);
    await expect(openField(["ens.nc"], { select: { number: 3 } }, deps([file]))).rejects.toThrow(UsageError);
  });

  test("two latitude-like dimensions are an unknown dimension order", async () => {
    const file = fakeFile("odd.nc", { lat: 2, y: 2 }, [
      coordinate("lat", [0, 1], { units: "degrees_north" }),
      coordinate("y", [0, 1], { units: "degrees_north" }),
      { name: "u", dimensions: ["lat", "y"], attributes: { standard_name: "eastward_wind" }, values: () => 1 },
      { name: "v", dimensions: ["lat", "y"], attributes: { standard_name: "northward_wind" }, values: () => 1 },
    ]);
    await expect(openField(["odd.nc"], {}, deps([file]))).rejects.toThrow(
      'odd.nc: unknown dimension order for "u" (lat, y): both "lat" and "y" look like latitude',
    );
  });

  test("a variable with every value missing is refused at its time step", async () => {
    const file = era5File("nan.nc", [], () => NaN);
    const field = await openField(["nan.nc"], {}, deps([file]));
    await expect(field.readSlab("w", 0)).rejects.toThrow(
      'nan.nc: "w" has no valid value at 2017-08-22T00:00:00Z in the selected domain (all values missing)',
    );
  });

  test("a bbox or a time range outside the data is refused", async () => {
    await expect(
      openField(["era5.nc"], { bbox: { west: 0, south: 0, east: 10, north: 10 } }, deps([era5File()])),
    ).rejects.toThrow("era5.nc: --bbox 0,0,10,10 is outside the data (its longitude covers 110 … 115)");
    const timeRange = { startMs: Date.UTC(2020, 0, 1), endMs: Date.UTC(2020, 0, 2) };
    await expect(openField(["era5.nc"], { timeRange }, deps([era5File()]))).rejects.toThrow(/selects no time step/);
  });
});

describe("openField: a single level on a CF scalar coordinate (NCEP/NCAR's 200 hPa monthly means)", () => {
  /** uwnd.nc / vwnd.nc as windspharm ships them: (time, lat, lon), `coordinates = "level"`, `level = 200 millibar`. */
  const monthly = (path: string, name: string, standardName: string, scalar: { units: string; value: number }) =>
    fakeFile(path, { time: 1, lat: 5, lon: 6 }, [
      coordinate("time", [HOURS_1800_AUG22], { units: "hours since 1800-1-1 00:00:0.0" }),
      coordinate("lat", [40, 30, 20, 10, 0], { units: "degrees_north" }),
      coordinate("lon", [100, 110, 120, 130, 140, 150], { units: "degrees_east" }),
      {
        name: "level",
        dimensions: [],
        attributes: { units: scalar.units, positive: "down" },
        values: () => scalar.value,
      },
      {
        name,
        dimensions: ["time", "lat", "lon"],
        attributes: { units: "m/s", standard_name: standardName, coordinates: "level" },
        values: ([, y, x]) => 20 + y + x,
      },
    ]);
  const HOURS_1800_AUG22 = (Date.UTC(2017, 7, 22) - Date.UTC(1800, 0, 1)) / 3_600_000;
  const pair = (scalar: { units: string; value: number }) => [
    monthly("uwnd.nc", "uwnd", "eastward_wind", scalar),
    monthly("vwnd.nc", "vwnd", "northward_wind", scalar),
  ];

  test("200 hPa goes to 11.8 km (standard atmosphere), not 0 m", async () => {
    const field = await openField(["uwnd.nc", "vwnd.nc"], {}, deps(pair({ units: "millibar", value: 200 })));
    expect(field.grid.vertical).toEqual({
      name: "level",
      units: "millibar",
      values: [200],
      heightSource: "standard-atmosphere",
    });
    expect(field.grid.heights[0]).toBeCloseTo(11_784, -1);
    expect(Math.abs(field.grid.heights[0] - 11_800)).toBeLessThan(100);
    expect(field.provenance.conversions).toEqual(
      expect.arrayContaining([
        'height: the scalar coordinate "level" = 200 millibar, 11784 m in the standard atmosphere',
      ]),
    );
  });

  test("a height scalar coordinate is the level's height; a scalar that is not vertical changes nothing", async () => {
    const field = await openField(["uwnd.nc", "vwnd.nc"], {}, deps(pair({ units: "km", value: 5 })));
    expect(field.grid.heights).toEqual([5000]);
    expect(field.grid.vertical.heightSource).toBe("height");
    const dated = await openField(["uwnd.nc", "vwnd.nc"], {}, deps(pair({ units: "days", value: 3 })));
    expect(dated.grid.vertical.heightSource).toBe("single-level");
    expect(dated.grid.heights).toEqual([0]);
  });
});
