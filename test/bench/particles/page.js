// Browser side of the particle benchmark's cost half: the particles alone on black over the sample typhoon, the
// clock stepping 5 simulated minutes a frame, for each configuration (count × integrator, trail length, smoothing).
// Cost is the frame time with the particles minus the empty frame's, median of repeated frames.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer } from "/test/support/page/viewer.js";
import { createFrameTimer, overEmpty } from "/test/bench/shared/frame-timer.js";

/**
 * @param {{ manifest: string, width: number, height: number, time: string, camera: object, configs: object[],
 *   repeats: number }} spec
 */
export async function runParticleCosts(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  const start = Cesium.JulianDate.fromIso8601(spec.time);
  viewer.clock.currentTime = start.clone();
  setView(viewer, spec.camera);
  const gl = viewer.scene.context._gl;
  const timer = createFrameTimer(gl);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  let frame = 0;
  const render = () => {
    frame++;
    viewer.clock.currentTime = Cesium.JulianDate.addSeconds(start, 300 * frame, new Cesium.JulianDate());
    viewer.render();
  };
  render();
  const empty = await timer.median(render, spec.repeats);
  const results = [];
  for (const { simulationOnly, cameraHeightM, ...config } of spec.configs) {
    // A configuration may look from its own height (the trail's level of detail follows it); the empty frame is
    // the same on this black, globe-less scene.
    setView(viewer, { ...spec.camera, height: cameraHeightM ?? spec.camera.height });
    const particles = viewer.scene.primitives.add(new CesiumTyphoon.WindParticlePrimitive({ field, ...config }));
    // The simulation's share: the same primitive with its draw never queued (its private queueDraw, benchmark only).
    if (simulationOnly) particles.queueDraw = () => {};
    // Warmed up until the trail is full (a point a step: the clock's 300 s exceed trailIntervalS), so what is timed
    // is the steady state, every stored point drawn.
    const firstStep = particles.stepCount;
    const warmupSteps = (config.trailLength ?? 12) + 3;
    for (let i = 0; i < 300 + warmupSteps && particles.stepCount < firstStep + warmupSteps; i++) {
      render();
      await new Promise((resolve) => setTimeout(resolve, 5));
    }
    // Every tile of the clock's time steps in before the timed frames (which never yield to arriving tiles).
    for (let i = 0; i < 100 && !field.tilesLoaded; i++) {
      render();
      await new Promise((resolve) => setTimeout(resolve, 5));
    }
    const cost = await timer.median(render, spec.repeats);
    results.push({
      config: { ...config, simulationOnly: Boolean(simulationOnly), cameraHeightM },
      drawnPointStride: particles.drawnPointStride,
      ...overEmpty(cost, empty),
    });
    viewer.scene.primitives.remove(particles);
  }
  const glError = gl.getError();
  field.destroy();
  viewer.destroy();
  return { timer: timer.source, empty, results, glError };
}
