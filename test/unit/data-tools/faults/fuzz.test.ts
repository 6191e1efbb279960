// Mutated NetCDF3 and NetCDF4 files and Zarr stores through `inspect` and `build`: every case
// ends in a clear one-line error or a complete tile set, within a time bound,
// never an internal error, a stack trace or a partial output. The long run is
// `npm run fuzz` (5000 cases); FUZZ_CASES and FUZZ_SEED replay any run here.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { jest } from "@jest/globals";
import { main } from "../../../../data-tools/cli/main.js";
import { FUZZ_FIXTURES, loadFuzzInputs } from "../../../support/fuzz/fixtures.js";
import { fuzzCases } from "../../../support/fuzz/cases.js";
import { runFuzz } from "../../../support/fuzz/runner.js";

const FIXTURES = fileURLToPath(new URL("../../../fixtures", import.meta.url));
const CASES = Number(process.env.FUZZ_CASES ?? 200);
const SEED = Number(process.env.FUZZ_SEED ?? 20170823);

test(`${CASES} mutated files and stores (seed ${SEED}) all end in a clear error or a valid tile set`, async () => {
  const files = loadFuzzInputs(FIXTURES);
  const result = await runFuzz(files, { count: CASES, seed: SEED, timeBoundMs: 10_000 });
  expect(result.failures).toEqual([]);
  // Both kinds of outcome occur: the mutations are neither all fatal nor all harmless.
  expect(result.outcomes["build: clear error"]).toBeGreaterThan(CASES / 4);
  expect(result.outcomes["build: valid tile set"]).toBeGreaterThan(0);
}, 600_000);

test("a header claiming a 10¹² element variable is refused before anything is allocated", async () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), "typhoon-huge-"));
  try {
    const file = path.join(dir, "huge.nc");
    writeFileSync(file, hugeHeader());
    const rssBefore = process.memoryUsage().rss;
    const errors: string[] = [];
    const spy = jest.spyOn(console, "error").mockImplementation((...args) => void errors.push(args.join(" ")));
    const code = await main(["build", file, "--out", path.join(dir, "tiles")]);
    spy.mockRestore();
    expect(code).toBe(1);
    expect(errors.join("")).toMatch(/huge\.nc: /);
    expect(process.memoryUsage().rss - rssBefore).toBeLessThan(64 * 1024 * 1024);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

/**
 * A NetCDF3 classic header (no data) with dims lat = lon = 10⁶ and float u, v(lat, lon): 10¹² values each.
 * Written by hand after the classic format specification.
 */
function hugeHeader(): Uint8Array {
  const bytes: number[] = [];
  const int = (value: number) =>
    bytes.push((value >>> 24) & 255, (value >>> 16) & 255, (value >>> 8) & 255, value & 255);
  const name = (text: string) => {
    int(text.length);
    for (const char of text) bytes.push(char.charCodeAt(0));
    while (bytes.length % 4 !== 0) bytes.push(0);
  };
  bytes.push(0x43, 0x44, 0x46, 0x01); // "CDF" classic
  int(0); // numrecs
  int(0x0a); // NC_DIMENSION
  int(2);
  name("latitude");
  int(1_000_000);
  name("longitude");
  int(1_000_000);
  int(0); // no global attributes
  int(0);
  int(0x0b); // NC_VARIABLE
  int(2);
  for (const variable of ["u", "v"]) {
    name(variable);
    int(2);
    int(0);
    int(1); // dimids
    int(0); // no attributes
    int(0);
    int(5); // NC_FLOAT
    int(-1 >>> 0); // vsize: too large for 32 bits
    int(4096 + (variable === "v" ? 1 : 0)); // begin
  }
  return new Uint8Array(bytes);
}

test("a NetCDF4 file on which HDF5 loops forever is reported as corrupted once the time limit passes", async () => {
  // Case 1298 of the long run (seed 20170823): a zeroed block inside a DIMENSION_LIST reference of height-levels.nc.
  const files = FUZZ_FIXTURES.map((name) => ({ name, bytes: new Uint8Array(readFileSync(path.join(FIXTURES, name))) }));
  const looping = [...fuzzCases(files, 1299, 20170823)][1298];
  const dir = mkdtempSync(path.join(os.tmpdir(), "typhoon-loop-"));
  const previous = process.env.TYPHOON_TILES_HDF5_TIME_LIMIT_MS;
  process.env.TYPHOON_TILES_HDF5_TIME_LIMIT_MS = "2000";
  const errors: string[] = [];
  const spy = jest.spyOn(console, "error").mockImplementation((...args) => void errors.push(args.join(" ")));
  try {
    const file = path.join(dir, "looping.nc");
    writeFileSync(file, looping.bytes);
    const started = performance.now();
    expect(await main(["inspect", file])).toBe(1);
    expect(performance.now() - started).toBeLessThan(10_000);
    expect(errors.join("")).toMatch(
      /looping\.nc: HDF5 did not read its metadata within 2 s; the file is probably corrupted/,
    );
  } finally {
    spy.mockRestore();
    if (previous === undefined) delete process.env.TYPHOON_TILES_HDF5_TIME_LIMIT_MS;
    else process.env.TYPHOON_TILES_HDF5_TIME_LIMIT_MS = previous;
    rmSync(dir, { recursive: true, force: true });
  }
}, 60_000);
