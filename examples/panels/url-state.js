// The view in the URL's hash, so a link shares it: every panel value by its control's URL name, the camera
// (camera=longitude,latitude,height,heading,pitch,roll in degrees and metres), the clock's time and whether it plays.
// Loading such a URL restores all of it. The query string stays for page options (?tiles=).
/* global Cesium */

// Camera and clock change every frame while the storm plays; writing at most twice a second keeps the history
// API quiet and the URL current.
const WRITE_INTERVAL_MS = 500;

/** The state saved in the page's URL. */
export function readUrlState() {
  return new URLSearchParams(location.hash.slice(1));
}

/**
 * Points the camera and sets the clock as far as `saved` says; what it leaves out keeps the page's defaults.
 * @param {import("cesium").Viewer} viewer
 * @param {URLSearchParams} saved
 */
export function restoreView(viewer, saved) {
  if (saved.has("time")) {
    try {
      viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(saved.get("time"));
    } catch (error) {
      console.warn(`Ignored time=${saved.get("time")} from the URL: ${error.message}`);
    }
  }
  if (saved.has("play")) viewer.clock.shouldAnimate = saved.get("play") === "1";
  const camera = (saved.get("camera") ?? "").split(",").map(Number);
  if (camera.length !== 6 || !camera.every(Number.isFinite)) return;
  const [longitude, latitude, height, heading, pitch, roll] = camera;
  viewer.camera.setView({
    destination: Cesium.Cartesian3.fromDegrees(longitude, latitude, height),
    orientation: {
      heading: Cesium.Math.toRadians(heading),
      pitch: Cesium.Math.toRadians(pitch),
      roll: Cesium.Math.toRadians(roll),
    },
  });
}

function stateOf(viewer, panelValues) {
  const state = new URLSearchParams(panelValues());
  const { camera, clock } = viewer;
  const where = camera.positionCartographic;
  const angle = (radians) => Cesium.Math.toDegrees(radians).toFixed(2);
  state.set(
    "camera",
    [
      Cesium.Math.toDegrees(where.longitude).toFixed(4),
      Cesium.Math.toDegrees(where.latitude).toFixed(4),
      Math.round(where.height),
      angle(camera.heading),
      angle(camera.pitch),
      angle(camera.roll),
    ].join(","),
  );
  state.set("time", Cesium.JulianDate.toIso8601(clock.currentTime, 0));
  state.set("play", clock.shouldAnimate ? "1" : "0");
  // Commas and colons are legal in a fragment; left unescaped the shared link stays readable.
  return state.toString().replaceAll("%2C", ",").replaceAll("%3A", ":");
}

/**
 * Keeps the hash current; returns a function that writes it now (after a panel edit).
 * @param {import("cesium").Viewer} viewer
 * @param {() => Record<string, string>} panelValues
 */
export function keepUrlUpdated(viewer, panelValues) {
  const write = () => {
    const hash = `#${stateOf(viewer, panelValues)}`;
    if (hash !== location.hash) history.replaceState(null, "", hash);
  };
  setInterval(write, WRITE_INTERVAL_MS);
  return write;
}
