import { openNetCDF } from "../../../../data-tools/readers/open.js";
import type { NetCDFFile } from "../../../../data-tools/readers/types.js";
import {
  SECONDS_2017_08_22,
  T_HOURS,
  axis,
  expectGrid,
  fixture,
  float32Tolerance,
  geopotential,
  omega,
  windU,
  windV,
  list,
} from "./fixture-formulas.js";

async function withFile<T>(name: string, body: (file: NetCDFFile) => Promise<T>): Promise<T> {
  const file = await openNetCDF(fixture(name));
  try {
    return await body(file);
  } finally {
    await file.close();
  }
}

const HIDDEN = [
  "DIMENSION_LIST",
  "REFERENCE_LIST",
  "CLASS",
  "NAME",
  "_Netcdf4Dimid",
  "_Netcdf4Coordinates",
  "_NCProperties",
];

describe("era5-cds-new.nc (NetCDF4 as the CDS delivers since 2024)", () => {
  const axes = { t: T_HOURS, level: [1000, 850, 500, 200], lat: axis(25, -0.5, 21), lon: axis(110, 0.5, 21) };

  it("maps dimension scales to dimensions and lists scalar and string variables", async () => {
    await withFile("era5-cds-new.nc", async (file) => {
      expect(file.format).toBe("netcdf4");
      expect(file.dimensions).toEqual([
        { name: "valid_time", size: 3, unlimited: false },
        { name: "pressure_level", size: 4, unlimited: false },
        { name: "latitude", size: 21, unlimited: false },
        { name: "longitude", size: 21, unlimited: false },
      ]);
      const byName = Object.fromEntries(file.variables.map((v) => [v.name, v]));
      expect(Object.keys(byName).sort()).toEqual(
        ["expver", "latitude", "longitude", "number", "pressure_level", "u", "v", "valid_time", "w", "z"].sort(),
      );
      expect(byName.number).toMatchObject({ dimensions: [], shape: [], type: "int64" });
      expect(byName.expver).toMatchObject({ dimensions: ["valid_time"], shape: [3], type: "string" });
      expect(byName.valid_time).toMatchObject({ dimensions: ["valid_time"], type: "int64" });
      expect(byName.w).toMatchObject({
        dimensions: ["valid_time", "pressure_level", "latitude", "longitude"],
        shape: [3, 4, 21, 21],
        type: "float",
        attributes: { standard_name: "lagrangian_tendency_of_air_pressure", units: "Pa s**-1", GRIB_paramId: 131 },
      });
      expect(byName.u.attributes._FillValue).toBeNaN();
      for (const variable of file.variables) {
        for (const hidden of HIDDEN) expect(variable.attributes).not.toHaveProperty(hidden);
      }
      expect(file.globalAttributes).toEqual({
        GRIB_centre: "ecmf",
        Conventions: "CF-1.7",
        institution: "European Centre for Medium-Range Weather Forecasts",
      });
    });
  });

  it("reads int64 valid_time exactly, the scalar number and the coordinates", async () => {
    await withFile("era5-cds-new.nc", async (file) => {
      const seconds = T_HOURS.map((t) => SECONDS_2017_08_22 + t * 3600);
      expect(Array.from(await file.readCoordinate("valid_time"))).toEqual(seconds);
      expect(Array.from((await file.readRaw("valid_time")) as BigInt64Array)).toEqual(seconds.map(BigInt));
      expect(Array.from((await file.readRaw("number")) as BigInt64Array)).toEqual([0n]);
      expect(Array.from(await file.read("number"))).toEqual([0]);
      expect(Array.from(await file.readCoordinate("pressure_level"))).toEqual(axes.level);
      expect(Array.from(await file.readCoordinate("latitude"))).toEqual(axes.lat);
      expect(Array.from(await file.readCoordinate("longitude"))).toEqual(axes.lon);
    });
  });

  it.each([
    [
      "u",
      windU,
      [
        [0, 0, 0, 0],
        [2, 3, 20, 20],
      ],
    ],
    ["v", windV, []],
    ["w", omega, []],
    ["z", geopotential, []],
  ] as const)("decodes %s to the formula with NaN where the CDS left a NaN fill", async (name, formula, missing) => {
    await withFile("era5-cds-new.nc", async (file) => {
      expectGrid(
        await file.read(name),
        axes,
        formula,
        float32Tolerance,
        missing.map((cell) => [...cell]),
      );
    });
  });

  it("reads hyperslabs of the chunked zlib variables equal to the matching part of a full read", async () => {
    await withFile("era5-cds-new.nc", async (file) => {
      const full = await file.read("z");
      const start = [1, 1, 4, 6];
      const count = [2, 2, 9, 13];
      const slab = await file.read("z", start, count);
      let index = 0;
      for (let t = 1; t < 3; t++)
        for (let k = 1; k < 3; k++)
          for (let y = 4; y < 13; y++)
            for (let x = 6; x < 19; x++, index++) expect(slab[index]).toBe(full[((t * 4 + k) * 21 + y) * 21 + x]);
      expect(index).toBe(slab.length);
    });
  });
});

describe("height-levels.nc (NetCDF4 classic model, metres, U/V)", () => {
  const axes = { t: [0, 6], level: [100, 500, 1000, 3000], lat: axis(0, 2, 16), lon: axis(170, 1, 21) };

  it("has an unlimited time, a dimension without a coordinate variable, and ascending latitude", async () => {
    await withFile("height-levels.nc", async (file) => {
      expect(file.dimensions).toEqual([
        { name: "time", size: 2, unlimited: true },
        { name: "height", size: 4, unlimited: false },
        { name: "lat", size: 16, unlimited: false },
        { name: "lon", size: 21, unlimited: false },
        { name: "nv", size: 2, unlimited: false },
      ]);
      expect(file.variables.map((v) => v.name)).not.toContain("nv");
      expect(file.variables.find((v) => v.name === "time_bnds")!.dimensions).toEqual(["time", "nv"]);
      expect(list(await file.readRaw("time_bnds"))).toEqual([-3, 3, 3, 9]);
      expect(Array.from(await file.readCoordinate("lon"))).toEqual(axes.lon);
    });
  });

  it("turns the _FillValue and values outside valid_range into NaN", async () => {
    await withFile("height-levels.nc", async (file) => {
      expect((await file.readRaw("U", [1, 0, 0, 0], [1, 1, 1, 1]))[0]).toBe(500);
      expectGrid(await file.read("U"), axes, windU, float32Tolerance, [
        [0, 1, 2, 3],
        [1, 0, 0, 0],
      ]);
      expectGrid(await file.read("V"), axes, windV, float32Tolerance);
    });
  });
});

describe("ensemble.nc (extra number dimension)", () => {
  it("gives u five dimensions and member m the formula plus m", async () => {
    await withFile("ensemble.nc", async (file) => {
      const u = file.variables.find((v) => v.name === "u")!;
      expect(u.dimensions).toEqual(["number", "valid_time", "pressure_level", "latitude", "longitude"]);
      expect(u.shape).toEqual([3, 2, 2, 6, 6]);
      const axes = { t: [0, 6], level: [850, 500], lat: axis(25, -1, 6), lon: axis(110, 1, 6) };
      for (const member of [0, 1, 2]) {
        const values = await file.read("u", [member, 0, 0, 0, 0], [1, 2, 2, 6, 6]);
        const formula = (t: number, k: number, y: number, x: number) => windU(t, k, y, x) + member;
        expectGrid(values, axes, formula, float32Tolerance);
      }
    });
  });
});
