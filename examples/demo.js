// The full demo: the synthetic Super Typhoon Hato (2017) as a ray-cast volume of
// wind speed and GPU particles of wind direction, driven by Cesium's clock
// (the Animation and Timeline widgets play it through the landfall near Zhuhai).
/* global Cesium, CesiumTyphoon */
import { createOfflineViewer, setView } from "./shared/offline-viewer.js";
import { showMessage } from "./shared/message.js";

async function start() {
  if (!CesiumTyphoon.isWebGL2Available()) {
    showMessage(CesiumTyphoon.WEBGL2_REQUIRED_MESSAGE);
    return;
  }
  const viewer = createOfflineViewer("viewer");
  window.viewer = viewer;
  setView(viewer, { longitude: 114, latitude: 12.5, height: 1600000, pitch: -50 });
  let field;
  try {
    field = await CesiumTyphoon.TyphoonField.fromUrl(new URL("./data/tiles/manifest.json", location.href).href);
  } catch (error) {
    showMessage(`The sample tiles failed to load (${error.message}). Run \`npm start\` to build them.`);
    return;
  }
  window.field = field;
  field.errorEvent.addEventListener((error) => showMessage(error.message));
  followTheStorm(viewer, field);

  const volume = viewer.scene.primitives.add(
    new CesiumTyphoon.TyphoonVolumePrimitive({
      field,
      variable: "speed",
      valueRange: [0, 50],
    }),
  );
  // Same field, same scene: the two fuse through the scene's shared depth framebuffer with no extra code, and
  // share the default height exaggeration (CesiumTyphoon.DEFAULT_HEIGHT_EXAGGERATION), so the particles fly
  // inside the volume.
  const particles = viewer.scene.primitives.add(new CesiumTyphoon.WindParticlePrimitive({ field }));
  window.volume = volume;
  window.particles = particles;

  const units = field.variables.speed.units;
  CesiumTyphoon.drawVolumeLegend(document.getElementById("volume-legend"), {
    table: volume.transferFunctionTable,
    valueRange: volume.valueRange,
    units,
  });
  document.getElementById("particle-legend").append(CesiumTyphoon.createSpeedLegend(particles.options.colorRamp));
  showValueUnderCursor(viewer, field, volume, units);
  connectFusionPanel(volume);
}

/** The fusion toggle (volume.fusion) and λ (volume.fusionLambda), both changed at run time. */
function connectFusionPanel(volume) {
  const toggle = document.getElementById("fusion");
  const lambda = document.getElementById("fusion-lambda");
  const lambdaValue = document.getElementById("fusion-lambda-value");
  toggle.checked = volume.fusion;
  lambda.value = String(volume.fusionLambda);
  const apply = () => {
    volume.fusion = toggle.checked;
    volume.fusionLambda = Number(lambda.value);
    lambda.disabled = !toggle.checked;
    lambdaValue.value = volume.fusionLambda.toFixed(2);
  };
  toggle.addEventListener("change", apply);
  lambda.addEventListener("input", apply);
  apply();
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

/** Longitude, latitude, height and wind speed under the cursor, from the volume's pick. */
function showValueUnderCursor(viewer, field, volume, units) {
  const readout = document.getElementById("readout");
  const handler = new Cesium.ScreenSpaceEventHandler(viewer.scene.canvas);
  handler.setInputAction(async (movement) => {
    await field.prepareSample("speed", viewer.clock.currentTime);
    const hit = volume.pick(movement.endPosition);
    readout.textContent =
      hit === undefined
        ? "Move the cursor over the storm"
        : `${hit.longitude.toFixed(2)}° E ${hit.latitude.toFixed(2)}° N, ${Math.round(hit.height)} m: ` +
          `${hit.value.toFixed(1)} ${units} at ${Cesium.JulianDate.toIso8601(viewer.clock.currentTime, 0)}`;
  }, Cesium.ScreenSpaceEventType.MOUSE_MOVE);
}

start();
