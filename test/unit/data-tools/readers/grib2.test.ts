// The GRIB2 reader against files ecCodes wrote (test/fixtures/grib2/make_grib2.py): every packing read
// gives the fixture formulas within the quantisation step ecCodes chose, the layout is cfgrib's, and
// what is not read is refused in one line that names the message and the conversion.
import { mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import { readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { jest } from "@jest/globals";
import { main } from "../../../../data-tools/cli/main.js";
import { openNetCDF } from "../../../../data-tools/readers/open.js";
import { detectRoles } from "../../../../data-tools/readers/roles.js";
import { readManifest, readTile } from "../../../../data-tools/tiles/reader.js";
import type { NetCDFFile } from "../../../../data-tools/readers/types.js";
import {
  SECONDS_2017_08_22,
  type Formula,
  axis,
  expectGrid,
  fixture,
  float32Tolerance,
  geopotential,
  omega,
  windU,
  windV,
} from "./fixture-formulas.js";

const grib = (name: string) => fixture(`grib2/${name}`);
/** The largest quantisation step 2^E·10^-D ecCodes chose, per file and variable (make_grib2.py). */
const STEPS: Record<string, Record<string, number>> = JSON.parse(readFileSync(grib("packing.json"), "utf8"));
const gh: Formula = (t, level, lat, lon) => geopotential(t, level, lat, lon) / 9.80665;
const FORMULAS: Record<string, Formula> = { u: windU, v: windV, w: omega, gh };
const REGIONAL = { t: [0, 6], level: [850, 500, 200], lat: axis(25, -1, 9), lon: axis(110, 1, 11) };

async function withFile<T>(path: string, body: (file: NetCDFFile) => Promise<T>): Promise<T> {
  const file = await openNetCDF(path);
  try {
    return await body(file);
  } finally {
    await file.close();
  }
}

/**
 * Rounding to the nearest packed integer is off by at most half a step; the decoded value is then
 * stored in float32.
 */
const withinHalfStep = (step: number) => (expected: number) => step / 2 + float32Tolerance(expected);

/** Byte offset and length of each message, from section 0's total length. */
function messages(bytes: Buffer): { byte: number; length: number }[] {
  const out = [];
  for (let byte = 0; byte < bytes.length;) {
    const length = Number(bytes.readBigUInt64BE(byte + 8));
    out.push({ byte, length });
    byte += length;
  }
  return out;
}

/** Byte offset of section `number` in the message at `messageByte`. */
function sectionAt(bytes: Buffer, messageByte: number, number: number): number {
  for (let at = messageByte + 16; ; at += bytes.readUInt32BE(at)) {
    if (bytes[at + 4] === number) return at;
  }
}

let scratch: string;
beforeAll(async () => {
  scratch = await mkdtemp(join(tmpdir(), "typhoon-grib2-"));
});
afterAll(async () => {
  await rm(scratch, { recursive: true, force: true });
});

/** Writes an altered copy of a fixture and returns its path. */
async function altered(name: string, change: (bytes: Buffer) => Buffer, as = name): Promise<string> {
  const path = join(scratch, as);
  await writeFile(path, change(Buffer.from(await readFile(grib(name)))));
  return path;
}

describe.each(["simple", "complex", "complex-sd1", "complex-sd2", "ccsds"])("%s.grib2 (ecCodes packing)", (packing) => {
  const name = `${packing}.grib2`;

  it("decodes u, v, w and gh to the formulas within half a quantisation step", async () => {
    await withFile(grib(name), async (file) => {
      for (const [variable, formula] of Object.entries(FORMULAS)) {
        const step = STEPS[name][variable];
        expectGrid(await file.read(variable), REGIONAL, formula, withinHalfStep(step));
      }
    });
  });

  it("presents cfgrib's dimensions and CF attributes", async () => {
    await withFile(grib(name), async (file) => {
      expect(file.format).toBe("grib2");
      expect(file.dimensions).toEqual([
        { name: "valid_time", size: 2, unlimited: false },
        { name: "isobaricInhPa", size: 3, unlimited: false },
        { name: "latitude", size: 9, unlimited: false },
        { name: "longitude", size: 11, unlimited: false },
      ]);
      expect(Array.from(await file.readCoordinate("valid_time"))).toEqual([
        SECONDS_2017_08_22,
        SECONDS_2017_08_22 + 21600,
      ]);
      expect(Array.from(await file.readCoordinate("isobaricInhPa"))).toEqual([850, 500, 200]);
      expect(Array.from(await file.readCoordinate("latitude"))).toEqual(REGIONAL.lat);
      expect(Array.from(await file.readCoordinate("longitude"))).toEqual(REGIONAL.lon);
      const byName = Object.fromEntries(file.variables.map((variable) => [variable.name, variable]));
      expect(byName.isobaricInhPa.attributes).toMatchObject({
        units: "hPa",
        standard_name: "air_pressure",
        positive: "down",
      });
      expect(byName.valid_time.attributes).toMatchObject({ units: "seconds since 1970-01-01", standard_name: "time" });
      expect(byName.u.attributes).toEqual({
        units: "m s-1",
        standard_name: "eastward_wind",
        long_name: "U component of wind",
        _FillValue: NaN,
      });
      expect(byName.w.attributes).toMatchObject({
        units: "Pa s-1",
        standard_name: "lagrangian_tendency_of_air_pressure",
      });
      expect(byName.gh.attributes).toMatchObject({ units: "gpm", standard_name: "geopotential_height" });
      expect(byName.u.dimensions).toEqual(["valid_time", "isobaricInhPa", "latitude", "longitude"]);
      expect(file.globalAttributes).toMatchObject({ GRIB_edition: 2, GRIB_centre: "ecmf" });
      expect(detectRoles(file)).toMatchObject({ u: "u", v: "v", w: "omega", gh: "geopotential-height" });
    });
  });
});

describe("slabs, bitmaps and the real-world layouts", () => {
  it("a slab is the same cells as the whole variable, decoding only the messages it covers", async () => {
    await withFile(grib("complex-sd2.grib2"), async (file) => {
      const whole = await file.read("v");
      const slab = await file.read("v", [1, 1, 2, 3], [1, 2, 3, 4]);
      const expected = [];
      for (let k = 1; k < 3; k++) {
        for (let y = 2; y < 5; y++) {
          for (let x = 3; x < 7; x++) expected.push(whole[((1 * 3 + k) * 9 + y) * 11 + x]);
        }
      }
      expect(Array.from(slab)).toEqual(expected);
    });
  });

  it("bitmap.grib2: points the bitmap masks are NaN, in every packing read", async () => {
    await withFile(grib("bitmap.grib2"), async (file) => {
      expect(file.globalAttributes.packing).toMatch(/simple.*complex.*spatial differencing.*CCSDS/);
      const missing = [];
      for (const t of [0, 1]) for (const k of [0, 1, 2]) missing.push([t, k, 0, 0], [t, k, 4, 5]);
      for (const k of [0, 1, 2]) missing.push([1, k, 8, 10]);
      for (const [variable, formula] of [
        ["u", windU],
        ["v", windV],
      ] as const) {
        const tolerance = withinHalfStep(STEPS["bitmap.grib2"][variable]);
        expectGrid(await file.read(variable), REGIONAL, formula, tolerance, missing);
      }
    });
  });

  it("gfs-style.grib2: NCEP, global 0..350 from 90 N down, second-order differencing", async () => {
    await withFile(grib("gfs-style.grib2"), async (file) => {
      expect(file.globalAttributes).toMatchObject({
        GRIB_centre: "kwbc",
        institution: "US National Weather Service - NCEP",
      });
      const axes = { t: [0, 6], level: [1000, 500, 250], lat: axis(90, -10, 19), lon: axis(0, 10, 36) };
      expect(Array.from(await file.readCoordinate("longitude"))).toEqual(axes.lon);
      expect(Array.from(await file.readCoordinate("latitude"))).toEqual(axes.lat);
      for (const [variable, formula] of Object.entries(FORMULAS)) {
        expectGrid(await file.read(variable), axes, formula, withinHalfStep(STEPS["gfs-style.grib2"][variable]));
      }
    });
  });

  it("ecmwf-opendata-style.grib2: a grid from 180 E that wraps reads as −180..170, CCSDS", async () => {
    await withFile(grib("ecmwf-opendata-style.grib2"), async (file) => {
      const axes = { t: [0, 6], level: [850, 500, 200], lat: axis(90, -10, 19), lon: axis(-180, 10, 36) };
      expect(Array.from(await file.readCoordinate("longitude"))).toEqual(axes.lon);
      for (const [variable, formula] of Object.entries(FORMULAS)) {
        const step = STEPS["ecmwf-opendata-style.grib2"][variable];
        expectGrid(await file.read(variable), axes, formula, withinHalfStep(step));
      }
    });
  });

  it("padding and garbage between messages and after the last are skipped", async () => {
    const path = await altered(
      "simple.grib2",
      (bytes) =>
        Buffer.concat(
          messages(bytes).flatMap(({ byte, length }) => [
            bytes.subarray(byte, byte + length),
            Buffer.from("\0\0junk 7777"),
          ]),
        ),
      "padded.grib2",
    );
    await withFile(path, async (file) => {
      expectGrid(await file.read("u"), REGIONAL, windU, withinHalfStep(STEPS["simple.grib2"].u));
    });
  });
});

describe("refusals name the file, the message and what to do", () => {
  const refusal = async (path: string) => {
    try {
      await withFile(path, async (file) => {
        for (const variable of file.variables) await file.read(variable.name);
      });
    } catch (error) {
      return String((error as Error).message);
    }
    throw new Error(`${path} was read`);
  };

  it("a file cut inside a message", async () => {
    const path = await altered(
      "simple.grib2",
      (bytes) => bytes.subarray(0, messages(bytes)[2].byte + 100),
      "cut.grib2",
    );
    expect(await refusal(path)).toMatch(/cut\.grib2: truncated: GRIB message 3 \(at byte \d+\) claims \d+ bytes/);
  });

  it("JPEG 2000 packing, with the conversion", async () => {
    expect(await refusal(grib("jpeg.grib2"))).toBe(
      `${grib("jpeg.grib2")}: GRIB message 1 (u, 850 hPa, 2017-08-22T00:00Z): packing 5.40 (JPEG 2000 (grid_jpeg)) is not read: ` +
        `convert it to NetCDF with "grib_to_netcdf -o jpeg.nc jpeg.grib2" or "cdo -f nc4 copy jpeg.grib2 jpeg.nc" (docs/era5-guide.md, "Forecasts in GRIB2")`,
    );
  });

  it("GRIB edition 1", async () => {
    const path = join(scratch, "old.grb");
    await writeFile(path, Buffer.from("GRIB\x00\x00\x20\x01" + "\0".repeat(24) + "7777", "latin1"));
    expect(await refusal(path)).toMatch(
      /old\.grb: is GRIB edition 1, which is not read: .*grib_to_netcdf -o old\.nc old\.grb/,
    );
  });

  it("a grid that is not regular latitude/longitude", async () => {
    const path = await altered(
      "simple.grib2",
      (bytes) => {
        for (const { byte } of messages(bytes)) bytes.writeUInt16BE(40, sectionAt(bytes, byte, 3) + 12);
        return bytes;
      },
      "gaussian.grib2",
    );
    expect(await refusal(path)).toMatch(
      /gaussian\.grib2: GRIB message 1 \(u, 850 hPa, 2017-08-22T00:00Z\): its grid is template 3\.40; only regular latitude\/longitude grids \(3\.0\) are read: convert it .*grib_to_netcdf/,
    );
  });

  it("a level that is not isobaric, with the filter that keeps the pressure levels", async () => {
    const path = await altered(
      "simple.grib2",
      (bytes) => {
        bytes[sectionAt(bytes, messages(bytes)[4].byte, 4) + 22] = 103;
        return bytes;
      },
      "mixed.grib2",
    );
    expect(await refusal(path)).toMatch(
      /mixed\.grib2: GRIB message 5 \(u, 2017-08-22T00:00Z\): its level is of type 103 .*grib_copy -w typeOfLevel=isobaricInhPa mixed\.grib2/,
    );
  });

  it("a missing level or a repeated message", async () => {
    const dropped = await altered(
      "simple.grib2",
      (bytes) => {
        const { byte, length } = messages(bytes)[5];
        return Buffer.concat([bytes.subarray(0, byte), bytes.subarray(byte + length)]);
      },
      "gap.grib2",
    );
    expect(await refusal(dropped)).toMatch(
      /gap\.grib2: v has no message for 500 hPa at 2017-08-22T00:00Z; every variable needs every level \(850, 500, 200 hPa\) at every time \(2\)/,
    );
    const repeated = await altered(
      "simple.grib2",
      (bytes) => Buffer.concat([bytes, bytes.subarray(0, messages(bytes)[0].length)]),
      "twice.grib2",
    );
    expect(await refusal(repeated)).toMatch(
      /twice\.grib2: GRIB message 25 repeats message 1 \(u, 850 hPa, 2017-08-22T00:00Z\)/,
    );
  });

  it("a value count the grid disagrees with, when the slab is read", async () => {
    const path = await altered(
      "simple.grib2",
      (bytes) => {
        // Section 5 claims 16 more values than the grid has points.
        const five = sectionAt(bytes, 0, 5);
        bytes.writeUInt32BE(bytes.readUInt32BE(five + 5) + 16, five + 5);
        return bytes;
      },
      "short.grib2",
    );
    expect(await refusal(path)).toMatch(
      /short\.grib2: GRIB message 1 \(u, 850 hPa, 2017-08-22T00:00Z\): section 5 codes 115 values but the grid has 99/,
    );
  });
});

describe("typhoon-tiles on GRIB2", () => {
  let stdout: string[];
  let stderr: string[];
  beforeEach(() => {
    stdout = [];
    stderr = [];
    jest.spyOn(console, "log").mockImplementation((...args: unknown[]) => void stdout.push(args.join(" ")));
    jest.spyOn(console, "error").mockImplementation((...args: unknown[]) => void stderr.push(args.join(" ")));
    jest.spyOn(process.stdout, "write").mockImplementation((text) => (stdout.push(String(text)), true));
    jest.spyOn(process.stderr, "write").mockImplementation(() => true);
  });
  afterEach(() => jest.restoreAllMocks());

  it("inspect describes the variables and their roles", async () => {
    expect(await main(["inspect", grib("gfs-style.grib2")])).toBe(0);
    const text = stdout.join("\n");
    expect(text).toContain("gfs-style.grib2  (grib2)");
    expect(text).toMatch(
      /^ {4}w\(valid_time, isobaricInhPa, latitude, longitude\)\s+float\s+Pa s-1\s+lagrangian_tendency_of_air_pressure\s+omega$/m,
    );
  });

  it("build FILE.grib2 --out DIR writes a tile set whose tiles hold the decoded winds", async () => {
    const out = join(scratch, "gfs-tiles");
    expect(await main(["build", grib("gfs-style.grib2"), "--out", out])).toBe(0);
    const manifest = await readManifest(out);
    expect(manifest.times).toEqual(["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"]);
    expect(Object.keys(manifest.variables)).toEqual(expect.arrayContaining(["u", "v", "speed"]));
    expect(manifest.grid.vertical).toMatchObject({ name: "isobaricInhPa", values: [1000, 500, 250] });
    const finest = manifest.tiles.levels.length - 1;
    const tile = await readTile(out, "u", 1, { level: finest, x: 0, y: 0 });
    // Bottom row is 90 S, first column 0 E, first level 1000 hPa; 6 h.
    const expected = windU(6, 1000, -90, 0);
    expect(Math.abs(tile.values[0] - expected)).toBeLessThanOrEqual(manifest.variables.u.maxError + 1e-3);
  });

  it("a build that refuses the file writes nothing at --out", async () => {
    const out = join(scratch, "never");
    expect(await main(["build", grib("jpeg.grib2"), "--out", out])).toBe(1);
    expect(stderr.join("")).toMatch(/jpeg\.grib2: GRIB message 1 .*packing 5\.40/);
    await expect(readFile(join(out, "manifest.json"))).rejects.toThrow();
  });
});
