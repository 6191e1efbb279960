// Browser side: a viewer that draws only what a test or benchmark adds (no globe, sky, sun, moon, fog or FXAA, a
// black background), and the canvas read back as RGBA rows from the top. Used where pixels are measured against
// a reference: the volume's CPU-reference test and the benchmarks.
/* global Cesium */
import { createOfflineViewer } from "/examples/shared/offline-viewer.js";

/** @param {number} width @param {number} height */
export function bareViewer(width, height) {
  const container = document.getElementById("viewer");
  container.style.width = `${width}px`;
  container.style.height = `${height}px`;
  const viewer = createOfflineViewer(container, {
    useDefaultRenderLoop: false,
    animation: false,
    timeline: false,
    msaaSamples: 1,
    contextOptions: { webgl: { preserveDrawingBuffer: true } },
  });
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

/** The canvas as RGBA rows from the top. */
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
