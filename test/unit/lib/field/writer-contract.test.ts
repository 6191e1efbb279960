// The contract between the Node tile writer (data-tools/tiles) and the browser
// reader (lib/): a tile set written by writeTileSet is accepted by
// TyphoonField and sampled back to the source values within the manifest's error.
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { writeTileSet } from "../../../../data-tools/tiles/writer.js";
import { TyphoonField } from "../../../../lib/field/TyphoonField";

const NX = 300; // > 256 columns: two LOD levels and two tiles at the finest level
const NY = 40;
const HEIGHTS = [100, 750, 3000];
const TIMES = ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"];
const LON0 = 100;
const LAT0 = 10;
const STEP = 0.25;

/** A field linear in longitude, latitude, height index and time: trilinear sampling reproduces it exactly. */
function speed(lon: number, lat: number, heightIndex: number, t: number): number {
  return 5 + 0.4 * (lon - LON0) - 0.3 * (lat - LAT0) + 2 * heightIndex + 3 * t;
}

let dir: string;
let maxError: number;
beforeAll(async () => {
  dir = path.join(mkdtempSync(path.join(os.tmpdir(), "typhoon-contract-")), "tiles");
  const result = await writeTileSet({
    outDir: dir,
    grid: {
      longitude: { start: LON0, step: STEP, count: NX },
      latitude: { start: LAT0, step: STEP, count: NY },
      heights: HEIGHTS,
      vertical: { name: "height", units: "m", values: HEIGHTS, heightSource: "height" },
    },
    times: TIMES,
    variables: [{ name: "speed", units: "m s-1", role: "speed" }],
    readSlab: async (_variable: string, t: number) => {
      const slab = new Float32Array(NX * NY * HEIGHTS.length);
      for (let k = 0; k < HEIGHTS.length; k++)
        for (let y = 0; y < NY; y++)
          for (let x = 0; x < NX; x++) slab[x + NX * (y + NY * k)] = speed(LON0 + x * STEP, LAT0 + y * STEP, k, t);
      return slab;
    },
    bits: 16,
    provenance: { sources: [], conversions: [], options: {} },
  });
  maxError = result.maxErrors.speed;
});
afterAll(() => rmSync(path.dirname(dir), { recursive: true, force: true }));

/** A fetch that serves the tile set from disk under a fake origin. */
const ORIGIN = "https://tiles.example/set/";
const fileFetch = async (url: string) => {
  const file = path.join(dir, decodeURIComponent(url.slice(ORIGIN.length)));
  const bytes = readFileSync(file);
  return {
    ok: true,
    status: 200,
    statusText: "OK",
    arrayBuffer: async () => bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength),
    text: async () => bytes.toString("utf8"),
  };
};

test("the writer's manifest has two LOD levels and the browser reader accepts it", async () => {
  const field = await TyphoonField.fromUrl(`${ORIGIN}manifest.json`, { fetch: fileFetch as never });
  expect(field.manifest.tiles.levels.length).toBe(2);
  expect(field.times).toEqual(TIMES);
  expect(field.variables.speed.units).toBe("m s-1");
  field.destroy();
});

test("values sampled in the browser reader equal the source within the manifest's maxError", async () => {
  const field = await TyphoonField.fromUrl(`${ORIGIN}manifest.json`, { fetch: fileFetch as never });
  const time = Date.parse("2017-08-22T02:00:00Z"); // a third of the way to the second step
  await field.prepareSample("speed", time);
  let checked = 0;
  for (const [lon, lat, k] of [
    [100.3, 10.6, 0],
    [140.1, 15.2, 1],
    [164.0, 19.5, 2],
    [171.5, 12.0, 1],
  ]) {
    const value = field.sample("speed", lon, lat, HEIGHTS[k], time);
    expect(value).toBeDefined();
    expect(Math.abs((value as number) - speed(lon, lat, k, 1 / 3))).toBeLessThanOrEqual(maxError + 1e-5);
    checked++;
  }
  expect(checked).toBe(4);
  // Outside the domain there is no value, not an extrapolation.
  expect(field.sample("speed", 99.0, 12.0, 750, time)).toBeUndefined();
  field.destroy();
});
