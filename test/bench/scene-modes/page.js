// Browser side of bench:scene-modes: the particles alone, or the volume alone, on black over the sample typhoon, seen
// from straight above in 3D, 2D and Columbus view from the same place, so that each mode's frame covers the same
// screen. The modes are
// switched (instant morphs) in interleaved blocks, so slow drift of the machine falls on all three alike. Cost is
// the frame with the particles minus the empty frame of the same mode, median of each block's frames.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, readCanvas } from "/test/support/page/viewer.js";
import { createFrameTimer, median } from "/test/bench/shared/frame-timer.js";

const MODES = ["3D", "2D", "columbus"];

/** Pixels the layer drew over the black background: what a mode puts on screen of the same view. */
function coveredPixels(rgba) {
  let count = 0;
  for (let i = 0; i < rgba.length; i += 4) if (rgba[i] + rgba[i + 1] + rgba[i + 2] > 6) count++;
  return count;
}

function morphTo(scene, mode) {
  if (mode === "2D") scene.morphTo2D(0);
  else if (mode === "columbus") scene.morphToColumbusView(0);
  else scene.morphTo3D(0);
}

/**
 * @param {{ manifest: string, width: number, height: number, time: string, camera: object,
 *   configs: { layer: "particles" | "volume", particleCount?: number }[], blocks: number, frames: number }} spec
 */
export async function runSceneModeCosts(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  const scene = viewer.scene;
  const start = Cesium.JulianDate.fromIso8601(spec.time);
  const gl = scene.context._gl;
  const timer = createFrameTimer(gl);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  let frame = 0;
  const render = () => {
    frame++;
    viewer.clock.currentTime = Cesium.JulianDate.addSeconds(start, 300 * frame, new Cesium.JulianDate());
    viewer.render();
  };
  const enter = async (mode) => {
    morphTo(scene, mode);
    setView(viewer, spec.camera);
    for (let i = 0; i < 3; i++) {
      render();
      await new Promise((resolve) => setTimeout(resolve, 5));
    }
  };
  const rows = [];
  for (const config of spec.configs) {
    const samples = Object.fromEntries(MODES.map((mode) => [mode, { empty: [], full: [], covered: [] }]));
    const { particleCount } = config;
    const particles = scene.primitives.add(
      config.layer === "volume"
        ? new CesiumTyphoon.TyphoonVolumePrimitive({ field })
        : new CesiumTyphoon.WindParticlePrimitive({ field, particleCount, trailLength: 8 }),
    );
    for (let block = 0; block < spec.blocks; block++) {
      for (const mode of MODES) {
        await enter(mode);
        particles.show = false;
        render();
        samples[mode].empty.push((await timer.median(render, spec.frames)).wallMs);
        particles.show = true;
        for (let i = 0; i < 300 && !field.tilesLoaded; i++) {
          render();
          await new Promise((resolve) => setTimeout(resolve, 5));
        }
        render();
        samples[mode].full.push((await timer.median(render, spec.frames)).wallMs);
        samples[mode].covered.push(coveredPixels(readCanvas(viewer)));
      }
    }
    scene.primitives.remove(particles);
    for (const mode of MODES) {
      const { empty, full, covered } = samples[mode];
      rows.push({
        layer: config.layer,
        mode,
        particleCount,
        coveredPixels: median(covered),
        emptyMs: median(empty),
        frameMs: median(full),
        costMs: median(full) - median(empty),
      });
    }
  }
  const glError = gl.getError();
  field.destroy();
  viewer.destroy();
  return { timer: timer.source, rows, glError };
}
