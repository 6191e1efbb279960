// The GPU ray caster against the CPU reference (lib/volume/cpuRayCaster.ts,
// float64, same geometry, transfer function and compositing) for the same
// camera, in every interpolation mode, between two time steps (weight 1/3), in 3D and on the 2D / Columbus view map.
import { openHarness } from "../../support/harness.js";
import { makeBrickEdgeTiles, makeSampleTiles } from "../../support/tiles.js";

/**
 * Allowed per-pixel RGB error (0–255) per mode: the mean over the image, the share of pixels off by more than 8, and
 * the worst pixel. Measured over the three views (docs/volume.md): mean 0.13–0.22; worst 0.7–1.5 (trilinear), 0.7–5.7
 * (hybrid); "nearest" flips a texel where a float32 sample lies on a cell face (worst 28.6, up to 0.26 % of pixels
 * past 8). The GPU reads R16F texels and an RGBA8 table and marches in float32. The controls (the right mode at the
 * wrong time, the earlier step alone, a third of a 3-hour step off; or the box clipped 6° elsewhere) measure mean
 * 0.59–0.76 and 1.3–1.7 % past 8, or mean 19, so they fail.
 */
const TOLERANCE = {
  nearest: { mean: 0.35, over8Ratio: 0.005, max: 255 },
  trilinear: { mean: 0.35, over8Ratio: 0.005, max: 4 },
  "trilinear-manual": { mean: 0.35, over8Ratio: 0.005, max: 4 },
  hybrid: { mean: 0.35, over8Ratio: 0.005, max: 10 },
};
const MODES = Object.keys(TOLERANCE);

let harness;
const manifests = {};
beforeAll(async () => {
  manifests.sample = await makeSampleTiles("sample");
  // The same storm model over 165° E – 165° W: the box and its textures cross the antimeridian.
  manifests.antimeridian = await makeSampleTiles("antimeridian", { bbox: "165,5,195,30" });
  // Far north, where the map's stretch is twofold: the opacity per metre must undo it step by step.
  manifests.north = await makeSampleTiles("north", { bbox: "100,50,140,70" });
  manifests.bricks = await makeBrickEdgeTiles();
  harness = await openHarness();
});
afterAll(async () => {
  await harness?.close();
});

async function run(spec) {
  const { result, problems } = await harness.run({
    width: spec.width,
    height: spec.height,
    module: "/test/render/volume/reference-page.js",
    exportName: "runReference",
    spec,
  });
  return { ...result, problems };
}

const VOLUME = {
  stepVoxels: 0.5,
  maximumSamples: 96,
  earlyTerminationAlpha: 0.98,
  valueRange: [0, 40],
  opacityStops: [
    { position: 0, opacity: 0.05 },
    { position: 1, opacity: 0.5 },
  ],
};

const UNIFORM_OPACITY = {
  opacityStops: [
    { position: 0, opacity: 0.15 },
    { position: 1, opacity: 0.5 },
  ],
};

describe.each([
  ["oblique view", "sample", { longitude: 117.5, latitude: 5, height: 2.2e6, heading: 0, pitch: -40 }, {}],
  [
    "top view with a section",
    "sample",
    { longitude: 117.5, latitude: 20, height: 3.5e6 },
    { clip: { west: 110, north: 26, maximumHeightM: 9000 } },
  ],
  [
    "across the antimeridian, clipped at 172° W",
    "antimeridian",
    { longitude: 180, latitude: -2, height: 2.5e6, heading: 0, pitch: -45 },
    { ...UNIFORM_OPACITY, clip: { east: -172 } },
    // The storm is not in this domain (its wind is nearly uniform): the control moves the clip by 6° instead.
    { east: -178 },
  ],
  // On the map: the same march through a box of map coordinates, the twin marching the same box.
  [
    "Columbus view, oblique",
    "sample",
    { longitude: 117.5, latitude: 5, height: 2.2e6, heading: 0, pitch: -40 },
    {},
    undefined,
    { sceneMode: "columbus" },
  ],
  [
    "2D on a Web Mercator map, with a section",
    "sample",
    { longitude: 117.5, latitude: 20, height: 3.5e6 },
    { clip: { west: 110, north: 26, maximumHeightM: 9000 } },
    undefined,
    { sceneMode: "2D", mapProjection: "web-mercator" },
  ],
  // Columbus view's map ends at ±180°: a box across it is drawn in two parts, one at each edge. Here the part past
  // 180°, at the map's west edge, clipped at 172° W (the control clips at 178° W).
  [
    "Columbus view at the map's west edge, a box across the antimeridian clipped at 172° W",
    "antimeridian",
    { longitude: -176, latitude: -2, height: 2.5e6, heading: 0, pitch: -45 },
    { ...UNIFORM_OPACITY, clip: { east: -172 } },
    { east: -178 },
    { sceneMode: "columbus" },
  ],
  // Calm air clear: below 10 m/s the table has no opacity, so empty-space skipping passes over most of the box
  // (the GPU skips, the CPU twin marches every sample: skipping must change nothing).
  [
    "oblique view, calm air clear (empty-space skipping)",
    "sample",
    { longitude: 114, latitude: 15, height: 1.0e6, heading: 0, pitch: -40 },
    {
      opacityStops: [
        { position: 0, opacity: 0 },
        { position: 0.25, opacity: 0 },
        { position: 1, opacity: 0.4 },
      ],
    },
    undefined,
    // Clear air covers most of the view: a twentieth of the pixels reach 0.02 of opacity.
    { coveredAtLeast: 0.05 },
  ],
  // At 50–70° N a map metre is 0.64–0.34 metres on the ground, east and (Web Mercator) north: each step's opacity is
  // taken back to metres with the projection's local scale, as the twin does.
  [
    "Columbus view on Web Mercator at 50–70° N",
    "north",
    { longitude: 120, latitude: 38, height: 2.5e6, heading: 0, pitch: -40 },
    UNIFORM_OPACITY,
    { north: 58 },
    { sceneMode: "columbus", mapProjection: "web-mercator" },
  ],
  // Brick edges (lib/field/brickLayout.ts), on a field with a sharp front at each: reads across them must be
  // seamless at every level. A screen-space error of 2 px brings the finest level at this small canvas; the default
  // brings level 0. The views look along the edges at 91.75° E and 1.75° N (finest level) and 123.75° E (level 0);
  // the box is clipped around them, so that no ray runs to the limb of this 150°-wide domain.
  [
    "across brick edges at the finest level",
    "bricks",
    { longitude: 92, latitude: -12, height: 1.5e6, heading: 0, pitch: -50 },
    { clip: { west: 80, east: 104, south: -25, north: 8 } },
    undefined,
    { field: { maximumScreenSpaceError: 2 }, level: 1, levelsUsed: [0, 1] },
  ],
  [
    "across brick edges at level 0",
    "bricks",
    { longitude: 123.75, latitude: -8, height: 2.5e6, heading: 0, pitch: -50 },
    { clip: { west: 110, east: 138, south: -25, north: 12 } },
    undefined,
    { level: 0 },
  ],
  // Near bricks at the finest level, far ones at level 0, side by side across the level-0 brick edge at 123.75° E
  // (each level-0 brick is 64°: the near one is refined, the far one is not): reads through a coarser brick, and
  // across the edge between levels, match the twin reading the level each brick's page says, the GPU skipping empty
  // space in the bricks of both levels. A page table read without its level's scale fails it (mean 25).
  [
    "near bricks fine, far bricks coarse",
    "bricks",
    { longitude: 117, latitude: -10, height: 0.7e6, heading: 90, pitch: -50 },
    {
      clip: { west: 110, east: 135, south: -25, north: 5 },
      // Clear below 20 m/s: the fronts stand out, and empty-space skipping reads the coarser bricks' cells too.
      opacityStops: [
        { position: 0, opacity: 0 },
        { position: 0.5, opacity: 0 },
        { position: 1, opacity: 0.5 },
      ],
    },
    undefined,
    { field: { maximumScreenSpaceError: 12 }, level: 1, levelsUsed: [0, 1] },
  ],
])("GPU matches the CPU reference: %s", (name, tiles, camera, extra, controlClip, setting) => {
  let result;
  beforeAll(async () => {
    result = await run({
      width: 96,
      height: 72,
      time: "2017-08-23T04:00:00Z",
      camera,
      manifest: manifests[tiles],
      modes: MODES,
      volume: { ...VOLUME, ...extra },
      controlClip,
      ...setting,
    });
  });

  test("renders with no page error or WebGL error, blending two steps", () => {
    expect(result.problems).toEqual([]);
    expect(result.glError).toBe(0);
    expect(result.weight).toBeCloseTo(1 / 3, 6);
    if (setting?.level !== undefined) {
      console.log(`${name}: drawn level ${result.level}, levels drawn ${result.levelsUsed.join(", ")}`);
      expect(result.level).toBe(setting.level);
      expect(result.bricks[0] * result.bricks[1]).toBeGreaterThan(4);
      expect(result.levelsUsed).toEqual(setting.levelsUsed ?? [setting.level]);
    }
  });

  test("the modes are different shader paths: nearest and hybrid images differ from trilinear's", () => {
    // A (nearly) uniform field looks the same in all.
    if (controlClip) return expect(result.modeDifference.nearest).toBeLessThan(0.01);
    expect(result.modeDifference.nearest).toBeGreaterThan(0.1);
    expect(result.modeDifference.hybrid).toBeGreaterThan(0);
  });

  test.each(MODES)("%s: within tolerance of the CPU image, and the wrong time step is not", (mode) => {
    const r = result.results[mode];
    console.log(
      `${name}, ${mode}: mean ${r.mean.toFixed(2)}, worst ${r.max.toFixed(1)}, past 8 ${(100 * r.over8Ratio).toFixed(2)} %; ` +
        `control mean ${r.control.mean.toFixed(2)}, covered ${(100 * r.coveredRatio).toFixed(1)} %`,
    );
    expect(r.coveredRatio).toBeGreaterThan(setting?.coveredAtLeast ?? 0.15);
    expect(r.mean).toBeLessThanOrEqual(TOLERANCE[mode].mean);
    expect(r.over8Ratio).toBeLessThanOrEqual(TOLERANCE[mode].over8Ratio);
    expect(r.max).toBeLessThanOrEqual(TOLERANCE[mode].max);
    expect(r.control.mean > TOLERANCE[mode].mean || r.control.over8Ratio > TOLERANCE[mode].over8Ratio).toBe(true);
  });
});
