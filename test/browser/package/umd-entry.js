// The package test's script-tag page: the same scene as the bundled page (examples/esm/src/scene.js), built from
// the globals `Cesium` (cesium/Build/Cesium/Cesium.js) and `CesiumTyphoon` (cesium-typhoon/umd), in the offline
// Viewer of the examples' script-tag pages (examples/shared/offline-viewer.js, copied beside this file).
/* global Cesium, CesiumTyphoon */
import { createOfflineViewer, setView } from "./offline-viewer.js";
import { renderStill, reportErrors, stillViewerOptions } from "./still-runner.js";

window.typhoonVersion = CesiumTyphoon.VERSION;
window.renderConsumerScene = (spec) =>
  reportErrors(() =>
    renderStill(spec, async (container, wallClockMs) => {
      const viewer = createOfflineViewer(container, stillViewerOptions());
      viewer.clock.shouldAnimate = false;
      viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
      setView(viewer, spec.camera);
      const field = await CesiumTyphoon.TyphoonField.fromUrl(new URL(spec.manifest, location.href).href);
      const volume = viewer.scene.primitives.add(
        new CesiumTyphoon.TyphoonVolumePrimitive({ field, variable: "speed", valueRange: [0, 40], ...spec.volume }),
      );
      const particles = viewer.scene.primitives.add(
        new CesiumTyphoon.WindParticlePrimitive({ field, ...spec.particles, wallClockMs }),
      );
      return { viewer, field, volume, particles };
    }),
  );
window.consumerReady = true;
