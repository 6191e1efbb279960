// Builds a Cesium Viewer that needs nothing from the network: NaturalEarthII
// imagery from inside the cesium package, a plain ellipsoid, no ion, no
// geocoder. Used by every example page and by the render tests, so what the
// tests see is what the examples show. Expects the global `Cesium`.
/* global Cesium */

/**
 * @param {HTMLElement | string} container
 * @param {Record<string, unknown>} [overrides] extra Viewer options
 * @returns {import("cesium").Viewer}
 */
export function createOfflineViewer(container, overrides = {}) {
  const imagery = Cesium.TileMapServiceImageryProvider.fromUrl(Cesium.buildModuleUrl("Assets/Textures/NaturalEarthII"));
  return new Cesium.Viewer(container, {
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
    ...overrides,
  });
}

/**
 * Points the camera at a geographic position.
 * @param {import("cesium").Viewer} viewer
 * @param {{ longitude: number, latitude: number, height: number, heading?: number, pitch?: number, roll?: number }} view degrees and metres
 */
export function setView(viewer, view) {
  viewer.camera.setView({
    destination: Cesium.Cartesian3.fromDegrees(view.longitude, view.latitude, view.height),
    orientation: {
      heading: Cesium.Math.toRadians(view.heading ?? 0),
      pitch: Cesium.Math.toRadians(view.pitch ?? -90),
      roll: Cesium.Math.toRadians(view.roll ?? 0),
    },
  });
}
