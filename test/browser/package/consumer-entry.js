// The package test's bundled page (copied into the consumer app as src/consumer.js and bundled by the example's
// rollup config next to src/main.js): the example's own scene code, from cesium and cesium-typhoon as installed
// from the packed tarball, rendered by the shared still runner.
import { JulianDate } from "cesium";
import { VERSION } from "cesium-typhoon";
import { addTyphoon, createOfflineViewer, setView } from "./scene.js";
import { renderStill, reportErrors, stillViewerOptions } from "./still-runner.js";

window.typhoonVersion = VERSION;
window.renderConsumerScene = (spec) =>
  reportErrors(() =>
    renderStill(spec, async (container, wallClockMs) => {
      const viewer = createOfflineViewer(container, stillViewerOptions());
      viewer.clock.shouldAnimate = false;
      viewer.clock.currentTime = JulianDate.fromIso8601(spec.time);
      setView(viewer, spec.camera);
      const scene = await addTyphoon(viewer, spec.manifest, {
        volume: spec.volume,
        particles: { ...spec.particles, wallClockMs },
      });
      return { viewer, ...scene };
    }),
  );
window.consumerReady = true;
