// The full demo: the synthetic Super Typhoon Hato (2017) as a ray-cast volume of wind speed and GPU particles of
// wind direction, fused, driven by Cesium's clock (the Animation and Timeline widgets play it through the landfall
// near Zhuhai), with panels for every run-time option, legends, the value under the cursor, the frame time, and
// the whole view in the URL's hash, and the storm's track where the tile set carries one. `?tiles=URL` shows another tile set.
/* global Cesium, CesiumTyphoon */
import { createOfflineViewer, setView } from "./shared/offline-viewer.js";
import { showMessage } from "./shared/message.js";
import { bindControls } from "./panels/controls.js";
import { volumeControls } from "./panels/volume-panel.js";
import { particleControls } from "./panels/particle-panel.js";
import { fusionControls } from "./panels/fusion-panel.js";
import { trackControls } from "./panels/track-panel.js";
import { showLegends } from "./panels/legends.js";
import { showValueUnderCursor } from "./panels/cursor-readout.js";
import { showFrameTime } from "./panels/frame-time.js";
import { keepUrlUpdated, readUrlState, restoreView } from "./panels/url-state.js";

// Below this width the panels start folded, so they do not cover the storm.
const SMALL_SCREEN = "(max-width: 700px)";

async function start() {
  if (matchMedia(SMALL_SCREEN).matches) {
    for (const id of ["legend-panel", "controls"]) document.getElementById(id).open = false;
  }
  if (!CesiumTyphoon.isWebGL2Available()) {
    showMessage(CesiumTyphoon.WEBGL2_REQUIRED_MESSAGE);
    return;
  }
  const saved = readUrlState();
  // The scene-mode picker: the particles draw in 2D and Columbus view too (docs/scene-modes.md).
  const viewer = createOfflineViewer("viewer", { sceneModePicker: true });
  window.viewer = viewer;
  setView(viewer, { longitude: 114, latitude: 12.5, height: 1600000, pitch: -50 });
  const tiles = new URLSearchParams(location.search).get("tiles") ?? "./data/tiles/manifest.json";
  let field;
  try {
    field = await CesiumTyphoon.TyphoonField.fromUrl(new URL(tiles, location.href).href);
  } catch (error) {
    showMessage(`The wind tiles ${tiles} failed to load: ${error.message} (\`npm start\` builds the sample tiles.)`);
    return;
  }
  window.field = field;
  field.errorEvent.addEventListener((error) => showMessage(error.message));
  followTheStorm(viewer, field);
  restoreView(viewer, saved);

  const volume = viewer.scene.primitives.add(
    new CesiumTyphoon.TyphoonVolumePrimitive({ field, variable: "speed", valueRange: [0, 50] }),
  );
  // Same field, same scene: the two fuse through the scene's shared depth framebuffer with no extra code, and
  // share the default height exaggeration (CesiumTyphoon.DEFAULT_HEIGHT_EXAGGERATION), so the particles fly
  // inside the volume.
  const particles = viewer.scene.primitives.add(new CesiumTyphoon.WindParticlePrimitive({ field }));
  window.volume = volume;
  window.particles = particles;
  // The panels read the primitives through this object: a change of variable replaces the volume.
  const layers = { volume, particles };

  const redrawVolumeLegend = showLegends(layers);
  const writeUrl = keepUrlUpdated(viewer, () => panel.values());
  const panel = bindControls(
    [
      ...volumeControls(viewer, layers),
      ...particleControls(layers),
      ...fusionControls(layers),
      ...trackControls(viewer, field),
    ],
    saved,
    () => {
      redrawVolumeLegend();
      writeUrl();
    },
  );
  redrawVolumeLegend();
  showValueUnderCursor(viewer, layers, document.getElementById("readout"));
  showFrameTime(viewer.scene, document.getElementById("frame-time"));
}

/** The clock spans the tile set's times and plays one simulated hour per second. */
function followTheStorm(viewer, field) {
  const clock = viewer.clock;
  clock.startTime = Cesium.JulianDate.fromIso8601(field.times[0]);
  clock.stopTime = Cesium.JulianDate.fromIso8601(field.times[field.times.length - 1]);
  clock.currentTime = Cesium.JulianDate.fromIso8601("2017-08-23T00:00:00Z");
  clock.clockRange = Cesium.ClockRange.LOOP_STOP;
  clock.multiplier = 3600;
  clock.shouldAnimate = true;
  viewer.timeline?.zoomTo(clock.startTime, clock.stopTime);
}

start();
