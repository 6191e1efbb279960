// Browser side of the volume benchmark: one view of the sample typhoon, the volume alone on black, rendered with
// each configuration (interpolation × step × hybrid spacing × jitter × edges). For each: the median frame time
// (GPU timer and wall) minus the empty scene's, and the error against a reference image (manual trilinear in
// float32 with a step 16 times smaller than the default), RMSE and SSIM over the image and inside an eyewall mask
// (the rays that meet wind of 30 m/s or more).
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, readCanvas } from "/test/render/harness/bare-scene.js";
import { waitForVolume } from "/test/render/volume/setup.js";
import { createFrameTimer, median, rendererName } from "/test/bench/frame-timer.js";
import { maskOf, rmse, ssim } from "/test/bench/image-metrics.js";

const REFERENCE = { interpolation: "trilinear-manual", stepVoxels: 0.5 / 16, maximumSamples: 4096, jitter: false };

/**
 * @param {{ manifest: string, width: number, height: number, time: string, camera: object, base: object,
 *   configs: object[], repeats: number, eyewallMps: number }} spec
 */
export async function runVolumeView(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const gl = viewer.scene.context._gl;
  const timer = createFrameTimer(gl);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  const volume = viewer.scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...spec.base }));
  await waitForVolume(viewer, field, volume.variable);
  const render = () => viewer.render();
  const timed = async () => {
    render();
    const runs = [];
    for (let i = 0; i < spec.repeats; i++) runs.push(await timer.time(render));
    return { wallMs: median(runs.map((r) => r.wallMs)), gpuMs: median(runs.map((r) => r.gpuMs)) };
  };
  const apply = (options) => {
    for (const [key, value] of Object.entries(options)) volume[key] = value;
  };

  volume.show = false;
  const empty = await timed();
  volume.show = true;
  const image = () => {
    render();
    return readCanvas(viewer);
  };
  apply({ ...REFERENCE, edges: { enabled: false } });
  const reference = image();
  apply({ edges: { enabled: true } });
  const referenceEdges = image();
  // The eyewall: an opaque step at eyewallMps of the same field, traced with the reference step.
  const stops = volume.opacityStops;
  const [v0, v1] = volume.valueRange;
  const at = (spec.eyewallMps - v0) / (v1 - v0);
  apply({
    edges: { enabled: false },
    opacityStops: [
      { position: 0, opacity: 0 },
      { position: at - 0.001, opacity: 0 },
      { position: at, opacity: 1 },
      { position: 1, opacity: 1 },
    ],
  });
  const mask = maskOf(image(), 0);
  apply({ opacityStops: stops });
  let covered = 0;
  for (const m of maskOf(reference, 2)) covered += m;
  let eyewall = 0;
  for (const m of mask) eyewall += m;

  const results = [];
  for (const config of spec.configs) {
    apply({ ...config, edges: { enabled: config.edges } });
    const cost = await timed();
    const picture = image();
    const truth = config.edges ? referenceEdges : reference;
    results.push({
      config,
      wallMs: cost.wallMs - empty.wallMs,
      gpuMs: cost.gpuMs === null || empty.gpuMs === null ? null : cost.gpuMs - empty.gpuMs,
      frameWallMs: cost.wallMs,
      rmse: rmse(picture, truth),
      ssim: ssim(picture, truth, spec.width, spec.height),
      eyewallRmse: rmse(picture, truth, mask),
      eyewallSsim: ssim(picture, truth, spec.width, spec.height, mask),
    });
  }
  const glError = gl.getError();
  viewer.destroy();
  field.destroy();
  return {
    timer: timer.source,
    renderer: rendererName(gl),
    empty,
    coveredRatio: covered / (spec.width * spec.height),
    eyewallRatio: eyewall / (spec.width * spec.height),
    results,
    glError,
  };
}
