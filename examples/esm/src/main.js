// @ts-check
// The app: the sample typhoon (dist/tiles, written by `npm run tiles`) over an offline globe, played by Cesium's
// clock through the tile set's times. ?manifest=URL shows another tile set.
import { ClockRange, JulianDate } from "cesium";
import { isWebGL2Available, WEBGL2_REQUIRED_MESSAGE } from "cesium-typhoon";
import { addTyphoon, createOfflineViewer, setView } from "./scene.js";

/** @param {string} text */
function showMessage(text) {
  const message = document.getElementById("message");
  if (message) message.textContent = text;
}

async function start() {
  if (!isWebGL2Available()) {
    showMessage(WEBGL2_REQUIRED_MESSAGE);
    return;
  }
  const viewer = createOfflineViewer("viewer", { sceneModePicker: true });
  setView(viewer, { longitude: 114, latitude: 12.5, height: 1600000, pitch: -50 });
  const manifestUrl = new URLSearchParams(location.search).get("manifest") ?? "tiles/manifest.json";
  const { field } = await addTyphoon(viewer, manifestUrl);
  field.errorEvent.addEventListener((error) => showMessage(error.message));

  const clock = viewer.clock;
  clock.startTime = JulianDate.fromIso8601(field.times[0]);
  clock.stopTime = JulianDate.fromIso8601(field.times[field.times.length - 1]);
  clock.currentTime = clock.startTime.clone();
  clock.clockRange = ClockRange.LOOP_STOP;
  clock.multiplier = 3600;
  clock.shouldAnimate = true;
  viewer.timeline?.zoomTo(clock.startTime, clock.stopTime);
}

start().catch((error) => showMessage(`The typhoon failed to load: ${error.message}. Did \`npm run tiles\` run?`));
