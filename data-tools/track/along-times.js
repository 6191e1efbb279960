// @ts-check
// A track at the tile set's times: a best track's fixes interpolated, or the centres found per step, as the
// manifest's optional `track` (docs/tiles.md).

/**
 * One point of the manifest's track, at one time of the tile set.
 * @typedef {object} TrackPoint
 * @property {number} longitude degrees east, in the grid's longitude range (may run past 180)
 * @property {number} latitude degrees north
 * @property {number} [maxWindMps] the agency's maximum sustained wind, or the strongest gridded wind for a found track
 * @property {number} [pressureHpa] minimum central pressure (best tracks that give it)
 * @property {number} [ringPoints] for a found track: grid points in the ring of strongest wind it was found from
 */

/**
 * The manifest's `track`: where it came from and one point per time, null where there is none.
 * @typedef {{ source: string, points: (TrackPoint | null)[] }} ManifestTrack
 */

/** A longitude moved by whole turns into [west, west + 360) (unchanged, to the bit, when it is already there). */
function intoRange(/** @type {number} */ longitude, /** @type {number} */ west) {
  let result = longitude;
  while (result < west) result += 360;
  while (result >= west + 360) result -= 360;
  return result;
}

/**
 * The track at each of `timesMs`: linear in time between the two fixes around it (longitude unwrapped between
 * them, so a track across the antimeridian passes through it), put in the grid's longitude range; null before the
 * first fix and after the last (a track is not extrapolated) and where the point lies outside the grid's
 * `bounds` (a centre outside the data shifts nothing meaningful).
 * @param {readonly import("./best-track.js").TrackFix[]} fixes oldest first
 * @param {readonly number[]} timesMs
 * @param {{ west: number, east: number, south: number, north: number }} bounds the grid's, degrees
 * @returns {(TrackPoint | null)[]}
 */
export function trackAtTimes(fixes, timesMs, bounds) {
  return timesMs.map((timeMs) => {
    const after = fixes.findIndex((fix) => fix.timeMs >= timeMs);
    if (after < 0 || (after === 0 && fixes[0].timeMs !== timeMs)) return null;
    const b = fixes[after];
    const a = b.timeMs === timeMs ? b : fixes[after - 1];
    const f = b === a ? 0 : (timeMs - a.timeMs) / (b.timeMs - a.timeMs);
    const lonA = a.longitudeDeg;
    const lonB = lonA + ((((b.longitudeDeg - lonA + 180) % 360) + 360) % 360) - 180;
    const longitude = intoRange(lonA + f * (lonB - lonA), bounds.west);
    const latitude = a.latitudeDeg + f * (b.latitudeDeg - a.latitudeDeg);
    if (longitude > bounds.east || latitude < bounds.south || latitude > bounds.north) return null;
    /** @type {TrackPoint} */
    const point = { longitude, latitude };
    if (a.maxWindMps !== undefined && b.maxWindMps !== undefined) {
      point.maxWindMps = a.maxWindMps + f * (b.maxWindMps - a.maxWindMps);
    }
    if (a.pressureHpa !== undefined && b.pressureHpa !== undefined) {
      point.pressureHpa = a.pressureHpa + f * (b.pressureHpa - a.pressureHpa);
    }
    return point;
  });
}
