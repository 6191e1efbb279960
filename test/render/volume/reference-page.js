// Browser side of the GPU-versus-CPU test: renders the volume alone (no globe,
// sky or sun, black background) in each interpolation mode, renders the same
// view with the CPU reference ray caster (float64, same geometry, transfer
// function and compositing) and returns per-mode error statistics.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import {
  bareViewer,
  readCanvas,
  renderUntilFieldSteady,
  sceneModeOptions,
  waitForVolume,
} from "/test/support/page/viewer.js";
import { layoutOf, levelsDrawn, marchSettingsOf, pixelRays, volumeValuesOf } from "/test/support/page/cpu-twin.js";

/** Per-pixel RGB differences (0–255) between the GPU image and the CPU's premultiplied image over black. */
function compare(gpu, cpu) {
  let max = 0;
  let sum = 0;
  let over8 = 0;
  let covered = 0;
  const pixels = gpu.length / 4;
  for (let p = 0; p < pixels; p++) {
    let worst = 0;
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(gpu[4 * p + c] - 255 * cpu[4 * p + c]));
    if (cpu[4 * p + 3] > 0.02) covered++;
    max = Math.max(max, worst);
    sum += worst;
    if (worst > 8) over8++;
  }
  return { max, mean: sum / pixels, over8Ratio: over8 / pixels, coveredRatio: covered / pixels };
}

/** Throws unless the page tables the GPU drew with hold the levels `copied` (both steps' pageLevels, copied). */
function checkSamePages(textures, copied) {
  const same = (now, then) => now.length === then.length && now.every((l, i) => l === then[i]);
  if (!same(textures.pageLevels0, copied[0]) || !same(textures.pageLevels1, copied[1]))
    throw new Error("the page tables changed between the twin's copy and the GPU's frame");
}

/** The motion "motion" blending would use for this pair, in the level texture's coordinates, whatever the field's mode. */
function motionOf(field, textures) {
  const degrees = CesiumTyphoon.createStormMotion();
  const radiusKm = CesiumTyphoon.FIELD_DEFAULTS.stormMotionRadiusKm;
  const { timeIndex0, timeIndex1, bounds } = textures;
  CesiumTyphoon.stormMotionInto(
    field.manifest.track,
    field.timesMs,
    timeIndex0,
    timeIndex1,
    "motion",
    radiusKm,
    degrees,
  );
  return CesiumTyphoon.motionInTextureUnitsInto(degrees, bounds, CesiumTyphoon.createStormMotion());
}

export async function runReference(spec) {
  const viewer = bareViewer(spec.width, spec.height, sceneModeOptions(spec));
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const scene = viewer.scene;
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest, spec.field);
  const volume = viewer.scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...spec.volume }));
  await waitForVolume(viewer, field, volume.variable);
  // Every brick the view wants on the GPU, and no atlas about to shrink, before the twin copies the page tables: a
  // brick arriving or gathered again between the copy and the GPU's frame would have the two read different levels
  // there (a parent draws while a brick loads).
  await renderUntilFieldSteady(viewer, field);
  const textures = field.getVolumeTextures(scene.frameState, volume.variable, viewer.clock.currentTime);
  const { level, weight } = textures;
  const size = [...textures.size];
  const levelsUsed = levelsDrawn(textures);
  // What the twin reads: both steps, their storm motion in the level texture's coordinates ("motion" blending;
  // inactive: linear), and the coarser levels the page tables draw from.
  const pagesCopied = [Int8Array.from(textures.pageLevels0), Int8Array.from(textures.pageLevels1)];
  const values = await volumeValuesOf(field, volume.variable, textures);
  const layout = layoutOf(viewer, field, volume, textures);
  const motionActive = values.motion.active;
  const rayAt = pixelRays(viewer.camera);
  // 2D and Columbus view: the rays are in map coordinates, and the twin marches the map's box.
  const onMap = (spec.sceneMode ?? "3D") !== "3D";
  const geometryOf = (l) => (onMap ? CesiumTyphoon.mapRayGeometry(scene.mapProjection, l) : undefined);
  const controlLayout = spec.controlClip ? layoutOf(viewer, field, volume, textures, spec.controlClip) : layout;
  const results = {};
  const images = {};
  for (const mode of spec.modes) {
    volume.interpolation = mode;
    viewer.render();
    const gl = scene.context._gl;
    gl.finish();
    const start = performance.now();
    viewer.render();
    gl.finish();
    const frameMs = performance.now() - start;
    const gpu = readCanvas(viewer);
    images[mode] = gpu;
    checkSamePages(textures, pagesCopied);
    const settings = marchSettingsOf(volume, { interpolation: mode });
    const cpu = CesiumTyphoon.renderReferenceImage(
      spec.width,
      spec.height,
      rayAt,
      layout,
      values,
      settings,
      geometryOf(layout),
    );
    // A control that must fail the tolerance: the same mode at the wrong time (the earlier step alone); for a
    // case with spec.controlClip, the right time with the box clipped elsewhere; with spec.controlBlending, the
    // right time blended the other way ("linear" for a motion-blended image, "motion" for a linear one).
    const controlMotion = spec.controlBlending === "motion" ? motionOf(field, textures) : undefined;
    const controlValues = spec.controlBlending
      ? { ...values, motion: controlMotion }
      : { ...values, weight: spec.controlClip ? weight : 0 };
    const control = CesiumTyphoon.renderReferenceImage(
      spec.width,
      spec.height,
      rayAt,
      controlLayout,
      controlValues,
      settings,
      geometryOf(controlLayout),
    );
    results[mode] = { ...compare(gpu, cpu), control: compare(gpu, control), frameMs };
    if (spec.returnImages)
      results[mode].images = { gpu: Array.from(gpu), cpu: Array.from(cpu, (v) => Math.round(255 * v)) };
  }
  // Mean RGB difference (0–255) of each mode's GPU image from the hardware-trilinear one.
  const modeDifference = {};
  for (const mode of spec.modes) {
    const other = Float64Array.from(images.trilinear, (v) => v / 255);
    modeDifference[mode] = compare(images[mode], other).mean;
  }
  const glError = scene.context._gl.getError();
  // The level drawn and its bricks across and up (brick edges the rays cross).
  const bricks = size.slice(0, 2).map((n) => Math.ceil(n / CesiumTyphoon.BRICK_COLUMNS));
  viewer.destroy();
  field.destroy();
  return { results, modeDifference, weight, level, levelsUsed, size, bricks, glError, motionActive };
}
