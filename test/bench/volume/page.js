// Browser side of the volume benchmark: one view of the sample typhoon, the volume alone on black, rendered with
// each configuration (interpolation × step × hybrid spacing × jitter × edges). For each: the median frame time
// (GPU timer and wall) minus the empty scene's, and the error against a reference image (manual trilinear in
// float32 with a step 16 times smaller than the default), RMSE and SSIM over the image and inside an eyewall mask
// (the rays that meet wind of 30 m/s or more), and the error of the peak wind speed along rays (the CPU twin of the
// shader on every fourth pixel of every fourth row, against the reference method's peaks).
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, readCanvas, waitForVolume } from "/test/support/page/viewer.js";
import { forEveryPixelRay, layoutOf, volumeValuesOf } from "/test/support/page/cpu-twin.js";
import { createFrameTimer, overEmpty, rendererName } from "/test/bench/shared/frame-timer.js";
import { maskOf, rmse, ssim } from "/test/bench/shared/image-metrics.js";

const REFERENCE = { interpolation: "trilinear-manual", stepVoxels: 0.5 / 16, maximumSamples: 4096, jitter: false };
// The peak study's rays: every PEAK_EVERY-th pixel of every PEAK_EVERY-th row.
const PEAK_EVERY = 4;

/** The shader's jitter offset at pixel (x, y from the top): interleaved gradient noise of gl_FragCoord. */
function jitterOffset(x, y, height) {
  const fragX = x + 0.5;
  const fragY = height - 1 - y + 0.5;
  const fract = (v) => v - Math.floor(v);
  return fract(52.9829189 * fract(fragX * 0.06711056 + fragY * 0.00583715));
}

/**
 * The peak wind speed each ray samples, whole ray (no early termination), from the CPU twin of the shader on the
 * level the GPU draws: returns config → Float64Array per study ray (NaN where the ray misses the volume).
 */
async function peakSampler(viewer, field, volume, textures, spec) {
  const source = CesiumTyphoon.volumeSource(await volumeValuesOf(field, volume.variable, textures));
  const layout = layoutOf(viewer, field, volume, textures);
  const pixel = new Float64Array(4);
  let peak = -Infinity;
  const visit = (_t, value) => {
    if (value > peak) peak = value;
    return true;
  };
  return (config) => {
    const settings = {
      interpolation: config.interpolation === "trilinear-manual" ? "trilinear" : config.interpolation,
      hybridSpacing: config.hybridSpacing ?? 3,
      stepVoxels: config.stepVoxels,
      maximumSamples: config.maximumSamples ?? volume.maximumSamples,
      earlyTerminationAlpha: 2,
      valueRange: volume.valueRange,
      table: volume.transferFunctionTable,
      opacityLengthM: volume.opacityLengthM,
      sampleOffset: 0.5,
    };
    const peaks = [];
    forEveryPixelRay(viewer.camera, spec.width, spec.height, PEAK_EVERY, (x, y, ray) => {
      settings.sampleOffset = config.jitter ? jitterOffset(x, y, spec.height) : 0.5;
      peak = -Infinity;
      const samples = CesiumTyphoon.marchRay(ray, layout, source, settings, pixel, visit);
      peaks.push(samples > 0 && peak > -Infinity ? peak : NaN);
    });
    return Float64Array.from(peaks);
  };
}

/** How far each ray's sampled peak is from the reference's: |error| median, 95th percentile and worst, m/s, over
 * the rays that meet the volume; and the mean error over the eyewall rays (reference peak ≥ eyewallMps). */
function peakErrors(peaks, reference, eyewallMps) {
  const errors = [];
  let eyewallSum = 0;
  let eyewallRays = 0;
  for (let i = 0; i < peaks.length; i++) {
    if (!Number.isFinite(reference[i]) || !Number.isFinite(peaks[i])) continue;
    const error = peaks[i] - reference[i];
    errors.push(Math.abs(error));
    if (reference[i] >= eyewallMps) {
      eyewallSum += error;
      eyewallRays++;
    }
  }
  errors.sort((a, b) => a - b);
  const at = (q) => errors[Math.min(errors.length - 1, Math.floor(q * errors.length))] ?? null;
  return {
    peakMedianMps: at(0.5),
    peak95Mps: at(0.95),
    peakWorstMps: errors.at(-1) ?? null,
    eyewallPeakBiasMps: eyewallRays > 0 ? eyewallSum / eyewallRays : null,
  };
}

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
  const textures = await waitForVolume(viewer, field, volume.variable);
  const peaksOf = await peakSampler(viewer, field, volume, textures, spec);
  const render = () => viewer.render();
  // One frame first, so that no change of options is timed.
  const timed = async () => {
    render();
    return timer.median(render, spec.repeats);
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

  const referencePeaks = peaksOf(REFERENCE);
  const results = [];
  for (const config of spec.configs) {
    apply({ ...config, edges: { enabled: config.edges } });
    const cost = await timed();
    const picture = image();
    const truth = config.edges ? referenceEdges : reference;
    results.push({
      config,
      ...overEmpty(cost, empty),
      frameWallMs: cost.wallMs,
      rmse: rmse(picture, truth),
      ssim: ssim(picture, truth, spec.width, spec.height),
      eyewallRmse: rmse(picture, truth, mask),
      eyewallSsim: ssim(picture, truth, spec.width, spec.height, mask),
      ...(config.edges ? {} : peakErrors(peaksOf(config), referencePeaks, spec.eyewallMps)),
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
