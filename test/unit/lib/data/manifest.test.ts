import { parseManifest } from "../../../../lib/data/manifest";
import { TileDataError } from "../../../../lib/data/errors";
import { globalManifestJson, goodManifest } from "../support/tileSet";

const URL = "https://example.test/sets/hato/manifest.json";
type Json = Record<string, any>; // eslint-disable-line @typescript-eslint/no-explicit-any

function parseWith(edit: (m: Json) => void, options = {}) {
  const manifest = goodManifest() as Json;
  edit(manifest);
  return () => parseManifest(JSON.stringify(manifest), URL, options);
}

describe("parseManifest", () => {
  test("reads a valid manifest, keeping the contract's values", () => {
    const manifest = parseManifest(JSON.stringify(goodManifest()), URL);
    expect(manifest.grid.heights).toEqual([100, 500, 1500]);
    expect(manifest.times).toHaveLength(2);
    expect(manifest.variables.u.quantization[1]).toEqual({ offset: -20, scale: 0.002 });
    expect(manifest.tiles.levels[0].tilesX).toBe(1);
  });

  test("reads the optional track (one point or null per time) and refuses a malformed one", () => {
    const track = { source: "hato.csv (CSV)", points: [{ longitude: 114.5, latitude: 21.5, maxWindMps: 46.3 }, null] };
    const read = parseWith((m) => (m.track = track))();
    expect(read.track).toEqual(track);
    expect(parseManifest(JSON.stringify(goodManifest()), URL).track).toBeUndefined();
    expect(parseWith((m) => (m.track = { ...track, points: [null] }))).toThrow(/track\.points/);
    expect(parseWith((m) => (m.track = { ...track, points: [{ longitude: 114.5, latitude: 95 }, null] }))).toThrow(
      /track\.points\[0\]\.latitude/,
    );
    expect(
      parseWith((m) => (m.track = { ...track, points: [{ longitude: 114.5, latitude: 20, eye: 1 }, null] })),
    ).toThrow(/eye/);
    expect(parseWith((m) => (m.track = { points: track.points }))).toThrow(/source/);
  });

  test("reads a four-level global pyramid laid out by the contract's formulas", () => {
    const m = globalManifestJson();
    const manifest = parseManifest(JSON.stringify(m), URL);
    expect(manifest.tiles.levels.map((l) => [l.longitude.count, l.latitude.count])).toEqual([
      [180, 91],
      [360, 181],
      [720, 361],
      [1440, 721],
    ]);
  });

  test.each([
    ["malformed JSON", () => parseManifest("{ not json", URL), /not valid JSON/],
    ["a wrong format name", parseWith((m) => (m.format = "other-tiles")), /format must be "cesium-typhoon-tiles"/],
    [
      "a newer version",
      parseWith((m) => (m.version = 2)),
      /version must be one this library reads \(1\), got number 2/,
    ],
    ["a missing key", parseWith((m) => delete m.grid.heights), /grid lacks the key "heights"/],
    ["an unknown top-level key", parseWith((m) => (m.extra = 1)), /unknown key "extra"/],
    ["a mistyped count", parseWith((m) => (m.grid.longitude.count = "4")), /grid.longitude.count must be an integer/],
    [
      "a zero count",
      parseWith((m) => (m.grid.latitude.count = 0)),
      /grid.latitude.count must be an integer in \[1, 100000\]/,
    ],
    [
      "an absurd count",
      parseWith((m) => (m.grid.longitude.count = 1e6)),
      /grid.longitude.count must be an integer in \[1, 100000\], got number 1000000/,
    ],
    [
      "too many heights",
      parseWith((m) => (m.grid.heights = Array.from({ length: 1025 }, (_, i) => i))),
      /grid.heights must be an array of 1 to 1024/,
    ],
    ["heights not ascending", parseWith((m) => (m.grid.heights = [100, 90, 200])), /grid.heights\[1\] must be greater/],
    ["a non-UTC time", parseWith((m) => (m.times[1] = "2017-08-22 03:00")), /times\[1\] must be an ISO-8601 UTC time/],
    [
      "times not ascending",
      parseWith((m) => (m.times = [m.times[1], m.times[0]])),
      /times\[1\] must be later than times\[0\]/,
    ],
    [
      "a quantization per time missing",
      parseWith((m) => m.variables.u.quantization.pop()),
      /variables.u.quantization must be one entry per time \(2\)/,
    ],
    [
      "a wrong missing code",
      parseWith((m) => (m.variables.u.missingCode = 0)),
      /missingCode must be 2\^bits − 1 = 65535/,
    ],
    ["a bit depth of 12", parseWith((m) => (m.variables.u.bits = 12)), /variables.u.bits must be one of 8, 16/],
    [
      "a level count off the formula",
      parseWith((m) => m.tiles.levels.push(m.tiles.levels[0])),
      /tiles.levels must be an array of 1 to 1 entries/,
    ],
    [
      "a level factor off the formula",
      parseWith((m) => (m.tiles.levels[0].factor = 2)),
      /tiles.levels\[0\].factor must be 2\^\(levels − 1 − 0\) = 1/,
    ],
    [
      "a level size off the grid",
      parseWith((m) => (m.tiles.levels[0].longitude.count = 5)),
      /tiles.levels\[0\].longitude.count must be 4/,
    ],
    [
      "a wrong tilesX",
      parseWith((m) => (m.tiles.levels[0].tilesX = 2)),
      /tilesX must be ceil\(count \/ maxColumns\) = 1/,
    ],
    [
      "tiles leaving the base through ../",
      parseWith((m) => (m.tiles.url = "../{variable}/{time}/{level}/{x}_{y}.png")),
      /outside the manifest's folder/,
    ],
    [
      "tiles at another origin",
      parseWith((m) => (m.tiles.url = "https://evil.test/{variable}/{time}/{level}/{x}_{y}.png")),
      /outside the manifest's folder/,
    ],
    [
      "tiles at an absolute path",
      parseWith((m) => (m.tiles.url = "/{variable}/{time}/{level}/{x}_{y}.png")),
      /outside the manifest's folder/,
    ],
    [
      "an encoded ../",
      parseWith((m) => (m.tiles.url = "%2e%2e/{variable}/{time}/{level}/{x}_{y}.png")),
      /outside the manifest's folder/,
    ],
    [
      "a variable named ..",
      parseWith((m) => ((m.variables[".."] = m.variables.u), delete m.variables.u)),
      /for variable "\.\."/,
    ],
    [
      "a template without {y}",
      parseWith((m) => (m.tiles.url = "{variable}/{time}/{level}/{x}.png")),
      /lacks the placeholder \{y\}/,
    ],
  ])("refuses %s, naming the URL", (_name, parse, message) => {
    expect(parse).toThrow(TileDataError);
    expect(parse).toThrow(message);
    expect(parse).toThrow(URL);
  });

  test("refuses more than 1e6 tiles before allocating anything for them", () => {
    const parse = parseWith((m) => {
      m.times = Array.from({ length: 100_000 }, (_, i) => new Date(Date.UTC(2017, 0, 1) + i * 3600e3).toISOString());
      m.variables.u.quantization = m.times.map(() => ({ offset: 0, scale: 1 }));
      m.variables.v = m.variables.u;
      m.variables.w = m.variables.u;
      m.variables.s = m.variables.u;
      m.variables.t = m.variables.u;
      m.variables.x = m.variables.u;
      m.variables.y = m.variables.u;
      m.variables.z = m.variables.u;
      m.variables.q = m.variables.u;
      m.variables.r = m.variables.u;
      m.variables.p = m.variables.u;
    });
    expect(parse).toThrow(/the tile set must be at most 1000000 tiles, got number 1100000/);
  });

  test("accepts tiles at another origin when the app allows it", () => {
    const parse = parseWith((m) => (m.tiles.url = "https://cdn.test/{variable}/{time}/{level}/{x}_{y}.png"), {
      allowCrossOriginTiles: true,
    });
    expect(parse().tiles.url).toMatch(/^https:\/\/cdn.test/);
  });
});
