// Browser side of the scale benchmark: the volume and 4,096 particles over one tile set, seen from one camera,
// until the field holds steady; then the frame cost, the field's resident bytes and bricks, the level drawn at the
// storm and the samples the volume takes per frame (the CPU twin, skipping as the GPU does, on every 4th pixel of every
// 4th row).
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, renderUntilFieldSteady, waitForVolume } from "/test/support/page/viewer.js";
import { createFrameTimer } from "/test/bench/shared/frame-timer.js";
import {
  emptySpaceOf,
  forEveryPixelRay,
  layoutOf,
  levelsDrawn,
  marchSettingsOf,
  volumeValuesOf,
} from "/test/support/page/cpu-twin.js";

/** The level drawing the point (degrees) at each step's page table, or -1. */
function levelAt(textures, longitudeDeg, latitudeDeg) {
  const { bounds, size } = textures;
  const width = bounds.east - bounds.west;
  const x = ((((longitudeDeg - bounds.west) % 360) + 360) % 360) / width;
  const y = (latitudeDeg - bounds.south) / (bounds.north - bounds.south);
  if (!(x >= 0 && x <= 1 && y >= 0 && y <= 1)) return -1;
  const columns = CesiumTyphoon.BRICK_COLUMNS;
  const across = Math.ceil(size[0] / columns);
  const px = Math.min(Math.floor((x * size[0]) / columns), across - 1);
  const py = Math.min(Math.floor((y * size[1]) / columns), Math.ceil(size[1] / columns) - 1);
  return textures.pageLevels0[py * across + px];
}

/**
 * @param {{ manifest: string, width: number, height: number, time: string, camera: object, volume: object, repeats: number,
 *   storm: [number, number], maximumScreenSpaceError: number }} spec
 */
export async function runScaleView(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const gl = viewer.scene.context._gl;
  const timer = createFrameTimer(gl);
  const render = () => viewer.render();
  const empty = await timer.median(render, spec.repeats);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest, {
    maximumScreenSpaceError: spec.maximumScreenSpaceError,
  });
  const volume = viewer.scene.primitives.add(
    new CesiumTyphoon.TyphoonVolumePrimitive({ field, valueRange: [0, 50], ...spec.volume }),
  );
  viewer.scene.primitives.add(new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 4096 }));
  await waitForVolume(viewer, field, "speed");
  // Tiles of the view stream in over frames, and an atlas larger than the view needs shrinks after a while.
  await renderUntilFieldSteady(viewer, field);
  const frame = await timer.median(render, spec.repeats);
  const textures = field.getVolumeTextures(viewer.scene.frameState, "speed", viewer.clock.currentTime);
  const result = {
    levels: field.manifest.tiles.levels.length,
    drawnLevel: textures.level,
    levelsDrawn: levelsDrawn(textures),
    levelAtStorm: levelAt(textures, spec.storm[0], spec.storm[1]),
    finestSize: [field.grid.longitude.count, field.grid.latitude.count, field.grid.heights.length],
    residentBytes: field.residentBytes,
    bricks: field.bricks,
    frameMs: frame.wallMs - empty.wallMs,
    glError: gl.getError(),
  };
  // Samples per frame from the CPU twin on every 4th pixel of every 4th row, times 16.
  const values = await volumeValuesOf(field, volume.variable, textures);
  const source = CesiumTyphoon.volumeSource(values);
  const layout = layoutOf(viewer, field, volume, textures);
  // Skipping as the GPU skips: clear cells and pages with no brick are passed over.
  const settings = marchSettingsOf(volume, { emptySpace: emptySpaceOf(field, values, volume) });
  const pixel = new Float64Array(4);
  let samples = 0;
  // And of the rays that meet the volume: their mean length inside it (to the ground) and the share that take the
  // most samples a ray may (maximumSamples).
  const interval = [0, 0];
  let rays = 0;
  let pathM = 0;
  let atCap = 0;
  forEveryPixelRay(viewer.camera, spec.width, spec.height, 4, (_x, _y, ray) => {
    const taken = CesiumTyphoon.marchRay(ray, layout, source, settings, pixel);
    samples += taken;
    if (!CesiumTyphoon.GLOBE_GEOMETRY.interval(ray, layout.box, interval)) return;
    const exit = Math.min(interval[1], CesiumTyphoon.GLOBE_GEOMETRY.groundDistance(ray));
    if (!(exit > interval[0])) return;
    rays++;
    pathM += exit - interval[0];
    if (taken >= volume.maximumSamples) atCap++;
  });
  result.samplesPerFrame = samples * 16;
  result.meanPathKm = rays > 0 ? pathM / rays / 1000 : 0;
  result.raysAtSampleCap = rays > 0 ? atCap / rays : 0;
  field.destroy();
  viewer.destroy();
  return result;
}
