import { readFile } from "node:fs/promises";
import { join } from "node:path";
import { tileUrl, validateManifest } from "../../../../data-tools/tiles/manifest.js";
import { writeTileSet } from "../../../../data-tools/tiles/writer.js";
import { checkSchema } from "./schema-check.js";
import { analyticOptions, scratchFolder, testGrid } from "./synthetic.js";

let scratch: Awaited<ReturnType<typeof scratchFolder>>;
let manifest: Record<string, unknown>;
let schema: Record<string, unknown>;
beforeAll(async () => {
  scratch = await scratchFolder();
  // 300 × 20 columns: two levels, so the schema sees more than one level entry.
  const out = join(scratch.dir, "tiles");
  await writeTileSet(analyticOptions(out, testGrid(300, 20), 16));
  manifest = JSON.parse(await readFile(join(out, "manifest.json"), "utf8"));
  schema = JSON.parse(await readFile(new URL("../../../../docs/manifest.schema.json", import.meta.url), "utf8"));
});
afterAll(async () => {
  await scratch.remove();
});

/** Marks a key to delete in `changed`. */
const DELETE = Symbol("delete");

/** A deep copy of the written manifest with the value at `path` ("a.b.0.c") replaced, or deleted. */
function changed(path: string, value: unknown): unknown {
  const copy = structuredClone(manifest);
  const keys = path.split(".");
  const last = keys.pop() as string;
  let node = copy as Record<string, unknown>;
  for (const key of keys) node = node[key] as Record<string, unknown>;
  if (value === DELETE) delete node[last];
  else node[last] = value;
  return copy;
}

describe("docs/manifest.schema.json", () => {
  test("accepts the manifest writeTileSet wrote", () => {
    expect(checkSchema(schema, manifest)).toEqual([]);
    expect((manifest.tiles as { levels: unknown[] }).levels).toHaveLength(2);
  });

  test.each([
    ["another format", "format", "webgl-wind", '$.format: is not "cesium-typhoon-tiles"'],
    ["another version", "version", 2, "$.version: is not 1"],
    ["no tiles key", "tiles", DELETE, '$: missing "tiles"'],
    ["an unknown top-level key", "extra", 1, "$.extra: not allowed"],
    ["a 12-bit variable", "variables.u.bits", 12, "$.variables.u.bits: is not one of [8,16]"],
    ["a variable without units", "variables.v.units", DELETE, '$.variables.v: missing "units"'],
    ["a negative step", "grid.latitude.step", -0.25, "$.grid.latitude.step: not above 0"],
    ["a fractional tile count", "tiles.levels.0.tilesX", 1.5, "$.tiles.levels[0].tilesX: is not integer"],
    ["a local time", "times.0", "2017-08-22 08:00", "$.times[0]: does not match"],
    ["no times", "times", [], "$.times: fewer than 1 items"],
  ])("rejects %s", (_, path, value, message) => {
    const errors = checkSchema(schema, changed(path, value));
    expect(errors.some((error) => error.startsWith(message))).toBe(true);
  });
});

describe("validateManifest", () => {
  test("returns the manifest writeTileSet wrote", () => {
    expect(validateManifest(manifest, "m.json")).toBe(manifest);
  });

  test.each([
    ["another format", "format", "x", 'm.json: format is "x", expected "cesium-typhoon-tiles"'],
    [
      "a missing version",
      "version",
      DELETE,
      "m.json: version undefined is not supported (this reader reads version 1)",
    ],
    ["a missing key", "provenance", DELETE, 'm.json: manifest has no "provenance" key'],
    ["a wrong missing code", "variables.u.missingCode", 255, "m.json: variables.u.missingCode is not 2^bits − 1"],
    [
      "one quantization too few",
      "variables.v.quantization",
      [{ offset: 0, scale: 1 }],
      "m.json: variables.v.quantization has 1 entries for 2 times",
    ],
    [
      "a string count",
      "tiles.levels.1.longitude.count",
      "300",
      "m.json: tiles.levels[1].longitude.count is not a positive integer",
    ],
    [
      "mismatched vertical levels",
      "grid.heights",
      [110.8, 323.4],
      "m.json: grid.vertical.values and grid.heights differ in length",
    ],
    [
      "an unknown role",
      "variables.u.role",
      "x",
      'm.json: variables.u.role is "x", expected one of u, v, w, speed, scalar',
    ],
  ])("rejects %s with one line naming the key", (_, path, value, message) => {
    expect(() => validateManifest(changed(path, value), "m.json")).toThrow(message);
  });

  test("rejects an array with one line", () => {
    expect(() => validateManifest([1, 2], "m.json")).toThrow("m.json: manifest is not an object");
  });
});

test("tileUrl fills the template: variable, time index, level, x_y", () => {
  expect(tileUrl({ tiles: { url: "{variable}/{time}/{level}/{x}_{y}.png" } }, "u", 3, 2, 1, 0)).toBe("u/3/2/1_0.png");
  expect(tileUrl({ tiles: { url: "t/{level}-{x}-{y}-{variable}@{time}" } }, "speed", 0, 1, 5, 7)).toBe(
    "t/1-5-7-speed@0",
  );
});
