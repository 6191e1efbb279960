// The value under the cursor: where the volume's ray reaches its pick opacity (TyphoonVolumePrimitive.pick), and
// there the wind speed and the direction it blows from, from the field's u and v, at the clock's time.
/* global Cesium, CesiumTyphoon */

const IDLE_TEXT = "Move the cursor over the storm";
const COMPASS = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"];

/** The field's variable with `role`, found by role as the particles find it (names differ between data sets). */
function variableWithRole(field, role) {
  return Object.keys(field.variables).find((name) => field.variables[name].role === role);
}

const degrees = (value, positive, negative) => `${Math.abs(value).toFixed(2)}° ${value < 0 ? negative : positive}`;

/**
 * @param {import("cesium").Viewer} viewer
 * @param {{ volume: any }} layers
 * @param {HTMLElement} element
 */
export function showValueUnderCursor(viewer, layers, element) {
  const field = layers.volume.field;
  const [u, v] = [variableWithRole(field, "u"), variableWithRole(field, "v")];
  const units = CesiumTyphoon.formatUnits(field.variables[u].units);
  let latest = 0;
  const handler = new Cesium.ScreenSpaceEventHandler(viewer.scene.canvas);
  handler.setInputAction(async (movement) => {
    // Loading tiles takes a while; only the last move's answer is shown.
    const move = ++latest;
    const { volume } = layers;
    const time = Cesium.JulianDate.clone(viewer.clock.currentTime);
    await field.prepareSample(volume.variable, time);
    const hit = volume.pick(movement.endPosition);
    if (hit === undefined) {
      if (move === latest) element.textContent = IDLE_TEXT;
      return;
    }
    const near = { longitude: hit.longitude, latitude: hit.latitude };
    await Promise.all([field.prepareSample(u, time, near), field.prepareSample(v, time, near)]);
    if (move !== latest) return;
    const east = field.sample(u, hit.longitude, hit.latitude, hit.height, time);
    const north = field.sample(v, hit.longitude, hit.latitude, hit.height, time);
    const place = `${degrees(hit.longitude, "E", "W")} ${degrees(hit.latitude, "N", "S")}, ${Math.round(hit.height)} m`;
    const at = Cesium.JulianDate.toIso8601(time, 0);
    if (east === undefined || north === undefined) {
      element.textContent = `${place}: no wind data at ${at}`;
      return;
    }
    // Meteorological convention: the direction the wind comes from, clockwise from north.
    const fromDeg = (Cesium.Math.toDegrees(Math.atan2(-east, -north)) + 360) % 360;
    const compass = COMPASS[Math.round(fromDeg / 45) % 8];
    // The volume's own value too when it shows another variable than the speed.
    const meta = field.variables[volume.variable];
    const drawn =
      meta.role === "speed"
        ? ""
        : `, ${volume.variable} ${hit.value.toFixed(2)} ${CesiumTyphoon.formatUnits(meta.units)}`;
    element.textContent =
      `${place}: wind ${Math.hypot(east, north).toFixed(1)} ${units} from ${Math.round(fromDeg)}° (${compass})` +
      `${drawn}, ${at}`;
  }, Cesium.ScreenSpaceEventType.MOUSE_MOVE);
}
