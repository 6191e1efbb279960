// Browser side of the render harness: builds the scene a case describes,
// renders it deterministically and hands back the canvas as a PNG data URL.
// Rendering is driven by hand (useDefaultRenderLoop: false) so every run
// draws the same frames with the same camera, clock and seed.
/* global Cesium */
import { setView } from "/examples/shared/offline-viewer.js";
import {
  readableOptions,
  renderUntilFieldLoaded,
  renderUntilGlobeLoaded,
  sceneModeOptions,
  testViewer,
} from "/test/support/page/viewer.js";

/** @type {string[]} */
const webglErrors = [];

function checkWebGLErrors(viewer) {
  const gl = viewer.scene.context._gl;
  for (let error = gl.getError(); error !== gl.NO_ERROR; error = gl.getError()) {
    webglErrors.push(`WebGL error 0x${error.toString(16)}`);
  }
}

function renderFrame(viewer) {
  viewer.resize();
  viewer.render();
  checkWebGLErrors(viewer);
}

/** What each backdrop object's `show` was before the case's frames hid it (restored for the last frame). */
const backdropShown = new Map();

/**
 * The frames before a case's last only advance its layers (the particles step, trails fill): the globe, sky box, sky
 * atmosphere, sun and moon, which keep nothing from frame to frame once the globe has loaded, are hidden in them and
 * shown as they were for the last frame, the one compared. Half of a 30-frame particle case's time was drawing them.
 * @param {any} viewer
 * @param {boolean} shown
 */
function showBackdrop(viewer, shown) {
  const scene = viewer.scene;
  for (const part of [scene.globe, scene.skyBox, scene.skyAtmosphere, scene.sun, scene.moon]) {
    if (part === undefined || part === null) continue;
    if (!backdropShown.has(part)) backdropShown.set(part, part.show);
    part.show = shown && backdropShown.get(part);
  }
}

/**
 * Renders until the globe has loaded with the layers the setup added hidden: those frames only wait for imagery
 * (the fake wall clocks do not advance in them), and drawing a volume and particles in each was most of a case's
 * time. Then a setup that returns its `field` is rendered until the field has what the view wants. Returns the
 * frames rendered for the globe.
 */
async function renderGlobeAlone(viewer) {
  const primitives = viewer.scene.primitives;
  const shown = [];
  for (let index = 0; index < primitives.length; index++) {
    const primitive = primitives.get(index);
    if (primitive.show === true) shown.push(primitive);
  }
  for (const primitive of shown) primitive.show = false;
  try {
    return await renderUntilGlobeLoaded(viewer, () => renderFrame(viewer), 200);
  } finally {
    for (const primitive of shown) primitive.show = true;
  }
}

/**
 * @param {{
 *   width: number, height: number,
 *   camera: { longitude: number, latitude: number, height: number, heading?: number, pitch?: number, roll?: number },
 *   time: string, frames?: number, msaaSamples?: number, logarithmicDepthBuffer?: boolean,
 *   sceneMode?: "3D" | "2D" | "columbus", mapProjection?: "geographic" | "web-mercator",
 *   setup?: string, options?: Record<string, unknown>
 * }} spec
 */
async function runScene(spec) {
  const viewer = testViewer(spec.width, spec.height, {
    ...readableOptions(spec.msaaSamples ?? 1),
    ...sceneModeOptions(spec),
  });
  window.viewer = viewer;
  viewer.scene.renderError.addEventListener((_scene, error) => {
    webglErrors.push(`render error: ${error?.stack ?? error}`);
  });
  if (spec.logarithmicDepthBuffer !== undefined) {
    viewer.scene.logarithmicDepthBuffer = spec.logarithmicDepthBuffer;
  }
  viewer.clock.shouldAnimate = false;
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);

  let context = {};
  if (spec.setup) {
    const module = await import(spec.setup);
    context = (await module.setup(viewer, window.CesiumTyphoon, spec.options ?? {})) ?? {};
  }

  const loadFrames = await renderGlobeAlone(viewer);
  if (context.field) await renderUntilFieldLoaded(viewer, context.field, () => renderFrame(viewer));
  const frames = spec.frames ?? 1;
  for (let frame = 0; frame < frames; frame++) {
    if (context.beforeFrame) await context.beforeFrame(frame);
    showBackdrop(viewer, frame === frames - 1);
    renderFrame(viewer);
  }
  const canvas = viewer.scene.canvas;
  return {
    png: canvas.toDataURL("image/png"),
    width: canvas.width,
    height: canvas.height,
    loadFrames,
    // What the setup reports of its primitives after the last frame (a setup's `report()`), for tests to assert on.
    report: context.report?.(),
    webglErrors: [...webglErrors],
  };
}

// Cesium's minified errors reach puppeteer as a bare class name; rethrow with the message and stack.
window.runScene = async (spec) => {
  try {
    return await runScene(spec);
  } catch (error) {
    throw new Error(`${error?.name}: ${error?.message}\n${error?.stack ?? ""}`);
  }
};
window.sceneRunnerReady = true;
