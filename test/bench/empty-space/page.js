// Browser side of the empty-space skipping benchmark: one view of the sample typhoon, the volume alone on black,
// with each transfer function, skipping off and on. For each: the median frame cost over the empty scene (blocks of
// frames of the two settings interleaved), the RMSE between the two images, and the samples a frame takes, counted by
// the CPU twin of the shader on every pixel with and without skipping (the GPU keeps no count).
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, readCanvas, waitForVolume } from "/test/support/page/viewer.js";
import {
  emptySpaceOf,
  forEveryPixelRay,
  layoutOf,
  marchSettingsOf,
  volumeValuesOf,
} from "/test/support/page/cpu-twin.js";
import { createFrameTimer, median, overEmpty, rendererName } from "/test/bench/shared/frame-timer.js";
import { rmse } from "/test/bench/shared/image-metrics.js";

/**
 * @param {{ manifest: string, width: number, height: number, time: string, camera: object, base: object,
 *   transferFunctions: { name: string, opacityStops: object[] }[], rounds: number, repeats: number }} spec
 */
export async function runEmptySpace(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const gl = viewer.scene.context._gl;
  const timer = createFrameTimer(gl);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  const volume = viewer.scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...spec.base }));
  const textures = await waitForVolume(viewer, field, volume.variable);
  const values = await volumeValuesOf(field, volume.variable, textures);
  const source = CesiumTyphoon.volumeSource(values);
  const layout = layoutOf(viewer, field, volume, textures);
  const render = () => viewer.render();
  const image = () => {
    render();
    return readCanvas(viewer);
  };
  volume.show = false;
  render();
  const empty = await timer.median(render, spec.repeats);
  volume.show = true;

  /** Samples of a frame on every pixel, from the CPU twin, with or without skipping. */
  const samplesPerFrame = (skip) => {
    const settings = marchSettingsOf(volume, { emptySpace: skip ? emptySpaceOf(field, values, volume) : undefined });
    const pixel = new Float64Array(4);
    let samples = 0;
    forEveryPixelRay(viewer.camera, spec.width, spec.height, 1, (_x, _y, ray) => {
      samples += CesiumTyphoon.marchRay(ray, layout, source, settings, pixel);
    });
    return samples;
  };

  const rows = [];
  for (const tf of spec.transferFunctions) {
    volume.opacityStops = tf.opacityStops;
    volume.emptySpaceSkipping = false;
    const full = image();
    volume.emptySpaceSkipping = true;
    const skipped = image();
    const costs = { off: [], on: [] };
    for (let round = 0; round < spec.rounds; round++) {
      for (const setting of round % 2 === 0 ? ["off", "on"] : ["on", "off"]) {
        volume.emptySpaceSkipping = setting === "on";
        render();
        costs[setting].push(overEmpty(await timer.median(render, spec.repeats), empty));
      }
    }
    const samplesOff = samplesPerFrame(false);
    const samplesOn = samplesPerFrame(true);
    rows.push({
      transferFunction: tf.name,
      costOffMs: median(costs.off.map((c) => c.gpuMs ?? c.wallMs)),
      costOnMs: median(costs.on.map((c) => c.gpuMs ?? c.wallMs)),
      samplesOff,
      samplesOn,
      rmse: rmse(skipped, full),
      coveredPixels: full.reduce((n, v, i) => n + (i % 4 === 3 && v > 0 ? 1 : 0), 0),
    });
  }
  const glError = gl.getError();
  viewer.destroy();
  field.destroy();
  return { renderer: rendererName(gl), timer: timer.source, glError, rows };
}
