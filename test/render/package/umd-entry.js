// The package test's script-tag page: the same scene as the bundled page (examples/esm/src/scene.js), built from
// the globals `Cesium` (cesium/Build/Cesium/Cesium.js) and `CesiumTyphoon` (cesium-typhoon/umd).
/* global Cesium, CesiumTyphoon */
import { renderStill, reportErrors } from "./still-runner.js";

window.typhoonVersion = CesiumTyphoon.VERSION;
window.renderConsumerScene = (spec) =>
  reportErrors(() =>
    renderStill(spec, async (container, wallClockMs) => {
      const imagery = Cesium.TileMapServiceImageryProvider.fromUrl(
        Cesium.buildModuleUrl("Assets/Textures/NaturalEarthII"),
      );
      const viewer = new Cesium.Viewer(container, {
        baseLayer: Cesium.ImageryLayer.fromProviderAsync(imagery, {}),
        terrainProvider: new Cesium.EllipsoidTerrainProvider(),
        baseLayerPicker: false,
        geocoder: false,
        homeButton: false,
        sceneModePicker: false,
        navigationHelpButton: false,
        fullscreenButton: false,
        infoBox: false,
        selectionIndicator: false,
        projectionPicker: false,
        useDefaultRenderLoop: false,
        animation: false,
        timeline: false,
        msaaSamples: 1,
        contextOptions: { webgl: { preserveDrawingBuffer: true } },
      });
      viewer.clock.shouldAnimate = false;
      viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
      const view = spec.camera;
      viewer.camera.setView({
        destination: Cesium.Cartesian3.fromDegrees(view.longitude, view.latitude, view.height),
        orientation: {
          heading: Cesium.Math.toRadians(view.heading ?? 0),
          pitch: Cesium.Math.toRadians(view.pitch ?? -90),
          roll: 0,
        },
      });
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
