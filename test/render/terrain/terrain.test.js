// Terrain occludes the volume and the particles (issues 4 and 5): an offline CustomHeightmapTerrainProvider raises a
// flat-topped ridge, 40 km high (exaggerated so that a few pixels of it hide the storm), across the western half of
// the sample domain's southern edge, between a low camera south of the domain and the storm. Each target is rendered
// four times — flat or ridge terrain, target shown or hidden — and the pixels are probed: where the ridge stands and
// the target shows over flat terrain, the ridge render must equal the ridge render without the target.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { PNG } from "pngjs";
import { REPO_ROOT } from "../../support/server.js";
import { openSession } from "../../support/render-session.js";
import { makeSampleTiles } from "../../support/tiles.js";

const DUMP = path.join(REPO_ROOT, ".tmp/render-terrain");
// Volume: across the domain's southern edge (the volume in front of it, 10–10.2° N, is transparent). Particles: just
// south of the domain, so that no particle can stand between the ridge and the camera.
const VOLUME_RIDGE = { west: 100, south: 10.2, east: 114, north: 11, heightM: 40000 };
const PARTICLE_RIDGE = { west: 100, south: 9.2, east: 114, north: 10, heightM: 40000 };
const CAMERA = { longitude: 114, latitude: 6, height: 30000, heading: 0, pitch: -4, roll: 0 };
const BASE = {
  width: 160,
  height: 120,
  time: "2017-08-23T03:00:00Z",
  camera: CAMERA,
  setup: "/test/render/terrain/setup.js",
};

/** @type {Awaited<ReturnType<typeof openSession>>} */
let session;
/** @type {string} */
let manifest;
beforeAll(async () => {
  manifest = await makeSampleTiles("fine", { resolution: "0.5" });
  mkdirSync(DUMP, { recursive: true });
  session = await openSession();
});
afterAll(async () => {
  await session?.close();
});

/** Largest difference of one channel (RGB) between two images at pixel i. */
function channelDiff(a, b, i) {
  const o = i * 4;
  return Math.max(
    Math.abs(a.data[o] - b.data[o]),
    Math.abs(a.data[o + 1] - b.data[o + 1]),
    Math.abs(a.data[o + 2] - b.data[o + 2]),
  );
}

async function renderFour(name, frames, ridge, targetOptions, extra = {}) {
  const out = {};
  for (const terrain of ["flat", "ridge"]) {
    for (const show of [true, false]) {
      const key = `${terrain}-${show ? "shown" : "hidden"}`;
      const spec = {
        ...BASE,
        frames,
        options: { ...targetOptions(show), ...extra, ridge: terrain === "ridge" ? ridge : undefined },
      };
      const rendered = await session.render(spec);
      expect(rendered.problems).toEqual([]);
      writeFileSync(path.join(DUMP, `${name}-${key}.png`), PNG.sync.write(rendered.image));
      out[key] = rendered.image;
    }
  }
  return out;
}

/** Pixels where the ridge changes the empty scene (it stands there) and the target changes the flat scene. */
function probe(images) {
  const { width, height } = images["flat-hidden"];
  const ridge = [];
  const target = [];
  const both = [];
  for (let i = 0; i < width * height; i++) {
    const isRidge = channelDiff(images["ridge-hidden"], images["flat-hidden"], i) > 24;
    const isTarget = channelDiff(images["flat-shown"], images["flat-hidden"], i) > 24;
    if (isRidge) ridge.push(i);
    if (isTarget) target.push(i);
    if (isRidge && isTarget) both.push(i);
  }
  const changedBehindRidge = both.filter((i) => channelDiff(images["ridge-shown"], images["ridge-hidden"], i) > 8);
  const maxBehindRidge = Math.max(0, ...both.map((i) => channelDiff(images["ridge-shown"], images["ridge-hidden"], i)));
  const minOverFlat = Math.min(...both.map((i) => channelDiff(images["flat-shown"], images["flat-hidden"], i)));
  return {
    ridge: ridge.length,
    target: target.length,
    both: both.length,
    changedBehindRidge,
    maxBehindRidge,
    minOverFlat,
  };
}

function expectOccluded(result) {
  // The ridge covers a good part of what the target changes over flat terrain (by more than 24 of 255)...
  expect(result.both).toBeGreaterThan(100);
  // ...and with the ridge those pixels are terrain, the same as without the target.
  expect(result.changedBehindRidge).toEqual([]);
  expect(result.maxBehindRidge).toBeLessThanOrEqual(8);
}

test("the ridge hides the volume behind it (the ray stops at the globe depth)", async () => {
  const images = await renderFour("volume", 1, VOLUME_RIDGE, (show) => ({
    target: "volume",
    manifest,
    volume: { valueRange: [0, 40], show },
  }));
  const result = probe(images);
  console.log("volume", JSON.stringify({ ...result, changedBehindRidge: result.changedBehindRidge.length }));
  expectOccluded(result);
});

// With Cesium's default depthTestAgainstTerrain = false the scene clears the globe's depth before the OPAQUE pass;
// the particles also test against the globe depth texture, which keeps it, so the ridge hides them all the same.
async function renderParticleRidge(extra) {
  return renderFour(
    "particles",
    20,
    PARTICLE_RIDGE,
    (show) => ({
      target: "particles",
      manifestUrl: manifest,
      particles: {
        particleCount: 600,
        seed: 42,
        levels: [0, 2],
        trailLength: 8,
        trailIntervalS: 1000,
        widthPx: 1.5,
        speedFactor: 30000,
        show,
      },
    }),
    extra,
  );
}

test("the ridge hides the particles behind it with Cesium's default depthTestAgainstTerrain = false", async () => {
  const result = probe(await renderParticleRidge({}));
  console.log(
    "particles (default)",
    JSON.stringify({ ...result, changedBehindRidge: result.changedBehindRidge.length }),
  );
  expectOccluded(result);
});

test("and with depthTestAgainstTerrain = true", async () => {
  const result = probe(await renderParticleRidge({ depthTestAgainstTerrain: true }));
  console.log("particles", JSON.stringify({ ...result, changedBehindRidge: result.changedBehindRidge.length }));
  expectOccluded(result);
});
