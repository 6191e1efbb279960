// Browser side of the scale benchmark: the volume and 4,096 particles over one tile set, seen from one camera,
// until the field holds steady; then the frame cost, the field's resident bytes, the level of detail it chose and
// the size of the 3D texture it drew from.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, waitForVolume } from "/test/support/page/viewer.js";
import { createFrameTimer } from "/test/bench/shared/frame-timer.js";

/** @param {{ manifest: string, width: number, height: number, time: string, camera: object, repeats: number }} spec */
export async function runScaleView(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const gl = viewer.scene.context._gl;
  const timer = createFrameTimer(gl);
  const render = () => viewer.render();
  const empty = await timer.median(render, spec.repeats);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  viewer.scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, valueRange: [0, 50] }));
  viewer.scene.primitives.add(new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 4096 }));
  await waitForVolume(viewer, field, "speed");
  // Steady: the same resident bytes for five frames in a row (tiles of the view stream in over frames).
  let last = -1;
  for (let steady = 0, i = 0; steady < 5 && i < 400; i++) {
    viewer.render();
    await new Promise((resolve) => setTimeout(resolve, 20));
    const bytes = field.residentBytes.gpu + field.residentBytes.cpu;
    steady = bytes === last ? steady + 1 : 0;
    last = bytes;
  }
  const frame = await timer.median(render, spec.repeats);
  const textures = field.getVolumeTextures(viewer.scene.frameState, "speed", viewer.clock.currentTime);
  const result = {
    levels: field.manifest.tiles.levels.length,
    level: textures.level,
    texture: [textures.texture0.width, textures.texture0.height, textures.texture0.depth],
    residentBytes: field.residentBytes,
    frameMs: frame.wallMs - empty.wallMs,
    glError: gl.getError(),
  };
  field.destroy();
  viewer.destroy();
  return result;
}
