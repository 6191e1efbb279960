// Scene modes (docs/scene-modes.md): particles held at known places are drawn where the scene's map projection
// puts them, in 2D (Geographic and Web Mercator, and across the antimeridian) and in Columbus view (heights
// exaggerated as in 3D), within a pixel; and no mode, camera or morph makes either primitive stop the host's
// rendering, while the particles keep their state and the live WebGL objects stay level over the morphs.
import { mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { launchBrowser } from "../../support/browser.js";
import { runInHarnessPage } from "../../support/harness.js";
import { REPO_ROOT, startTestServer } from "../../support/server.js";
import { makeSampleTiles, writeUniformWindTiles } from "../../support/tiles.js";

const WORK = path.join(REPO_ROOT, ".tmp/render-modes");
const PAGE = "/test/render/modes/modes-page.js";
const SLAB_URL = "/.tmp/render-modes/slab/manifest.json";
const ANTIMERIDIAN_URL = "/.tmp/render-modes/antimeridian/manifest.json";

/** @type {Awaited<ReturnType<typeof startTestServer>>} */
let server;
/** @type {Awaited<ReturnType<typeof launchBrowser>>} */
let chromium;
/** @type {string} */
let sampleUrl;
beforeAll(async () => {
  rmSync(WORK, { recursive: true, force: true });
  mkdirSync(WORK, { recursive: true });
  await writeUniformWindTiles(path.join(WORK, "slab"), { start: 120, step: 0.5, count: 21 });
  // 170° E to 170° W, stored as 170 … 190.
  await writeUniformWindTiles(path.join(WORK, "antimeridian"), { start: 170, step: 0.5, count: 41 });
  sampleUrl = await makeSampleTiles("sample");
  server = await startTestServer();
  chromium = await launchBrowser();
});
afterAll(async () => {
  await chromium?.close();
  await server?.close();
});

/** @param {string} exportName @param {unknown} spec */
async function run(exportName, spec) {
  const { result, problems } = await runInHarnessPage(chromium.browser, server.url, {
    width: 240,
    height: 180,
    module: PAGE,
    exportName,
    spec,
  });
  return { ...result, problems };
}

const GRID = [122, 125, 128].flatMap((lon) => [17.5, 22.5].map((lat) => [lon, lat, 0]));
const distance = (/** @type {number[]} */ a, /** @type {number[]} */ b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

const PLACEMENTS = [
  {
    name: "2D, Geographic",
    sceneMode: "2D",
    mapProjection: "geographic",
    camera: { longitude: 125, latitude: 20, height: 1.6e6 },
    points: GRID,
  },
  {
    name: "2D, Web Mercator",
    sceneMode: "2D",
    mapProjection: "web-mercator",
    camera: { longitude: 125, latitude: 20, height: 1.6e6 },
    points: GRID,
  },
  {
    name: "Columbus view, tilted, heights exaggerated",
    sceneMode: "columbus",
    mapProjection: "geographic",
    camera: { longitude: 125, latitude: 12, height: 1.2e6, pitch: -45 },
    points: GRID.map(([lon, lat], i) => [lon, lat, i % 2 === 0 ? 0 : 8000]),
  },
  {
    name: "2D across the antimeridian",
    sceneMode: "2D",
    mapProjection: "web-mercator",
    manifestUrl: ANTIMERIDIAN_URL,
    acrossAntimeridian: true,
    camera: { longitude: 180, latitude: 20, height: 1.6e6 },
    points: [176, 179.2, 180.8, 184].flatMap((lon) => [18, 22].map((lat) => [lon, lat, 0])),
  },
];

describe.each(PLACEMENTS)("particle heads in $name", (placement) => {
  /** @type {any} */
  let result;
  beforeAll(async () => {
    result = await run("measurePlacedHeads", {
      manifestUrl: SLAB_URL,
      time: "2017-08-22T03:00:00Z",
      ...placement,
    });
  });

  test("render with no page, console or render error", () => {
    expect(result.problems).toEqual([]);
    expect(result.errors).toEqual([]);
  });

  test("the expected places agree with Cesium's SceneTransforms (the reference is right)", () => {
    // SceneTransforms places 2D points in a view across the antimeridian on the map's wrong side (by ~180 px
    // here); there the reference is the map's own geometry alone, checked by the heads landing on it.
    if (placement.acrossAntimeridian) return;
    for (const head of result.heads) {
      expect(distance(head.particleWindow, head.cesiumWindow)).toBeLessThan(0.5);
    }
  });

  test("each head is drawn within a pixel of where the map projection puts it", () => {
    const offsets = result.heads.map((/** @type {any} */ head) => distance(head.measured, head.expected));
    console.log(
      `${placement.name}: heads off by ${offsets.map((/** @type {number} */ d) => d.toFixed(2)).join(", ")} px`,
    );
    for (const head of result.heads) expect(head.pixels).toBeGreaterThan(10);
    expect(Math.max(...offsets)).toBeLessThan(1);
  });

  test("the other projection would put them elsewhere (the check can fail)", () => {
    const wrong = Math.max(
      ...result.heads.map((/** @type {any} */ head) => distance(head.otherProjection, head.expected)),
    );
    expect(wrong).toBeGreaterThan(3);
  });
});

test("no scene mode, camera or morph stops the host's rendering; particles keep their state; objects stay level", async () => {
  const result = await run("everyModeAndMorph", {
    manifestUrl: sampleUrl,
    mapProjection: "geographic",
    time: "2017-08-23T03:00:00Z",
    morphs: 21,
    morphDurationS: 0.05,
  });
  console.log(
    `views ${result.viewsMs.toFixed(0)} ms, morphs ${result.morphsMs.toFixed(0)} ms, ${result.morphFrames} frames mid-morph`,
  );
  expect(result.problems).toEqual([]);
  expect(result.errors).toEqual([]);
  // Every mode was reached from every camera.
  expect(result.views.map((/** @type {any} */ v) => v.sceneMode)).toEqual(
    [2, 1, 3].flatMap((mode) => Array(5).fill(mode)),
  );
  // The volume's pick() finds the storm under the view's centre in every mode, and nothing off view.
  for (const view of result.views.filter((/** @type {any} */ v) => v.name === "domain")) expect(view.picked).toBe(true);
  for (const view of result.views.filter((/** @type {any} */ v) => v.name === "offView"))
    expect(view.picked).toBe(false);
  // The morphs were drawn through (not skipped), the clock ran and the particles went on stepping.
  expect(result.morphFrames).toBeGreaterThan(0);
  expect(result.clockAdvanced).toBe(true);
  expect(result.stepsAfter).toBeGreaterThan(result.stepsBefore);
  // Both layers draw in every mode; the volume says once that it is not drawn during the morphs themselves.
  expect(result.warnings).toHaveLength(1);
  expect(result.warnings[0]).toMatch(/TyphoonVolumePrimitive: not drawn during a scene-mode morph/);
  // No kind of WebGL object grows over 18 more morphs (Cesium's shader cache may free a program it no longer uses).
  for (const [kind, count] of Object.entries(result.afterLast)) {
    expect([kind, count]).toEqual([kind, Math.min(count, result.afterFirstCycle[kind])]);
  }
}, 600_000);
