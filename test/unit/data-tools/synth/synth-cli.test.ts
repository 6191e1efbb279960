import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { jest } from "@jest/globals";
import { NetCDFReader } from "netcdfjs";
import { main } from "../../../../data-tools/cli/main.js";
import { evaluateHato } from "../../../../data-tools/synth/hato.js";
import { SAMPLE_DEFAULTS, writeSample } from "../../../../data-tools/synth/sample.js";

let folder: string;
let errors: string[];
let logs: string[];
beforeEach(() => {
  folder = mkdtempSync(join(tmpdir(), "synth-cli-"));
  errors = [];
  logs = [];
  jest.spyOn(console, "error").mockImplementation((message: unknown) => void errors.push(String(message)));
  jest.spyOn(console, "log").mockImplementation((message: unknown) => void logs.push(String(message)));
});
afterEach(() => {
  jest.restoreAllMocks();
  rmSync(folder, { recursive: true, force: true });
});

const SMALL = ["--bbox", "110,18,118,24", "--resolution", "1", "--levels", "500,850", "--start", "2017-08-23T00:00Z"];
const SMALL_TIMES = ["--end", "2017-08-23T03:00Z", "--step", "3"];

describe("typhoon-tiles synth", () => {
  test("writes an ERA5-like file whose values are the model's at every sampled cell", async () => {
    const path = join(folder, "hato.nc");
    expect(await main(["synth", "--out", path, ...SMALL, ...SMALL_TIMES])).toBe(0);
    expect(logs.at(-1)).toMatch(
      /^wrote .*hato\.nc \(0\.\d MB, NetCDF3 classic\): time 2 × level 2 × latitude 7 × longitude 9$/,
    );

    const reader = new NetCDFReader(readFileSync(path));
    expect(reader.dimensions).toEqual([
      { name: "longitude", size: 9 },
      { name: "latitude", size: 7 },
      { name: "level", size: 2 },
      { name: "time", size: 0 },
    ]);
    expect(reader.recordDimension.length).toBe(2);
    expect(reader.getAttribute("Conventions")).toBe("CF-1.6");
    expect(String(reader.getAttribute("comment"))).toContain("SYNTHETIC");
    const longitudes = reader.getDataVariable("longitude") as number[];
    const latitudes = reader.getDataVariable("latitude") as number[];
    const levels = reader.getDataVariable("level") as number[];
    expect(longitudes).toEqual([110, 111, 112, 113, 114, 115, 116, 117, 118]);
    expect(latitudes).toEqual([24, 23, 22, 21, 20, 19, 18]);
    expect(levels).toEqual([500, 850]);
    // 2017-08-23T00Z is 1031232 hours after 1900-01-01.
    expect(reader.getDataVariable("time")).toEqual([1031232, 1031235]);
    const time = reader.variables.find((variable) => variable.name === "time");
    expect(time?.attributes).toEqual(
      expect.arrayContaining([
        { name: "units", type: "char", value: "hours since 1900-01-01 00:00:00.0" },
        { name: "calendar", type: "char", value: "gregorian" },
      ]),
    );
    const w = reader.variables.find((variable) => variable.name === "w");
    expect(w?.attributes).toEqual(
      expect.arrayContaining([{ name: "standard_name", type: "char", value: "lagrangian_tendency_of_air_pressure" }]),
    );

    const fields = { u: "uMps", v: "vMps", w: "omegaPaPerS", z: "geopotentialM2PerS2", t: "temperatureK" } as const;
    const cells = [
      [0, 0, 3, 4],
      [0, 1, 3, 3],
      [1, 1, 0, 8],
      [1, 0, 6, 0],
      [1, 1, 4, 2],
    ];
    for (const [name, key] of Object.entries(fields)) {
      const data = reader.getDataVariable(name) as number[][];
      for (const [timeIndex, levelIndex, latitudeIndex, longitudeIndex] of cells) {
        const expected = evaluateHato({
          longitudeDeg: longitudes[longitudeIndex],
          latitudeDeg: latitudes[latitudeIndex],
          pressureHpa: levels[levelIndex],
          timeMs: Date.UTC(2017, 7, 23, 3 * timeIndex),
        })[key];
        const stored =
          data[timeIndex][(levelIndex * latitudes.length + latitudeIndex) * longitudes.length + longitudeIndex];
        expect(stored).toBe(Math.fround(expected));
      }
    }
  });

  test("--packing int16 writes the legacy CDS's packed shorts, within half a packing step of the float file", async () => {
    const float = join(folder, "float.nc");
    const packed = join(folder, "packed.nc");
    expect(await main(["synth", "--out", float, ...SMALL, ...SMALL_TIMES])).toBe(0);
    expect(await main(["synth", "--out", packed, "--packing", "int16", ...SMALL, ...SMALL_TIMES])).toBe(0);
    const { openNetCDF } = await import("../../../../data-tools/readers/open.js");
    const [a, b] = [await openNetCDF(float), await openNetCDF(packed)];
    try {
      for (const name of ["u", "v", "w", "z", "t"]) {
        const variable = b.variables.find((entry) => entry.name === name)!;
        expect(variable.type).toBe("short");
        const scale = variable.attributes.scale_factor as number;
        const [exact, decoded] = [await a.read(name), await b.read(name)];
        let worst = 0;
        for (let i = 0; i < exact.length; i++) worst = Math.max(worst, Math.abs(decoded[i] - exact[i]));
        expect(worst).toBeLessThanOrEqual(scale / 2 + Math.abs(exact[0]) * 2 ** -23);
        expect(worst).toBeGreaterThan(0);
      }
    } finally {
      await a.close();
      await b.close();
    }
    expect(await main(["synth", "--out", packed, "--packing", "int8", "--force", ...SMALL])).toBe(2);
    expect(errors.at(-1)).toMatch(/--packing must be float or int16, got "int8"/);
  });

  test("--deflate compresses each field's chunk (one per field and time) and keeps every value", async () => {
    const plain = join(folder, "plain.nc");
    const deflated = join(folder, "deflated.nc");
    const netcdf4 = ["--format", "netcdf4", ...SMALL, ...SMALL_TIMES];
    expect(await main(["synth", "--out", plain, ...netcdf4])).toBe(0);
    expect(await main(["synth", "--out", deflated, "--deflate", "1", ...netcdf4])).toBe(0);
    const h5wasm = (await import("h5wasm/node")).default;
    await h5wasm.ready;
    const file = new h5wasm.File(deflated, "r");
    try {
      const u = file.get("u") as InstanceType<typeof h5wasm.Dataset>;
      expect(u.filters).toEqual([{ id: 1, name: "deflate", cd_values: [1] }]);
      // Whole fields: a chunk spans every level, latitude and longitude (and here, a small field, many times).
      expect(u.metadata.chunks?.slice(1)).toEqual((u.shape as number[]).slice(1));
    } finally {
      file.close();
    }
    const { openNetCDF } = await import("../../../../data-tools/readers/open.js");
    const [a, b] = [await openNetCDF(plain), await openNetCDF(deflated)];
    try {
      for (const name of ["u", "v", "w", "z", "t"]) expect(await b.read(name)).toEqual(await a.read(name));
    } finally {
      await a.close();
      await b.close();
    }
    expect(await main(["synth", "--out", plain, "--deflate", "1", "--force", ...SMALL])).toBe(2);
    expect(errors.at(-1)).toMatch(/--deflate needs --format netcdf4/);
    expect(await main(["synth", "--out", plain, "--deflate", "12", "--force", ...netcdf4])).toBe(2);
    expect(errors.at(-1)).toMatch(/--deflate must be a whole number from 0 to 9, got 12/);
  });

  test("netCDF-4 output holds the same values, with dimension scales attached", async () => {
    const classic = join(folder, "a.nc");
    const hdf5 = join(folder, "b.nc");
    expect(await main(["synth", "--out", classic, ...SMALL, ...SMALL_TIMES])).toBe(0);
    expect(await main(["synth", "--out", hdf5, "--format", "netcdf4", ...SMALL, ...SMALL_TIMES])).toBe(0);
    const h5wasm = (await import("h5wasm/node")).default;
    await h5wasm.ready;
    const file = new h5wasm.File(hdf5, "r");
    try {
      const u = file.get("u") as InstanceType<typeof h5wasm.Dataset>;
      expect(u.shape).toEqual([2, 2, 7, 9]);
      expect([0, 1, 2, 3].map((index) => u.get_attached_scales(index))).toEqual([
        ["/time"],
        ["/level"],
        ["/latitude"],
        ["/longitude"],
      ]);
      const level = file.get("level") as InstanceType<typeof h5wasm.Dataset>;
      expect(level.get_attribute("_Netcdf4Dimid", false)).toBe(2);
      expect(level.get_attribute("units", false)).toBe("millibars");
      const reference = (new NetCDFReader(readFileSync(classic)).getDataVariable("u") as number[][]).flat();
      expect(Array.from(u.value as Float32Array)).toEqual(reference);
    } finally {
      file.close();
    }
  });

  test("the same options give the same bytes", async () => {
    const options = {
      ...SAMPLE_DEFAULTS,
      levelsHpa: [700],
      resolutionDeg: 2,
      endMs: SAMPLE_DEFAULTS.startMs + 3 * 3_600_000,
    };
    await writeSample(join(folder, "one.nc"), options);
    await writeSample(join(folder, "two.nc"), options);
    expect(readFileSync(join(folder, "one.nc")).equals(readFileSync(join(folder, "two.nc")))).toBe(true);
  });

  test("refuses to overwrite without --force, overwrites with it", async () => {
    const path = join(folder, "taken.nc");
    writeFileSync(path, "keep me");
    expect(await main(["synth", "--out", path, ...SMALL, ...SMALL_TIMES])).toBe(2);
    expect(errors).toEqual([`typhoon-tiles: synth: --out ${path} exists; pass --force to overwrite it`]);
    expect(readFileSync(path, "utf8")).toBe("keep me");
    expect(await main(["synth", "--out", path, "--force", ...SMALL, ...SMALL_TIMES])).toBe(0);
    expect(readFileSync(path).subarray(0, 3).toString()).toBe("CDF");
    expect(readdirSync(folder)).toEqual(["taken.nc"]);
  });

  test.each([
    [["--bbox", "110,20,118"], "--bbox must be four numbers"],
    [["--bbox", "118,20,110,24"], "--bbox needs W < E"],
    [["--bbox", "110,24,118,20"], "--bbox needs -90 <= S < N <= 90"],
    [["--resolution", "0"], "--resolution must be between 0.01 and 5 degrees, got 0"],
    [["--resolution", "-1"], "--resolution must be between"],
    [["--resolution", "4.5", "--bbox", "110,18,114,24"], "--resolution 4.5° is wider than the --bbox"],
    [["--levels", "850,oops"], "--levels must be whole hPa"],
    [["--levels", "850,850"], "--levels has a level twice"],
    [["--start", "2017-08-23T03:00Z", "--end", "2017-08-23T00:00Z"], "--end 2017-08-23T00:00Z is before --start"],
    [["--start", "yesterday"], "--start must be an ISO 8601 time"],
    [["--start", "2017-08-23T03:30Z"], "--start must be on a whole hour"],
    [["--step", "0"], "--step must be a whole number of hours > 0, got 0"],
    [["--step", "-3"], "--step must be a whole number of hours > 0"],
    [["--format", "grib"], '--format must be one of netcdf3, netcdf3-64bit, netcdf4, got "grib"'],
    [["--colour", "red"], "unknown option --colour"],
  ])("rejects %j with one line naming the option", async (extra, message) => {
    const path = join(folder, "never.nc");
    expect(await main(["synth", "--out", path, "--bbox", "110,18,118,24", "--resolution", "1", ...extra])).toBe(2);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toContain(message);
    expect(errors[0]).not.toContain("\n");
    expect(existsSync(path)).toBe(false);
  });

  test("needs --out", async () => {
    expect(await main(["synth"])).toBe(2);
    expect(errors).toEqual(["typhoon-tiles: synth: --out FILE.nc is required"]);
  });
});
