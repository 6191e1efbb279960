// TyphoonField in a real browser: fetches a tile set written by typhoon-tiles,
// decodes it with the bundled PNG decoder, uploads the bracketing time steps as
// WebGL2 3D textures, and the texels read back from the GPU equal the tile
// values (within the tile quantization plus half-float rounding); tilesLoaded says when the view has what it wants.
/* global Cesium, CesiumTyphoon */
import { mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { readManifest, readTile } from "../../../data-tools/index.js";
import { openHarnessPage } from "../../support/harness.js";
import { launchBrowser } from "../../support/browser.js";
import { REPO_ROOT, startTestServer } from "../../support/server.js";
import { synthSampleTiles } from "../../support/tiles.js";

const WORK = path.join(REPO_ROOT, ".tmp/render-field");
const TILES = path.join(WORK, "tiles");

/** @type {Awaited<ReturnType<typeof startTestServer>>} */
let server;
/** @type {Awaited<ReturnType<typeof launchBrowser>>} */
let chromium;
beforeAll(async () => {
  rmSync(WORK, { recursive: true, force: true });
  mkdirSync(WORK, { recursive: true });
  await synthSampleTiles({ nc: path.join(WORK, "hato-small.nc"), tiles: TILES, levels: "1000,925,850,700,500,200" });
  server = await startTestServer();
  chromium = await launchBrowser();
});
afterAll(async () => {
  await chromium?.close();
  await server?.close();
  rmSync(WORK, { recursive: true, force: true });
});

test("the bracketing time steps reach the GPU as bricks holding the tile values, and destroy() frees them", async () => {
  const manifest = await readManifest(TILES);
  const finest = manifest.tiles.levels.length - 1;
  const { values, width, height, depth } = await readTile(TILES, "speed", 2, { level: finest, x: 0, y: 0 });
  const { page, problems } = await openHarnessPage(chromium.browser, server.url, { width: 320, height: 240 });
  const result = await page.evaluate(
    async (manifestUrl, size) => {
      const { setView } = await import("/examples/shared/offline-viewer.js");
      const { testViewer, wait } = await import("/test/support/page/viewer.js");
      const viewer = testViewer(320, 240);
      viewer.clock.currentTime = Cesium.JulianDate.fromIso8601("2017-08-23T04:00:00Z");
      setView(viewer, { longitude: 117, latitude: 20, height: 6e6 });
      // Every tile goes to the Web Workers here (decodeWorkerMinimumBytes: 0), to test that path.
      const field = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl, { decodeWorkerMinimumBytes: 0 });
      const fieldErrors = [];
      field.errorEvent.addEventListener((error) => fieldErrors.push(error.message));
      let textures;
      // A stand-in primitive: the field is driven from update(frameState), as the primitives drive it.
      viewer.scene.primitives.add({
        update(frameState) {
          if (frameState.passes.render) textures = field.getVolumeTextures(frameState, "speed", frameState.time);
        },
        isDestroyed: () => false,
        destroy() {},
      });
      const loadedBeforeAnyFrame = field.tilesLoaded;
      for (let frame = 0; frame < 200 && !field.tilesLoaded; frame++) {
        viewer.render();
        await wait(20);
      }
      if (!textures) return { error: `no textures after 200 frames; field errors: ${fieldErrors.join("; ")}` };
      // A time whose earlier step was never requested (01:00, between 00:00 and 03:00): loading again, then loaded.
      const loadedTime = viewer.clock.currentTime;
      viewer.clock.currentTime = Cesium.JulianDate.fromIso8601("2017-08-23T01:00:00Z");
      viewer.render();
      const loadedAfterJump = field.tilesLoaded;
      let framesToReload = 1;
      for (; framesToReload < 200 && !field.tilesLoaded; framesToReload++) {
        viewer.render();
        await wait(20);
      }
      const reloaded = { before: loadedBeforeAnyFrame, afterJump: loadedAfterJump, frames: framesToReload };
      reloaded.timeIndex0 = textures.timeIndex0;
      viewer.clock.currentTime = loadedTime;
      viewer.render();
      reloaded.back = field.tilesLoaded;
      const gl = viewer.scene.context._gl;
      // Read the later step (06:00, time index 2) back: every slice of its brick atlas and its page table through a
      // framebuffer, then each level texel from the brick the page table points at.
      const atlas = textures.atlas1;
      const [nx, ny, nz] = textures.size;
      const framebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      const pageTable = textures.pageTable1;
      const pages = new Float32Array(pageTable.width * pageTable.height * 4);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, pageTable._texture, 0);
      gl.readPixels(0, 0, pageTable.width, pageTable.height, gl.RGBA, gl.FLOAT, pages);
      const slices = [];
      for (let k = 0; k < atlas.depth; k++) {
        const rgba = new Float32Array(atlas.width * atlas.height * 4);
        gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, atlas._texture, 0, k);
        gl.readPixels(0, 0, atlas.width, atlas.height, gl.RGBA, gl.FLOAT, rgba);
        slices.push(rgba);
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.deleteFramebuffer(framebuffer);
      const columns = CesiumTyphoon.BRICK_COLUMNS;
      const texels = [];
      let missingBricks = 0;
      for (let k = 0; k < nz; k++) {
        for (let j = 0; j < ny; j++) {
          for (let i = 0; i < nx; i++) {
            const page = 4 * (Math.floor(i / columns) + pageTable.width * Math.floor(j / columns));
            if (pages[page + 2] !== 1) missingBricks++;
            texels.push(slices[k][4 * (i + pages[page] + atlas.width * (j + pages[page + 1]))]);
          }
        }
      }
      const webglTexture = atlas._texture;
      const summary = {
        weight: textures.weight,
        timeIndex0: textures.timeIndex0,
        timeIndex1: textures.timeIndex1,
        level: textures.level,
        size: [nx, ny, nz],
        missingBricks,
        expectedSize: size,
        texels,
        glError: gl.getError(),
        sample: field.sample("speed", 117, 20, 1500, viewer.clock.currentTime),
        decodeWorkerCount: field.decodeWorkerCount,
        reloaded,
      };
      // The same tiles decoded on the main thread give the same values.
      const mainThread = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl, { decodeWorkers: 0 });
      await mainThread.prepareSample("speed", viewer.clock.currentTime);
      summary.mainThreadWorkerCount = mainThread.decodeWorkerCount;
      summary.mainThreadSample = mainThread.sample("speed", 117, 20, 1500, viewer.clock.currentTime);
      mainThread.destroy();
      viewer.scene.primitives.removeAll();
      field.destroy();
      summary.freed = !gl.isTexture(webglTexture);
      summary.isDestroyed = field.isDestroyed();
      viewer.destroy();
      return summary;
    },
    `${server.url}/.tmp/render-field/tiles/manifest.json`,
    [width, height, depth],
  );
  expect(result.error).toBeUndefined();
  expect(problems).toEqual([]);
  expect(result.glError).toBe(0);
  // 04:00 between the 03:00 and 06:00 steps: a third of the way.
  expect([result.timeIndex0, result.timeIndex1]).toEqual([1, 2]);
  expect(result.weight).toBeCloseTo(1 / 3, 6);
  expect(result.level).toBe(finest);
  // tilesLoaded: false before any frame and right after a jump to a step not yet loaded, true once it is shown
  // (the textures then hold the new bracket), and true at once back at a time whose steps are still resident.
  expect(result.reloaded.before).toBe(false);
  expect(result.reloaded.afterJump).toBe(false);
  expect(result.reloaded.frames).toBeLessThan(200);
  expect(result.reloaded.timeIndex0).toBe(0);
  expect(result.reloaded.back).toBe(true);
  expect(result.size).toEqual(result.expectedSize);
  expect(result.missingBricks).toBe(0);
  // R16F keeps 11 significant bits: allow the tile error plus half-float rounding.
  const tileError = manifest.variables.speed.maxError;
  let worst = 0;
  let compared = 0;
  for (let i = 0; i < values.length; i++) {
    if (Number.isNaN(values[i])) {
      expect(Number.isNaN(result.texels[i])).toBe(true);
      continue;
    }
    const allowed = tileError + Math.abs(values[i]) * 2 ** -11;
    worst = Math.max(worst, Math.abs(result.texels[i] - values[i]) / allowed);
    compared++;
  }
  expect(compared).toBeGreaterThan(1000);
  expect(worst).toBeLessThanOrEqual(1);
  expect(typeof result.sample).toBe("number");
  // Tiles were decoded by Web Workers, and identically to the main-thread decoder.
  expect(result.decodeWorkerCount).toBeGreaterThan(0);
  expect(result.mainThreadWorkerCount).toBe(0);
  expect(result.mainThreadSample).toBe(result.sample);
  expect(result.freed).toBe(true);
  expect(result.isDestroyed).toBe(true);
});
