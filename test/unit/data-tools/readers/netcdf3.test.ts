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

const HOURS_1900_TO_2017_08_22 = (Date.UTC(2017, 7, 22) - Date.UTC(1900, 0, 1)) / 3_600_000;
const HOURS_1800_TO_2017_08_22 = (Date.UTC(2017, 7, 22) - Date.UTC(1800, 0, 1)) / 3_600_000;

async function withFile<T>(name: string, body: (file: NetCDFFile) => Promise<T>): Promise<T> {
  const file = await openNetCDF(fixture(name));
  try {
    return await body(file);
  } finally {
    await file.close();
  }
}

/** Packed int16: half a packing step, plus float32 rounding of the decoded value. */
function packedTolerance(file: NetCDFFile, name: string) {
  const scale = file.variables.find((variable) => variable.name === name)?.attributes.scale_factor as number;
  return (expected: number) => scale / 2 + float32Tolerance(expected);
}

describe("era5-legacy.nc (NetCDF3 64-bit offset, int16 packed)", () => {
  const axes = { t: T_HOURS, level: [200, 500, 850, 1000], lat: axis(25, -0.5, 21), lon: axis(110, 0.5, 21) };

  it("lists the dimensions with time unlimited and the variables with their types", async () => {
    await withFile("era5-legacy.nc", async (file) => {
      expect(file.format).toBe("netcdf3-64bit-offset");
      expect(file.dimensions).toEqual([
        { name: "longitude", size: 21, unlimited: false },
        { name: "latitude", size: 21, unlimited: false },
        { name: "level", size: 4, unlimited: false },
        { name: "time", size: 3, unlimited: true },
      ]);
      expect(file.variables.map((v) => [v.name, v.type, v.shape])).toEqual([
        ["longitude", "float", [21]],
        ["latitude", "float", [21]],
        ["level", "int", [4]],
        ["time", "int", [3]],
        ["z", "short", [3, 4, 21, 21]],
        ["u", "short", [3, 4, 21, 21]],
        ["v", "short", [3, 4, 21, 21]],
        ["w", "short", [3, 4, 21, 21]],
      ]);
      const u = file.variables.find((v) => v.name === "u")!;
      expect(u.dimensions).toEqual(["time", "level", "latitude", "longitude"]);
      expect(u.attributes).toMatchObject({ _FillValue: -32767, missing_value: -32767, units: "m s**-1" });
      expect(typeof u.attributes.scale_factor).toBe("number");
      expect(file.globalAttributes).toEqual({ Conventions: "CF-1.6" });
    });
  });

  it("decodes the coordinates", async () => {
    await withFile("era5-legacy.nc", async (file) => {
      expect(Array.from(await file.readCoordinate("time"))).toEqual(T_HOURS.map((t) => HOURS_1900_TO_2017_08_22 + t));
      expect(Array.from(await file.readCoordinate("level"))).toEqual(axes.level);
      expect(Array.from(await file.readCoordinate("latitude"))).toEqual(axes.lat);
      expect(Array.from(await file.readCoordinate("longitude"))).toEqual(axes.lon);
    });
  });

  it.each([
    [
      "u",
      windU,
      [
        [1, 2, 3, 4],
        [2, 0, 20, 0],
      ],
    ],
    [
      "v",
      windV,
      [
        [1, 2, 3, 4],
        [2, 0, 20, 0],
      ],
    ],
    ["w", omega, []],
    ["z", geopotential, []],
  ] as const)(
    "unpacks %s to the formula within the packing error, missing cells NaN",
    async (name, formula, missing) => {
      await withFile("era5-legacy.nc", async (file) => {
        const values = await file.read(name);
        expectGrid(
          values,
          axes,
          formula,
          packedTolerance(file, name),
          missing.map((cell) => [...cell]),
        );
      });
    },
  );

  it("returns the raw int16 with the fill code where the cell is missing", async () => {
    await withFile("era5-legacy.nc", async (file) => {
      const raw = await file.readRaw("u", [1, 2, 3, 4], [1, 1, 1, 2]);
      expect(raw).toBeInstanceOf(Int16Array);
      expect(raw[0]).toBe(-32767);
      expect(raw[1]).not.toBe(-32767);
    });
  });

  it("reads hyperslabs equal to the matching part of a full read", async () => {
    await withFile("era5-legacy.nc", async (file) => {
      const full = await file.read("v");
      const slabs: [number[], number[]][] = [
        [
          [0, 0, 0, 0],
          [3, 4, 21, 21],
        ],
        [
          [1, 0, 0, 0],
          [1, 4, 21, 21],
        ],
        [
          [2, 1, 0, 0],
          [1, 2, 21, 21],
        ],
        [
          [0, 3, 5, 7],
          [3, 1, 4, 9],
        ],
        [
          [1, 2, 20, 20],
          [2, 2, 1, 1],
        ],
        [
          [0, 0, 3, 0],
          [3, 4, 2, 21],
        ],
      ];
      for (const [start, count] of slabs) {
        const slab = await file.read("v", start, count);
        expect(slab.length).toBe(count.reduce((a, b) => a * b, 1));
        let index = 0;
        for (let t = start[0]; t < start[0] + count[0]; t++)
          for (let k = start[1]; k < start[1] + count[1]; k++)
            for (let y = start[2]; y < start[2] + count[2]; y++)
              for (let x = start[3]; x < start[3] + count[3]; x++, index++) {
                expect(Object.is(slab[index], full[((t * 4 + k) * 21 + y) * 21 + x])).toBe(true);
              }
      }
    });
  });
});

describe("uwnd.nc and vwnd.nc (NCEP style, global 2.5°, NetCDF3 classic)", () => {
  const axes = { t: [0, 6], level: [850, 500, 200], lat: axis(90, -2.5, 73), lon: axis(0, 2.5, 144) };

  it.each([
    ["uwnd.nc", "uwnd", windU],
    ["vwnd.nc", "vwnd", windV],
  ] as const)(
    "%s: decodes %s to the formula; valid_range and missing_value apply to the raw shorts",
    async (name, variable, formula) => {
      await withFile(name, async (file) => {
        expect(file.format).toBe("netcdf3-classic");
        expect(file.dimensions.map((d) => [d.name, d.size, d.unlimited])).toEqual([
          ["time", 2, true],
          ["level", 3, false],
          ["lat", 73, false],
          ["lon", 144, false],
        ]);
        expect(file.variables.find((v) => v.name === variable)!.attributes).toMatchObject({
          valid_range: [-32765, 32765],
          missing_value: 32766,
          standard_name: variable === "uwnd" ? "eastward_wind" : "northward_wind",
        });
        expect(Array.from(await file.readCoordinate("time"))).toEqual([0, 6].map((t) => HOURS_1800_TO_2017_08_22 + t));
        expect(Array.from(await file.readCoordinate("lon"))).toEqual(axes.lon);
        const values = await file.read(variable);
        const tolerance = (expected: number) => 0.005 + float32Tolerance(expected) + 1e-4;
        expectGrid(values, axes, formula, tolerance, [[1, 2, 72, 143]]);
      });
    },
  );
});

describe("single-level.nc (10 m wind, vector missing_value)", () => {
  it("turns both missing codes into NaN and keeps the rest", async () => {
    await withFile("single-level.nc", async (file) => {
      expect(file.dimensions.map((d) => d.name)).toEqual(["time", "latitude", "longitude"]);
      expect(file.variables.find((v) => v.name === "u10")!.attributes.missing_value).toEqual([-9999, -8888]);
      const raw = await file.readRaw("u10", [2, 19, 30], [1, 1, 1]);
      expect(raw[0]).toBe(-8888);
      const values = await file.read("u10");
      // The 3-D variable seen as (time, level = 0, lat, lon).
      const axes = { t: T_HOURS, level: [0], lat: axis(30, -1, 21), lon: axis(100, 1, 31) };
      expectGrid(values, axes, windU, float32Tolerance, [
        [0, 0, 0, 0],
        [2, 0, 19, 30],
      ]);
      expectGrid(await file.read("v10"), axes, windV, float32Tolerance);
    });
  });
});

describe("bytes.nc (signed NC_BYTE and odd-length record variables)", () => {
  it("reads NC_BYTE as signed, in variables and attributes", async () => {
    await withFile("bytes.nc", async (file) => {
      expect(file.globalAttributes.flag_bytes).toEqual([-1, 2, -128]);
      const flags = await file.readRaw("flags");
      expect(flags).toBeInstanceOf(Int8Array);
      expect(list(flags)).toEqual([-128, -1, 0, 1, 127]);
      expect(Array.from(await file.read("flags"))).toEqual([-128, -1, 0, 1, 127]);
    });
  });

  it("pads each record variable to 4 bytes when records hold several variables", async () => {
    await withFile("bytes.nc", async (file) => {
      expect(file.dimensions[0]).toEqual({ name: "record", size: 4, unlimited: true });
      const counts = list(await file.readRaw("counts"));
      const signs = list(await file.readRaw("signs"));
      const expectedCounts = [0, 1, 2, 3].flatMap((r) => [0, 1, 2].map((c) => (1000 * r + c - 1) * (r % 2 ? -1 : 1)));
      const expectedSigns = [0, 1, 2, 3].flatMap((r) => [0, 1, 2].map((c) => 0 - (10 * r + c)));
      expect(counts).toEqual(expectedCounts);
      expect(signs).toEqual(expectedSigns);
      expect(list(await file.readRaw("counts", [2, 1], [2, 2]))).toEqual([2000, 2001, -3000, -3001]);
      expect(list(await file.readRaw("signs", [3, 0], [1, 3]))).toEqual([-30, -31, -32]);
    });
  });

  it("packs the records of a lone short record variable without padding", async () => {
    await withFile("bytes-one-record.nc", async (file) => {
      const expected = [0, 1, 2, 3, 4].flatMap((r) => [0, 1, 2].map((c) => 100 * r + c));
      expect(list(await file.readRaw("counts"))).toEqual(expected);
      expect(list(await file.readRaw("counts", [1, 2], [3, 1]))).toEqual([102, 202, 302]);
    });
  });
});

describe("cdf5.nc (NETCDF3_64BIT_DATA)", () => {
  it("reads int64 exactly and the unsigned types", async () => {
    await withFile("cdf5.nc", async (file) => {
      expect(file.format).toBe("netcdf3-64bit-data");
      const big = await file.readRaw("big");
      expect(big).toBeInstanceOf(BigInt64Array);
      expect(Array.from(big as BigInt64Array)).toEqual([-(2n ** 62n), -1n, 2n ** 53n + 1n, 2n ** 62n]);
      expect(Array.from(await file.readCoordinate("valid_time"))).toEqual(
        T_HOURS.map((t) => SECONDS_2017_08_22 + t * 3600),
      );
      expect(list(await file.readRaw("ubytes"))).toEqual([0, 1, 200, 255]);
      const ushorts = await file.readRaw("ushorts", [1, 1], [2, 3]);
      expect(ushorts).toBeInstanceOf(Uint16Array);
      expect(list(ushorts)).toEqual([21000, 41000, 61000, 22000, 42000, 62000]);
    });
  });
});
