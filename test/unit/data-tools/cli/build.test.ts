import { EventEmitter } from "node:events";
import { mkdtemp, readFile, rm, stat, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { jest } from "@jest/globals";
import { parseBuildArgs, publishedName, run } from "../../../../data-tools/cli/build.js";
import { main } from "../../../../data-tools/cli/main.js";
import { createProgress, formatProgressLine } from "../../../../data-tools/cli/progress.js";
import { openField } from "../../../../data-tools/dataset/field.js";
import { openNetCDF } from "../../../../data-tools/readers/open.js";
import { detectRoles } from "../../../../data-tools/readers/roles.js";
import { readManifest, readTile } from "../../../../data-tools/tiles/reader.js";
import { era5File, fakeDeps, ncepFile, windU, windV } from "../dataset/fake-fields.js";

const FIXTURES = new URL("../../../fixtures/", import.meta.url).pathname;
const fixture = (name: string) => join(FIXTURES, name);
const REAL = { openNetCDF, detectRoles };

let scratch: string;
beforeAll(async () => {
  scratch = await mkdtemp(join(tmpdir(), "typhoon-build-"));
});
afterAll(async () => {
  await rm(scratch, { recursive: true, force: true });
});

/** Collects what build prints; stderr is not a TTY, so no bar. */
function quiet() {
  const lines: string[] = [];
  return { lines, stdout: { write: (text: string) => lines.push(text) }, stderr: { isTTY: false, write: () => true } };
}

/** The openField options of a build command line, as run parses them, for reading the source again. */
const optionsOf = (argv: string[]) => parseBuildArgs(argv).options;

/**
 * Reads every finest-level tile of the tile set back and checks each cell against the source slab:
 * |decoded − source| ≤ the manifest's maxError, NaN exactly where the source is missing.
 */
async function expectTilesMatchSource(outDir: string, field: Awaited<ReturnType<typeof openField>>) {
  const manifest = await readManifest(outDir);
  const finest = manifest.tiles.levels.length - 1;
  const { tilesX, tilesY } = manifest.tiles.levels[finest];
  const nx = field.grid.longitude.count;
  const ny = field.grid.latitude.count;
  let cells = 0;
  for (const [name, entry] of Object.entries(manifest.variables)) {
    for (let t = 0; t < manifest.times.length; t++) {
      const source = await field.readSlab(name, t);
      for (let tx = 0; tx < tilesX; tx++) {
        for (let ty = 0; ty < tilesY; ty++) {
          const tile = await readTile(outDir, name, t, { level: finest, x: tx, y: ty });
          for (let k = 0; k < tile.depth; k++) {
            for (let j = 0; j < tile.height; j++) {
              for (let i = 0; i < tile.width; i++) {
                const expected = source[tx * 256 + i + nx * (ty * 256 + j + ny * k)];
                const actual = tile.values[i + tile.width * (j + tile.height * k)];
                if (Number.isNaN(expected)) expect(actual).toBeNaN();
                else expect(Math.abs(actual - expected)).toBeLessThanOrEqual(entry.maxError * (1 + 1e-6) + 1e-7);
                cells++;
              }
            }
          }
        }
      }
    }
  }
  return { manifest, cells };
}

describe("typhoon-tiles build, end to end on a fake file", () => {
  test("u and v from two files across 180°: tiles equal the source within maxError", async () => {
    const files = () => [
      ncepFile("uwnd.nc", "uwnd", "eastward_wind", windU),
      ncepFile("vwnd.nc", "vwnd", "northward_wind", windV),
    ];
    const out = join(scratch, "fake-ncep");
    const io = quiet();
    const argv = ["uwnd.nc", "vwnd.nc", "--out", out, "--bbox", "170,0,-170,30", "--precision", "8"];
    await run(argv, { ...fakeDeps(files()), fileSize: async () => 2_000_000, ...io });
    const field = await openField(["uwnd.nc", "vwnd.nc"], optionsOf(argv), fakeDeps(files()));
    const { manifest, cells } = await expectTilesMatchSource(out, field);
    expect(cells).toBe(9 * 13 * 3 * 2 * 3);
    expect(manifest.variables.u.bits).toBe(8);
    expect(manifest.grid.longitude).toEqual({ start: 170, step: 2.5, count: 9 });
    expect(io.lines).toHaveLength(1);
    expect(io.lines[0]).toMatch(
      /^wrote .*fake-ncep: 6 tiles, [\d.]+ MB in [\d.]+ s \(input 4\.0 MB, [\d.]+ MB\/s\); worst quantization error: u [\d.e-]+ m\/s, v [\d.e-]+ m\/s, speed [\d.e-]+ m\/s\n$/,
    );
  });

  test("Ctrl-C aborts: nothing is written, the error is ABORT_ERR, the listeners are removed", async () => {
    const signals = new EventEmitter();
    const file = era5File();
    const read = file.read;
    file.read = async (...args) => {
      signals.emit("SIGINT");
      return read(...args);
    };
    const out = join(scratch, "aborted");
    const building = run(["era5.nc", "--out", out], {
      ...fakeDeps([file]),
      fileSize: async () => 1,
      signals,
      ...quiet(),
    });
    await expect(building).rejects.toMatchObject({ code: "ABORT_ERR", message: "interrupted by SIGINT" });
    await expect(stat(out)).rejects.toMatchObject({ code: "ENOENT" });
    expect(signals.listenerCount("SIGINT") + signals.listenerCount("SIGTERM")).toBe(0);
    expect(file.closed).toBe(true);
  });
});

describe("typhoon-tiles build on the NetCDF fixtures", () => {
  test.each([
    ["era5-cds-new.nc"],
    ["era5-legacy.nc"],
    ["uwnd.nc", "vwnd.nc", "--bbox", "170,0,-170,30"],
    ["height-levels.nc", "--max-height", "1000"],
    ["single-level.nc", "--resolution", "2"],
    ["ensemble.nc", "--select", "number=1", "--time-step", "3"],
  ])("%s %s %s %s: tiles equal the decoded source within maxError", async (...args) => {
    const [names, flags] = [
      args.filter((arg) => arg.endsWith(".nc")).map(fixture),
      args.filter((arg) => !arg.endsWith(".nc")),
    ];
    const out = join(scratch, `fixture-${args.join("_").replace(/[^\w.-]/g, "")}`);
    const io = quiet();
    await run([...names, "--out", out, ...flags], io);
    const field = await openField(names, optionsOf(flags), REAL);
    const { manifest, cells } = await expectTilesMatchSource(out, field);
    await field.close();
    expect(cells).toBeGreaterThan(0);
    // Named relative to the working directory (the repository's root here), never by an absolute path.
    expect(manifest.provenance.sources.map((source: { file: string }) => source.file)).toEqual(
      args.filter((arg) => arg.endsWith(".nc")).map((name) => `test/fixtures/${name}`),
    );
    expect(io.lines[0]).toMatch(/worst quantization error: u .*, v .*, speed /);
  });

  test("era5-cds-new.nc: orientation, missing cells and geopotential heights match the fixture's formulas", async () => {
    const out = join(scratch, "era5-new-check");
    await run([fixture("era5-cds-new.nc"), "--out", out], quiet());
    const manifest = await readManifest(out);
    expect(manifest.grid.vertical.values).toEqual([1000, 850, 500, 200]);
    // z = 9.80665 × ISA height + 10 × lat + t: the mean over 15…25° N at t = 0 adds 200/9.80665 m.
    const isa = (p: number) => 44330.8 * (1 - (p / 1013.25) ** 0.190263);
    [1000, 850, 500, 200].forEach((p, k) => expect(manifest.grid.heights[k]).toBeCloseTo(isa(p) + 200 / 9.80665, 1));
    const tile = await readTile(out, "u", 0, { level: 0, x: 0, y: 0 });
    const tolerance = manifest.variables.u.maxError + 1e-5;
    // South-west corner (110° E, 15° N, 1000 hPa) and the cell the file marks missing (110° E, 25° N).
    expect(Math.abs(tile.values[0] - windU(0, 1000, 15, 110))).toBeLessThanOrEqual(tolerance);
    expect(tile.values[20 * 21]).toBeNaN();
    const w = manifest.variables.w;
    expect([w.role, w.units]).toEqual(["w", "m s-1"]);
  });

  test("ncep-monthly-200hpa.nc: the CF scalar coordinate air_pressure = 200 hPa puts the level at 11.8 km", async () => {
    const out = join(scratch, "ncep-monthly");
    await run([fixture("ncep-monthly-200hpa.nc"), "--out", out], quiet());
    const manifest = await readManifest(out);
    expect(manifest.grid.vertical).toEqual({
      name: "level",
      units: "hPa",
      values: [200],
      heightSource: "standard-atmosphere",
    });
    expect(Math.abs(manifest.grid.heights[0] - 11_800)).toBeLessThan(100);
  });

  test("uwnd.nc + vwnd.nc across 180°: 190° E is read from the east end of the 0…357.5 grid", async () => {
    const out = join(scratch, "ncep-check");
    await run([fixture("uwnd.nc"), fixture("vwnd.nc"), "--out", out, "--bbox", "170,0,-170,30"], quiet());
    const tile = await readTile(out, "v", 1, { level: 0, x: 0, y: 0 });
    // Column 8 = 190° E, row 12 = 30° N, level 0 = 850 hPa (lowest), time 1 = 6 h; NCEP packs at 0.01 m/s.
    const value = tile.values[8 + 9 * 12];
    expect(Math.abs(value - windV(6, 850, 30, 190))).toBeLessThan(0.006);
  });
});

describe("typhoon-tiles build: provenance names no absolute path of the building machine", () => {
  test("a file outside the working directory by its name, --provenance full by its absolute path", async () => {
    const outside = join(scratch, "copied.nc");
    await writeFile(outside, await readFile(fixture("era5-cds-new.nc")));
    const named = join(scratch, "provenance-names");
    await run([outside, "--out", named], quiet());
    expect((await readManifest(named)).provenance.sources.map((s) => s.file)).toEqual(["copied.nc"]);
    const full = join(scratch, "provenance-full");
    await run([outside, "--out", full, "--provenance", "full"], quiet());
    expect((await readManifest(full)).provenance.sources.map((s) => s.file)).toEqual([outside]);
    await expect(run([outside, "--out", join(scratch, "x"), "--provenance", "all"], quiet())).rejects.toThrow(
      /--provenance must be names or full, got all/,
    );
  });

  test("publishedName: relative under the working directory, the name alone elsewhere", () => {
    expect(publishedName(join(process.cwd(), "data", "era5.nc"))).toBe("data/era5.nc");
    expect(publishedName("data/era5.nc")).toBe("data/era5.nc");
    expect(publishedName("/home/someone/downloads/era5.nc")).toBe("era5.nc");
    expect(publishedName("../elsewhere/era5.nc")).toBe("era5.nc");
  });
});

describe("typhoon-tiles build: bad input is one line and a non-zero exit", () => {
  let errors: string[];
  beforeEach(() => {
    errors = [];
    jest.spyOn(console, "error").mockImplementation((text: unknown) => void errors.push(String(text)));
  });
  afterEach(() => jest.restoreAllMocks());

  test("an ensemble without --select names the dimension and the option (exit 1)", async () => {
    const code = await main(["build", fixture("ensemble.nc"), "--out", join(scratch, "never")]);
    expect(code).toBe(1);
    expect(errors).toEqual([
      `typhoon-tiles: ${fixture("ensemble.nc")}: "u" has an extra dimension "number" of size 3; pick one index with --select number=INDEX (0…2)`,
    ]);
  });

  test("a file that is not NetCDF (exit 1), impossible options (exit 2)", async () => {
    const text = join(scratch, "notes.nc");
    await writeFile(text, "hello, not a NetCDF file\n");
    expect(await main(["build", text, "--out", join(scratch, "never")])).toBe(1);
    expect(errors[0]).toMatch(/notes\.nc: not a NetCDF or HDF5 file/);
    expect(await main(["build", fixture("era5-legacy.nc"), "--out", join(scratch, "never"), "--precision", "12"])).toBe(
      2,
    );
    expect(errors[1]).toBe("typhoon-tiles: build: --precision must be 8 or 16, got 12");
    expect(await main(["build", fixture("era5-legacy.nc")])).toBe(2);
    expect(errors[2]).toBe("typhoon-tiles: build: --out DIR is required (the tile set folder to write)");
    expect(await main(["build", fixture("era5-legacy.nc"), "--out", "x", "--bbox", "10,40,20,30"])).toBe(2);
    expect(errors[3]).toBe('typhoon-tiles: build: --bbox "10,40,20,30": latitudes must satisfy −90 ≤ S < N ≤ 90');
    expect(errors.every((line) => !line.includes("\n    at "))).toBe(true);
  });

  test("--help lists the options", async () => {
    const io = quiet();
    await run(["--help"], io);
    expect(io.lines.join("")).toMatch(
      /^usage: typhoon-tiles build INPUT\.\.\. --out DIR \[options\] {3}\(NetCDF or GRIB2 files, Zarr folders or URLs\)/,
    );
    expect(io.lines.join("")).toMatch(/--time-step HOURS/);
  });
});

describe("progress", () => {
  test("a TTY gets a bar with steps done and the time left; the bar is cleared at the end", () => {
    const written: string[] = [];
    let clock = 0;
    const progress = createProgress(
      { isTTY: true, columns: 100, write: (text) => written.push(text) },
      "tiles",
      () => clock,
    );
    clock = 1000;
    progress.update(10, 40);
    expect(written[0]).toBe(`\r${formatProgressLine("tiles", 10, 40, 1000)}\x1b[K`);
    expect(written[0]).toMatch(/tiles \[#{6}-{18}\] 10\/40 25% ETA 3s/);
    progress.update(11, 40); // within 100 ms: not redrawn
    expect(written).toHaveLength(1);
    progress.finish();
    expect(written.at(-1)).toBe("\r\x1b[K");
  });

  test("anything else gets no bar", () => {
    const written: string[] = [];
    const progress = createProgress({ isTTY: false, write: (text) => written.push(text) }, "tiles");
    progress.update(1, 2);
    progress.finish();
    expect(written).toEqual([]);
  });
});
