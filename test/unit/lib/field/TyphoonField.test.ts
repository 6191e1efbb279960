import { DeveloperError, JulianDate, RuntimeError } from "cesium";
import { TyphoonField } from "../../../../lib/field/TyphoonField";
import type { TyphoonFieldError } from "../../../../lib/field/fieldTypes";
import type { FetchLike } from "../../../../lib/data/loader";
import { goodManifest, greyPng, response } from "../support/tileSet";

const BASE = "https://example.test/set/";
const heights = [100, 500, 1500];
// Value of u at time index t, exactly representable by the codes below (offset -10 - 10t, scale 0.001 (1 + t)).
const u = (t: number, i: number, j: number, k: number) =>
  -10 - 10 * t + 0.001 * (1 + t) * (100 * i + 37 * j + 1000 * k);

/** A 4 × 3 grid cut into 2-column tiles: level 1 has 2 × 2 tiles, level 0 one; `track` the optional storm track. */
function manifestJson(track?: unknown) {
  const m = goodManifest() as Record<string, any>; // eslint-disable-line @typescript-eslint/no-explicit-any
  if (track !== undefined) m.track = track;
  m.variables.u.quantization = [0, 1].map((t) => ({ offset: -10 - 10 * t, scale: 0.001 * (1 + t) }));
  m.tiles.maxColumns = 2;
  m.tiles.levels = [
    {
      longitude: { start: 120.5, step: 2, count: 2 },
      latitude: { start: 20.5, step: 2, count: 2 },
      tilesX: 1,
      tilesY: 1,
      factor: 2,
    },
    {
      longitude: { start: 120, step: 1, count: 4 },
      latitude: { start: 20, step: 1, count: 3 },
      tilesX: 2,
      tilesY: 2,
      factor: 1,
    },
  ];
  return JSON.stringify(m);
}

/** Tile PNG of level 1 (codes of u; the same codes at both times, decoded with each time's quantization) or level 0 (code 0). */
function tilePng(level: number, x: number, y: number): Uint8Array {
  const width = 2;
  const height = level === 0 ? 2 : Math.min(2, 3 - 2 * y);
  const codes = new Uint16Array(width * height * heights.length);
  for (let k = 0; k < heights.length; k++)
    for (let r = 0; r < height; r++)
      for (let c = 0; c < width; c++)
        codes[c + width * (r + height * k)] = level === 0 ? 0 : 100 * (2 * x + c) + 37 * (2 * y + r) + 1000 * k;
  return greyPng(codes, width, height * heights.length, 16);
}

function makeFetch(overrides: Record<string, () => ReturnType<typeof response>> = {}, track?: unknown) {
  const requests: string[] = [];
  const fetch: FetchLike = async (url) => {
    requests.push(url);
    if (overrides[url]) return overrides[url]();
    if (url === `${BASE}manifest.json`) return response(200, manifestJson(track));
    const match = /u\/(\d+)\/(\d+)\/(\d+)_(\d+)\.png$/.exec(url);
    if (!match) return response(404);
    const [, level, x, y] = match.slice(1).map(Number);
    return response(200, tilePng(level, x, y));
  };
  return { fetch, requests };
}

describe("TyphoonField (CPU side)", () => {
  test("fromUrl exposes grid, times, variables", async () => {
    const field = await TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: makeFetch().fetch });
    expect(field.grid.heights).toEqual(heights);
    expect(field.times).toEqual(["2017-08-22T00:00:00Z", "2017-08-22T03:00:00Z"]);
    expect(field.timesMs[1] - field.timesMs[0]).toBe(3 * 3600e3);
    expect(field.variables.u).toMatchObject({ units: "m s-1", role: "u", min: -20, max: 40, bits: 16 });
    field.destroy();
    expect(field.isDestroyed()).toBe(true);
  });

  test("fromUrl turns a bad manifest or HTTP error into a RuntimeError naming the URL", async () => {
    const bad = makeFetch({ [`${BASE}manifest.json`]: () => response(200, '{"format":"x"}') });
    await expect(TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: bad.fetch })).rejects.toThrow(RuntimeError);
    const missing = makeFetch({ [`${BASE}manifest.json`]: () => response(404) });
    await expect(TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: missing.fetch })).rejects.toThrow(
      `${BASE}manifest.json: HTTP 404`,
    );
    await expect(
      TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: bad.fetch, timeMode: "loop" as "clamp" }),
    ).rejects.toThrow(DeveloperError);
    await expect(TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: bad.fetch, tileTimeoutMs: 0 })).rejects.toThrow(
      "options.tileTimeoutMs must be a number > 0, got 0",
    );
  });

  test("a lost WebGL context is reported once, as kind 'context-lost', naming the primitive", async () => {
    const field = await TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: makeFetch().fetch });
    const reports: unknown[] = [];
    field.errorEvent.addEventListener((error) => reports.push(error));
    field.reportContextLost("TyphoonVolumePrimitive");
    field.reportContextLost("WindParticlePrimitive");
    expect(reports).toHaveLength(1);
    expect(reports[0]).toMatchObject({ kind: "context-lost", primitive: "TyphoonVolumePrimitive" });
    expect((reports[0] as { message: string }).message).toMatch(/WebGL context was lost.*Reload the page/);
    field.destroy();
  });

  test("loadVolume assembles a level from its tiles, each fetched once", async () => {
    const { fetch, requests } = makeFetch();
    const field = await TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch });
    const volume = await field.loadVolume("u", 1);
    for (let k = 0; k < 3; k++)
      for (let j = 0; j < 3; j++)
        for (let i = 0; i < 4; i++) expect(volume[i + 4 * (j + 3 * k)]).toBeCloseTo(u(1, i, j, k), 4);
    await field.loadVolume("u", 1);
    expect(requests.filter((r) => r.endsWith(".png"))).toHaveLength(4);
    await expect(field.loadVolume("v", 0)).rejects.toThrow(
      'TyphoonField.loadVolume: variable must be one of "u", got "v".',
    );
    field.destroy();
  });

  test("sample blends two loaded time steps trilinearly, across tile borders", async () => {
    const field = await TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: makeFetch().fetch });
    const time = JulianDate.fromIso8601("2017-08-22T01:00:00Z");
    expect(field.sample("u", 121.5, 21.5, 300, time)).toBeUndefined();
    await field.prepareSample("u", time);
    // Cell (1.5, 1.5) in index space lies between tiles; height 300 m is halfway from level 0 to 1.
    const w = 1 / 3;
    const at = (t: number) => u(t, 1.5, 1.5, 0.5);
    expect(field.sample("u", 121.5, 21.5, 300, time)).toBeCloseTo(at(0) + (at(1) - at(0)) * w, 4);
    expect(field.sample("u", 121.5, 21.5, 300, new Date("2017-08-22T03:00:00Z"))).toBeCloseTo(at(1), 4);
    expect(field.sample("u", 130, 21.5, 300, time)).toBeUndefined();
    field.destroy();
  });

  test('with a track, sample reads each step shifted along it ("motion"), or in place ("linear")', async () => {
    // The storm moves 1° east and 1° north in the 3 h step (150 km: 14 m/s). At a third of the step, a point 0.5°
    // from the centre there (well within 300 km) reads step 0 a third of the move back and step 1 two thirds on.
    const track = {
      source: "test",
      points: [
        { longitude: 120, latitude: 20 },
        { longitude: 121, latitude: 21 },
      ],
    };
    const field = await TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: makeFetch({}, track).fetch });
    expect(field.timeBlending).toBe("motion");
    const time = JulianDate.fromIso8601("2017-08-22T01:00:00Z");
    await field.prepareSample("u", time);
    const w = 1 / 3;
    const motion = (1 - w) * u(0, 2 / 3, 1 / 6, 0.5) + w * u(1, 5 / 3, 7 / 6, 0.5);
    const linear = (1 - w) * u(0, 1, 0.5, 0.5) + w * u(1, 1, 0.5, 0.5);
    // u is linear in space, so the two differ only by the change of its gradient between the steps: 0.03 m/s.
    expect(Math.abs(motion - linear)).toBeGreaterThan(0.02);
    expect(field.sample("u", 121, 20.5, 300, time)).toBeCloseTo(motion, 4);
    field.timeBlending = "linear";
    expect(field.sample("u", 121, 20.5, 300, time)).toBeCloseTo(linear, 4);
    expect(() => (field.timeBlending = "shifted" as "linear")).toThrow(
      'TyphoonField.timeBlending must be one of "motion", "linear", got "shifted".',
    );
    field.destroy();
    // The option, and a pair with a step the storm was not found in (linear).
    const gap = { source: "test", points: [{ longitude: 120, latitude: 20 }, null] };
    const linearField = await TyphoonField.fromUrl(`${BASE}manifest.json`, {
      fetch: makeFetch({}, track).fetch,
      timeBlending: "linear",
    });
    const gapField = await TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch: makeFetch({}, gap).fetch });
    for (const f of [linearField, gapField]) {
      await f.prepareSample("u", time);
      expect(f.sample("u", 121, 20.5, 300, time)).toBeCloseTo(linear, 4);
      f.destroy();
    }
  });

  test("a failing tile is retried, then reported through errorEvent; loadVolume rejects naming it", async () => {
    const broken = `${BASE}u/0/1/1_1.png`;
    const { fetch, requests } = makeFetch({ [broken]: () => response(200, new Uint8Array([1, 2, 3])) });
    const field = await TyphoonField.fromUrl(`${BASE}manifest.json`, { fetch });
    const errors: TyphoonFieldError[] = [];
    field.errorEvent.addEventListener((error) => errors.push(error));
    const originalSetTimeout = globalThis.setTimeout;
    // Retries wait 0.5 s, 1 s, 2 s: run them at once.
    globalThis.setTimeout = ((callback: () => void) => originalSetTimeout(callback, 0)) as typeof setTimeout;
    try {
      await expect(field.loadVolume("u", 0)).rejects.toThrow(
        `Tile ${broken} failed to load: Tile ${broken} is not a readable PNG`,
      );
    } finally {
      globalThis.setTimeout = originalSetTimeout;
    }
    expect(requests.filter((r) => r === broken)).toHaveLength(4);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatchObject({ url: broken, variable: "u", timeIndex: 0, level: 1, x: 1, y: 1, attempts: 4 });
    field.destroy();
  });
});
