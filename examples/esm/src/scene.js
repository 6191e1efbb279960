// @ts-check
// The typhoon scene as a bundled app builds it: a Viewer that needs nothing from the network (NaturalEarthII
// imagery shipped inside the cesium package, a plain ellipsoid, no Cesium ion), one TyphoonField, and the two
// primitives over it. They fuse with no extra code: same field, same scene.
import {
  buildModuleUrl,
  Cartesian3,
  EllipsoidTerrainProvider,
  ImageryLayer,
  Math as CesiumMath,
  TileMapServiceImageryProvider,
  Viewer,
} from "cesium";
import { TyphoonField, TyphoonVolumePrimitive, WindParticlePrimitive } from "cesium-typhoon";

/**
 * @param {HTMLElement | string} container
 * @param {Viewer.ConstructorOptions} [options] extra Viewer options
 */
export function createOfflineViewer(container, options = {}) {
  // buildModuleUrl resolves against window.CESIUM_BASE_URL (set in index.html).
  const imagery = TileMapServiceImageryProvider.fromUrl(buildModuleUrl("Assets/Textures/NaturalEarthII"));
  return new Viewer(container, {
    baseLayer: ImageryLayer.fromProviderAsync(imagery, {}),
    terrainProvider: new EllipsoidTerrainProvider(),
    baseLayerPicker: false,
    geocoder: false,
    homeButton: false,
    sceneModePicker: false,
    navigationHelpButton: false,
    fullscreenButton: false,
    infoBox: false,
    selectionIndicator: false,
    projectionPicker: false,
    ...options,
  });
}

/**
 * Loads a tile set and adds its wind speed as a volume and its wind as particles.
 * @param {Viewer} viewer
 * @param {string} manifestUrl
 * @param {{
 *   volume?: Omit<import("cesium-typhoon").TyphoonVolumeOptions, "field">,
 *   particles?: Omit<import("cesium-typhoon").WindParticleOptions, "field">,
 * }} [options]
 */
export async function addTyphoon(viewer, manifestUrl, options = {}) {
  const field = await TyphoonField.fromUrl(new URL(manifestUrl, location.href).href);
  const volume = viewer.scene.primitives.add(
    new TyphoonVolumePrimitive({ field, variable: "speed", valueRange: [0, 40], ...options.volume }),
  );
  const particles = viewer.scene.primitives.add(new WindParticlePrimitive({ field, ...options.particles }));
  return { field, volume, particles };
}

/**
 * @param {Viewer} viewer
 * @param {{ longitude: number, latitude: number, height: number, heading?: number, pitch?: number }} view degrees and metres
 */
export function setView(viewer, view) {
  viewer.camera.setView({
    destination: Cartesian3.fromDegrees(view.longitude, view.latitude, view.height),
    orientation: {
      heading: CesiumMath.toRadians(view.heading ?? 0),
      pitch: CesiumMath.toRadians(view.pitch ?? -90),
      roll: 0,
    },
  });
}
