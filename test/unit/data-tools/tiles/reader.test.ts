import { mkdir, readFile, rm, writeFile } from "node:fs/promises";
import { join } from "node:path";
import { DataError } from "../../../../data-tools/errors.js";
import { readManifest, readTile } from "../../../../data-tools/tiles/reader.js";
import { encodeTilePng } from "../../../../data-tools/tiles/png.js";
import { writeTileSet } from "../../../../data-tools/tiles/writer.js";
import { analyticOptions, analyticSlab, scratchFolder, testGrid } from "./synthetic.js";

const grid = testGrid(30, 20);
let scratch: Awaited<ReturnType<typeof scratchFolder>>;
let dir: string;
beforeAll(async () => {
  scratch = await scratchFolder();
  dir = join(scratch.dir, "tiles");
  await writeTileSet(analyticOptions(dir, grid, 16));
});
afterAll(async () => {
  await scratch.remove();
});

test("readTile returns the tile's size and its values in 3D-texture order", async () => {
  const tile = await readTile(dir, "u", 1, { level: 0, x: 0, y: 0 });
  expect([tile.width, tile.height, tile.depth, tile.values.length]).toEqual([30, 20, 3, 1800]);
  const source = analyticSlab(grid, "u", 1);
  const { maxError } = (await readManifest(dir)).variables.u;
  // Column 17, row 11 (from the south) of level 2: the same index in both.
  const index = 17 + 30 * (11 + 20 * 2);
  expect(Math.abs(tile.values[index] - source[index])).toBeLessThanOrEqual(maxError);
});

test.each([
  ["an unknown variable", "w", 0, { level: 0, x: 0, y: 0 }, `has no variable "w" (it has u, v)`],
  ["a time past the end", "u", 2, { level: 0, x: 0, y: 0 }, "time index 2 is out of range; the tile set has times 0…1"],
  ["a fractional time", "u", 0.5, { level: 0, x: 0, y: 0 }, "time index 0.5 is out of range"],
  ["a level past the finest", "u", 0, { level: 1, x: 0, y: 0 }, "level 1 is out of range; the tile set has levels 0…0"],
  ["a tile outside the level", "u", 0, { level: 0, x: 1, y: 0 }, "tile 1_0 is out of range; level 0 has 1 × 1 tiles"],
])("readTile of %s is a DataError naming the tile set", async (_, variable, time, tile, message) => {
  const read = readTile(dir, variable as string, time as number, tile as { level: number; x: number; y: number });
  await expect(read).rejects.toBeInstanceOf(DataError);
  await expect(read).rejects.toThrow(`${dir}: ${message}`);
});

describe("a damaged tile set", () => {
  let damaged: string;
  beforeEach(async () => {
    damaged = join(scratch.dir, `damaged-${Math.random().toString(16).slice(2)}`);
    await writeTileSet(analyticOptions(damaged, grid, 16));
  });

  test("a missing tile file is named", async () => {
    await rm(join(damaged, "v/0/0/0_0.png"));
    await expect(readTile(damaged, "v", 0, { level: 0, x: 0, y: 0 })).rejects.toThrow(
      `${join(damaged, "v/0/0/0_0.png")}: tile missing (ENOENT)`,
    );
  });

  test("a PNG of the wrong size says what it is and what was expected", async () => {
    await writeFile(
      join(damaged, "u/0/0/0_0.png"),
      encodeTilePng({ width: 30, height: 20, codes: new Uint16Array(600) }),
    );
    await expect(readTile(damaged, "u", 0, { level: 0, x: 0, y: 0 })).rejects.toThrow(
      `${join(damaged, "u/0/0/0_0.png")}: is 30 × 20 pixels, expected 30 × 60 (30 columns, 20 rows × 3 levels)`,
    );
  });

  test("a PNG of the wrong bit depth is refused", async () => {
    await writeFile(
      join(damaged, "u/0/0/0_0.png"),
      encodeTilePng({ width: 30, height: 60, codes: new Uint8Array(1800) }),
    );
    await expect(readTile(damaged, "u", 0, { level: 0, x: 0, y: 0 })).rejects.toThrow("is 8-bit, the manifest says 16");
  });

  test("a manifest of another format or version, or without a key, is refused with its path", async () => {
    const path = join(damaged, "manifest.json");
    const manifest = JSON.parse(await readFile(path, "utf8"));
    await writeFile(path, JSON.stringify({ ...manifest, version: 2 }));
    await expect(readManifest(damaged)).rejects.toThrow(
      `${path}: version 2 is not supported (this reader reads version 1)`,
    );
    await writeFile(path, JSON.stringify({ ...manifest, format: "webgl-wind" }));
    await expect(readManifest(damaged)).rejects.toThrow(
      `${path}: format is "webgl-wind", expected "cesium-typhoon-tiles"`,
    );
    const { tiles: _tiles, ...withoutTiles } = manifest;
    await writeFile(path, JSON.stringify(withoutTiles));
    await expect(readTile(damaged, "u", 0, { level: 0, x: 0, y: 0 })).rejects.toThrow(
      `${path}: manifest has no "tiles" key`,
    );
    await writeFile(path, "{ not json");
    await expect(readManifest(damaged)).rejects.toThrow(`${path}: is not valid JSON`);
  });

  test("a folder without manifest.json is not a tile set", async () => {
    const empty = join(scratch.dir, "empty");
    await mkdir(empty, { recursive: true });
    await expect(readManifest(empty)).rejects.toThrow(
      `${join(empty, "manifest.json")}: cannot be read (ENOENT); is ${empty} a tile set?`,
    );
  });
});
