// Fusion probes (paper section 3.3): white particles in front of, inside and behind a uniform red slab of
// volume, beside it, and a yellow polyline entity inside it, in one and in several frusta, log depth on and
// off, with MSAA, and in Columbus view and 2D. Each expected colour comes from another render of the same scene
// (see probe-page.js): red has no green, so a pixel's green is 255 · (1 − α) of the volume in front of a white particle, and the
// globe's green times (1 − α) in a render of the volume alone over the bare globe gives that α.
import { openHarness } from "../../support/harness.js";
import { SLAB_MANIFEST_URL, writeSlabTiles } from "../../support/tiles.js";

let harness;
beforeAll(async () => {
  await writeSlabTiles();
  harness = await openHarness();
});
afterAll(async () => {
  await harness?.close();
});

async function probe(spec) {
  const { result, problems } = await harness.run({
    width: 240,
    height: 180,
    module: "/test/render/fusion/probe-page.js",
    exportName: "runProbes",
    spec: { width: 240, height: 180, manifestUrl: SLAB_MANIFEST_URL, ...spec },
  });
  return { ...result, problems };
}

const green = (rgb) => rgb[1];
const close = (a, b, tolerance) => a.every((value, i) => Math.abs(value - b[i]) <= tolerance);

const CONFIGURATIONS = [
  { name: "log depth on, one frustum", logarithmicDepthBuffer: true, cameraHeightM: 2.5e6, frustums: 1 },
  { name: "log depth off, one frustum", logarithmicDepthBuffer: false, cameraHeightM: 2.5e6, frustums: 1 },
  {
    name: "log depth off, several frusta",
    logarithmicDepthBuffer: false,
    cameraHeightM: 2.5e6,
    farToNearRatio: 1.6,
    frustums: "several",
  },
  {
    name: "log depth on, several frusta",
    logarithmicDepthBuffer: true,
    cameraHeightM: 2.5e6,
    farToNearRatio: 1.6,
    frustums: "several",
  },
  { name: "log depth on, MSAA ×4", logarithmicDepthBuffer: true, cameraHeightM: 2.5e6, msaaSamples: 4, frustums: 1 },
  // On the map: the slab is a box of map coordinates, the same probes (docs/scene-modes.md).
  {
    name: "Columbus view, log depth on",
    sceneMode: "columbus",
    logarithmicDepthBuffer: true,
    cameraHeightM: 2.5e6,
    frustums: 1,
  },
  // 2D splits the depth into frusta 1,750 km deep (Scene.nearToFarDistance2D) that the globe's coarse tiles span:
  // here the slab and the particle behind it fall into different frusta.
  { name: "2D", sceneMode: "2D", cameraHeightM: 2.5e6, frustums: "several", lambdaAcrossFrusta: false },
];

describe.each(CONFIGURATIONS)("$name", (configuration) => {
  /** @type {any} */
  let result;
  beforeAll(async () => {
    result = await probe(configuration);
  });

  test("renders cleanly in the frusta asked for", () => {
    expect(result.error).toBeUndefined();
    expect(result.problems).toEqual([]);
    expect(result.errors).toEqual([]);
    expect(result.glError).toBe(0);
    if (configuration.frustums === 1) expect(result.frustums).toBe(1);
    else expect(result.frustums).toBeGreaterThan(1);
  });

  test("ray hits neither: the background; only the volume: the volume alone", () => {
    const { fused, background, volumeOnly } = result.variants;
    expect(close(fused.neither, background.neither, 3)).toBe(true);
    expect(close(fused.onlyVolume, volumeOnly.onlyVolume, 3)).toBe(true);
    // The slab is really there and dense: it takes most of the globe's green.
    expect(green(volumeOnly.onlyVolume)).toBeLessThan(0.45 * green(background.onlyVolume));
  });

  test("ray hits only a particle: the particle's own white", () => {
    expect(Math.min(...result.variants.fused.onlyParticle)).toBeGreaterThanOrEqual(250);
  });

  test("hybrid: in front fully visible, inside seen through the volume before it, behind hidden by its opacity", () => {
    const { fused, background, volumeOnly, frontOfInside } = result.variants;
    expect(Math.min(...fused.front)).toBeGreaterThanOrEqual(250);
    const alphaFrontOfInside = 1 - green(frontOfInside.inside) / green(background.inside);
    const alphaWhole = 1 - green(volumeOnly.behind) / green(background.behind);
    console.log(
      `${configuration.name}: α in front of the inside particle ${alphaFrontOfInside.toFixed(3)}, ` +
        `whole slab ${alphaWhole.toFixed(3)}; greens front ${green(fused.front)}, inside ${green(fused.inside)}, ` +
        `behind ${green(fused.behind)}`,
    );
    expect(alphaFrontOfInside).toBeGreaterThan(0.2);
    expect(alphaWhole).toBeGreaterThan(alphaFrontOfInside + 0.1);
    expect(Math.abs(green(fused.inside) - 255 * (1 - alphaFrontOfInside))).toBeLessThanOrEqual(8);
    expect(Math.abs(green(fused.behind) - 255 * (1 - alphaWhole))).toBeLessThanOrEqual(8);
  });

  test("λ = 1 shows the particle behind the volume whole; fusion off draws every particle over the volume", () => {
    const { lambda1, unfused, fused } = result.variants;
    expect(green(fused.behind)).toBeLessThan(200);
    expect(green(lambda1.inside)).toBeGreaterThanOrEqual(250);
    // λ acts within a frustum: a particle drawn in a farther frustum than the volume in front of it is composited
    // there, and the nearer frustum's volume then blends over it as over the scene (docs/fusion.md).
    if (configuration.lambdaAcrossFrusta === false) {
      expect(green(lambda1.behind)).toBeLessThan(200);
      return;
    }
    expect(green(lambda1.behind)).toBeGreaterThanOrEqual(250);
    // Unfused, Cesium draws the volume once, in the nearest frustum, after the farther frusta drew their
    // particles: the plain overlay (particles over the volume) holds in one frustum only.
    if (configuration.frustums !== 1) return;
    expect(Math.min(...unfused.behind)).toBeGreaterThanOrEqual(250);
    expect(Math.min(...unfused.inside)).toBeGreaterThanOrEqual(250);
  });

  test("a polyline entity inside the volume: seen through the volume before it; it hides the particle behind it and not the one in front", () => {
    const { fused, background, frontOfInside, unfused } = result.variants;
    // Outside the slab's footprint the line is its own yellow (no blue).
    expect(fused.polylineOutside[0]).toBeGreaterThanOrEqual(245);
    expect(fused.polylineOutside[1]).toBeGreaterThanOrEqual(245);
    expect(fused.polylineOutside[2]).toBeLessThanOrEqual(10);
    // Inside it, the slab above the line (clipped render at the line's height) dims its green; the slab below
    // the line adds nothing over it.
    const alpha = 1 - green(frontOfInside.polylineInside) / green(background.polylineInside);
    console.log(
      `${configuration.name}: polyline inside ${fused.polylineInside}, volume above it ${frontOfInside.polylineInside}, ` +
        `background ${background.polylineInside}, outside ${fused.polylineOutside}, unfused ${unfused.polylineInside}`,
    );
    expect(Math.abs(green(fused.polylineInside) - 255 * (1 - alpha))).toBeLessThanOrEqual(8);
    // Unfused, the line (an opaque primitive drawn after Cesium's voxel pass) covers the volume: green 255.
    if (configuration.frustums === 1) expect(green(unfused.polylineInside)).toBeGreaterThanOrEqual(245);
    // A particle under the line is hidden by it (yellow, no blue); one above it shows (white).
    expect(fused.behindPolyline[2]).toBeLessThanOrEqual(10);
    expect(Math.min(...fused.overPolyline)).toBeGreaterThanOrEqual(250);
  });
});
