// Browser side of the stability pictures: the volume alone on black from one view, rendered with each of a list of
// option sets (a method where it fails next to one where it holds), returned as RGBA rows from the top.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, readCanvas } from "/test/render/harness/bare-scene.js";
import { waitForVolume } from "/test/render/volume/setup.js";

/**
 * @param {{ manifest: string, width: number, height: number, time: string, camera: object, base: object,
 *   configs: object[] }} spec
 */
export async function renderVolumeStrip(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  const volume = viewer.scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...spec.base }));
  await waitForVolume(viewer, field, volume.variable);
  const images = [];
  for (const config of spec.configs) {
    Object.assign(volume, config);
    viewer.render();
    images.push(Array.from(readCanvas(viewer)));
  }
  const glError = viewer.scene.context._gl.getError();
  viewer.destroy();
  field.destroy();
  return { images, glError };
}
