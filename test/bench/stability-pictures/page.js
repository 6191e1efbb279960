// Browser side of the stability pictures: the volume alone on black from one view, rendered with each of a list of
// option sets (a method where it fails next to one where it holds), returned as RGBA rows from the top.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, readCanvas, waitForVolume } from "/test/support/page/viewer.js";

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

/**
 * Paths of one particle in the analytic solid-body rotation (test/support/flows.js), stepped by each
 * integrator with the CPU twin of the update shader: [longitude, latitude] after every step.
 * @param {{ integrators: string[], start: number[], dtS: number, steps: number }} spec
 */
export async function traceRotation(spec) {
  const { FLOWS } = await import("/test/support/flows.js");
  const flow = FLOWS.rotation;
  const sampler = (lon, lat, h, t, out) => {
    flow.wind(lon, lat, h, t, out);
    return true;
  };
  const domain = { west: 0, south: -80, east: 359, north: 80, minimumHeightM: -1e6, maximumHeightM: 1e6 };
  const scratch = CesiumTyphoon.createIntegratorScratch();
  const paths = {};
  for (const integrator of spec.integrators) {
    const p = new Float64Array([spec.start[0], spec.start[1], 1000]);
    const path = [[p[0], p[1]]];
    for (let k = 0; k < spec.steps; k++) {
      if (!CesiumTyphoon.stepParticle(integrator, p, k * spec.dtS, spec.dtS, sampler, domain, false, scratch)) break;
      path.push([p[0], p[1]]);
    }
    paths[integrator] = path;
  }
  return { paths, center: flow.center };
}
