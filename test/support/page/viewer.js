// Browser side: the Viewer every test and benchmark page builds, and what pages do with it. It is the examples'
// offline Viewer (examples/shared/offline-viewer.js: no network, no ion) driven by hand (no render loop, no
// animation or timeline widget), in the page's #viewer sized to the case; `readableOptions()` adds what a page
// that reads its pixels back needs. Also: the viewer with nothing but what a test adds (`bareViewer`), one whose
// picture does not follow the clock (`steadyViewer`), the canvas read back, and waiting for the volume's first
// textures.
/* global Cesium, CesiumTyphoon */
import { createOfflineViewer, setView } from "/examples/shared/offline-viewer.js";

/**
 * A hand-driven offline Viewer filling a width × height #viewer; `overrides` are more Viewer options.
 * @param {number} width @param {number} height @param {Record<string, unknown>} [overrides]
 */
export function testViewer(width, height, overrides = {}) {
  const container = document.getElementById("viewer");
  container.style.width = `${width}px`;
  container.style.height = `${height}px`;
  return createOfflineViewer(container, {
    useDefaultRenderLoop: false,
    animation: false,
    timeline: false,
    ...overrides,
  });
}

/**
 * Viewer options for a canvas read back as drawn: `msaaSamples` (default 1, none) and the drawing buffer kept after
 * it is shown. A fresh object each call (Cesium writes its defaults into the WebGL options it is given).
 * @param {number} [msaaSamples]
 */
export function readableOptions(msaaSamples = 1) {
  return { msaaSamples, contextOptions: { webgl: { preserveDrawingBuffer: true } } };
}

const SCENE_MODES = { "3D": "SCENE3D", "2D": "SCENE2D", columbus: "COLUMBUS_VIEW" };

/**
 * The Viewer options of a case's `sceneMode` ("3D", the default, "2D" or "columbus") and `mapProjection`
 * ("geographic", Cesium's default, or "web-mercator").
 * @param {{ sceneMode?: string, mapProjection?: string }} spec
 */
export function sceneModeOptions(spec) {
  const mode = SCENE_MODES[spec.sceneMode ?? "3D"];
  if (mode === undefined) throw new Error(`sceneMode must be one of ${Object.keys(SCENE_MODES)}`);
  const projection = spec.mapProjection ?? "geographic";
  if (projection !== "geographic" && projection !== "web-mercator") {
    throw new Error('mapProjection must be "geographic" or "web-mercator"');
  }
  return {
    sceneMode: Cesium.SceneMode[mode],
    mapProjection:
      projection === "web-mercator" ? new Cesium.WebMercatorProjection() : new Cesium.GeographicProjection(),
  };
}

/** Resolves after `ms` milliseconds: lets tile requests, workers and image decodes go on between frames. */
export function wait(ms) {
  return new Promise((resolve) => setTimeout(resolve, ms));
}

/**
 * A readable viewer that draws only what a test or benchmark adds (no globe, sky, sun, moon, fog or FXAA, a black
 * background). Used where pixels are measured against a reference: the volume's CPU-reference test, the scene-mode
 * tests and the benchmarks. `overrides` are more Viewer options (a scene mode, a map projection).
 * @param {number} width @param {number} height @param {Record<string, unknown>} [overrides]
 */
export function bareViewer(width, height, overrides = {}) {
  const viewer = testViewer(width, height, { ...readableOptions(), ...overrides });
  const scene = viewer.scene;
  scene.globe.show = false;
  scene.skyBox.show = false;
  scene.skyAtmosphere.show = false;
  scene.sun.show = false;
  scene.moon.show = false;
  scene.fog.enabled = false;
  scene.backgroundColor = Cesium.Color.BLACK;
  scene.postProcessStages.fxaa.enabled = false;
  return viewer;
}

/**
 * A readable viewer looking from `camera` whose picture does not change with the clock (no sun-dependent shading,
 * no sky or stars turning with it), so that images taken at different clock times compare; it records unhandled
 * rejections and Cesium's render errors in `trouble`.
 * @param {number} width @param {number} height
 * @param {{ longitude: number, latitude: number, height: number, heading?: number, pitch?: number }} camera
 */
export function steadyViewer(width, height, camera) {
  const viewer = testViewer(width, height, readableOptions());
  const trouble = { unhandledRejections: [], renderErrors: [] };
  window.addEventListener("unhandledrejection", (event) => trouble.unhandledRejections.push(String(event.reason)));
  viewer.scene.renderError.addEventListener((_scene, error) =>
    trouble.renderErrors.push(String(error?.stack ?? error)),
  );
  viewer.clock.shouldAnimate = false;
  viewer.scene.globe.showGroundAtmosphere = false;
  viewer.scene.globe.dynamicAtmosphereLighting = false;
  viewer.scene.skyAtmosphere.show = false;
  viewer.scene.skyBox.show = false;
  viewer.scene.sun.show = false;
  viewer.scene.moon.show = false;
  setView(viewer, camera);
  return { viewer, trouble };
}

/** The drawing buffer as RGBA rows from the top (gl.readPixels). */
export function readCanvas(viewer) {
  const gl = viewer.scene.context._gl;
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const bottomUp = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
  const image = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    image.set(bottomUp.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  }
  return image;
}

/** The canvas as the page shows it, RGBA rows from the top (drawn into a 2D canvas and read there). */
export function canvasPixels(viewer) {
  const canvas = viewer.scene.canvas;
  const read = document.createElement("canvas");
  read.width = canvas.width;
  read.height = canvas.height;
  const context = read.getContext("2d", { willReadFrequently: true });
  context.drawImage(canvas, 0, 0);
  return context.getImageData(0, 0, read.width, read.height).data;
}

/**
 * Renders with `renderFrame` until the globe has no tile left to load for three frames in a row, so that the
 * picture is the one it keeps (imagery refines over frames, the slower the machine the more), pausing between
 * frames for tile requests, workers and image decodes. Returns the frames rendered; throws after `maxFrames`.
 * @param {any} viewer @param {() => void} [renderFrame] @param {number} [maxFrames]
 */
export async function renderUntilGlobeLoaded(viewer, renderFrame = () => viewer.render(), maxFrames = 200) {
  let settled = 0;
  for (let frame = 0; frame < maxFrames; frame++) {
    renderFrame();
    settled = viewer.scene.globe.tilesLoaded ? settled + 1 : 0;
    if (settled >= 3) return frame + 1;
    await wait(30);
  }
  throw new Error(`globe tiles still loading after ${maxFrames} frames`);
}

/**
 * Renders with `renderFrame` until `field.tilesLoaded` (the view's level, both bracketing steps, every tile in view
 * on the GPU), pausing between frames for tile requests and decodes; throws after `maxFrames`.
 */
export async function renderUntilFieldLoaded(viewer, field, renderFrame = () => viewer.render(), maxFrames = 300) {
  for (let frame = 0; frame < maxFrames; frame++) {
    renderFrame();
    if (field.tilesLoaded) return frame + 1;
    await wait(20);
  }
  throw new Error(`the field's tiles still loading after ${maxFrames} frames`);
}

/**
 * Renders until the field holds steady: its tiles loaded and its resident GPU and CPU bytes unchanged for longer than
 * an atlas waits before it shrinks (a shrink gathers every brick again, and a parent may draw meanwhile), so that
 * the page tables a test copies are those of the frames it then renders. Throws after `maxFrames`.
 */
export async function renderUntilFieldSteady(viewer, field, renderFrame = () => viewer.render(), maxFrames = 600) {
  let last = -1;
  for (let steady = 0, frame = 0; frame < maxFrames; frame++) {
    renderFrame();
    const bytes = field.residentBytes.gpu + field.residentBytes.cpu;
    steady = bytes === last && field.tilesLoaded ? steady + 1 : 0;
    if (steady > CesiumTyphoon.BRICK_ATLAS_SHRINK_FRAMES) return frame + 1;
    last = bytes;
    await wait(20);
  }
  throw new Error(`the field still changing after ${maxFrames} frames`);
}

/** Renders until the field hands out textures for the clock's time (tiles stream in over frames). */
export async function waitForVolume(viewer, field, variable) {
  for (let frame = 0; frame < 300; frame++) {
    viewer.render();
    const textures = field.getVolumeTextures(viewer.scene.frameState, variable, viewer.clock.currentTime);
    if (textures !== undefined) return textures;
    await wait(20);
  }
  throw new Error("the volume's textures did not arrive within 300 frames");
}
