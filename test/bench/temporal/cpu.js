// @ts-check
// The CPU twin's error: TyphoonField.sample (the library's own blend, in Node, from the tile set on disk) of wind
// speed at 1000 hPa over the whole 0.25° grid at a quarter, half and three quarters of each step, in "linear" and
// "motion" blending, against the true field (the synthetic Hato evaluated at the in-between time itself).
import { readFile } from "node:fs/promises";
import path from "node:path";
import { evaluateStorm, hatoStormAt } from "../../../data-tools/synth/hato.js";
import { median } from "../shared/frame-timer.js";
import { distanceKm } from "../shared/great-circle.js";

/** The eye's neighbourhood and the far field, km from the true eye. */
export const EYE_KM = 150;
export const FAR_KM = 600;

/** A FetchLike over the files of `folder` (URLs under http://tiles/). */
function folderFetch(/** @type {string} */ folder) {
  return async (/** @type {string} */ url) => {
    const bytes = await readFile(path.join(folder, new URL(url).pathname));
    return {
      ok: true,
      status: 200,
      statusText: "OK",
      arrayBuffer: async () => bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength),
      text: async () => bytes.toString("utf8"),
    };
  };
}

/** Adds a squared error to a [sum, count] pair. */
function add(/** @type {number[]} */ pair, /** @type {number} */ squared) {
  pair[0] += squared;
  pair[1]++;
}

/** Squared-error sums of one method. */
function sums() {
  return { all: [0, 0], eye: [0, 0], far: [0, 0], worst: 0, ms: /** @type {number[]} */ ([]) };
}

/**
 * RMSE over the grid, within EYE_KM and beyond FAR_KM of the true eye, worst error and CPU cost per grid, for
 * each blending, over every in-between time of the tile set in `folder`; and how far its track is from the true
 * eye at worst.
 * @param {typeof import("../../../dist/cesium-typhoon.js")} lib
 * @param {string} folder
 */
export async function cpuErrors(lib, folder) {
  const field = await lib.TyphoonField.fromUrl("http://tiles/manifest.json", {
    fetch: folderFetch(folder),
    decodeWorkers: 0,
  });
  const { longitude, latitude, heights } = field.grid;
  const heightM = heights[0];
  const blendings = /** @type {const} */ (["linear", "motion"]);
  const result = Object.fromEntries(blendings.map((b) => [b, sums()]));
  let trackOffKm = 0;
  field.manifest.track?.points.forEach(
    (/** @type {{ longitude: number, latitude: number } | null} */ point, /** @type {number} */ i) => {
      if (point === null) return;
      const storm = hatoStormAt(field.timesMs[i]);
      const off = distanceKm([point.longitude, point.latitude], [storm.longitudeDeg, storm.latitudeDeg]);
      trackOffKm = Math.max(trackOffKm, off);
    },
  );
  for (let k = 0; k + 1 < field.times.length; k++) {
    const t0 = field.timesMs[k];
    const t1 = field.timesMs[k + 1];
    for (const f of [0.25, 0.5, 0.75]) {
      const time = t0 + f * (t1 - t0);
      await field.prepareSample("speed", time);
      const storm = hatoStormAt(time);
      const eye = [storm.longitudeDeg, storm.latitudeDeg];
      for (const blending of blendings) {
        field.timeBlending = blending;
        const s = result[blending];
        const values = new Float64Array(longitude.count * latitude.count);
        const started = performance.now();
        for (let j = 0; j < latitude.count; j++) {
          for (let i = 0; i < longitude.count; i++) {
            const lon = longitude.start + i * longitude.step;
            const lat = latitude.start + j * latitude.step;
            values[i + longitude.count * j] = field.sample("speed", lon, lat, heightM, time) ?? NaN;
          }
        }
        s.ms.push(performance.now() - started);
        for (let j = 0; j < latitude.count; j++) {
          for (let i = 0; i < longitude.count; i++) {
            const lon = longitude.start + i * longitude.step;
            const lat = latitude.start + j * latitude.step;
            const error = values[i + longitude.count * j] - evaluateStorm(storm, lon, lat, 1000).speedMps;
            const squared = error * error;
            const km = distanceKm([lon, lat], eye);
            add(s.all, squared);
            if (km < EYE_KM) add(s.eye, squared);
            if (km > FAR_KM) add(s.far, squared);
            s.worst = Math.max(s.worst, Math.abs(error));
          }
        }
      }
    }
  }
  field.destroy();
  const rms = (/** @type {number[]} */ [sum, count]) => Math.sqrt(sum / count);
  const summary = (/** @type {ReturnType<typeof sums>} */ s) => ({
    rmseMps: rms(s.all),
    eyeRmseMps: rms(s.eye),
    farRmseMps: rms(s.far),
    worstMps: s.worst,
    msPerGrid: median(s.ms),
  });
  return { trackOffKm, linear: summary(result.linear), motion: summary(result.motion) };
}
