// @ts-check
// The JTWC best track of Super Typhoon Hato (2017) and the storm's position,
// intensity and motion at any instant, interpolated between the fixes.

const KNOT_MPS = 1852 / 3600;
/** Mean Earth radius, m, for the flat-earth distances near the storm. */
export const EARTH_RADIUS_M = 6_371_000;
const DEG = Math.PI / 180;

/**
 * Ratio of the 1-min 10 m surface wind to the gradient-level (about 900 hPa)
 * wind over open sea. JTWC reports surface winds, while Holland's profile is a
 * gradient wind; 0.8 is the marine reduction of Harper, Kepert and Ginger (2010,
 * WMO/TD-1555) and lies within the 0.7–0.9 that dropsondes give (Franklin et al. 2003).
 */
export const SURFACE_TO_GRADIENT_WIND_RATIO = 0.8;

/**
 * One best-track fix.
 * @typedef {object} TrackFix
 * @property {number} timeMs UTC, milliseconds since 1970
 * @property {number} latitudeDeg °N
 * @property {number} longitudeDeg °E
 * @property {number} maxWindMps JTWC 1-min sustained 10 m wind, m/s
 * @property {number} centralPressureHpa minimum sea-level pressure, hPa
 */

/**
 * The storm at one instant.
 * @typedef {TrackFix & { translationEastMps: number, translationNorthMps: number }} StormState
 */

/** [day of August 2017, hour UTC, lat °N, lon °E, 1-min wind kt, pressure hPa] from JTWC. */
const JTWC_HATO = [
  [20, 6, 19.8, 127.0, 20, 1007],
  [20, 12, 19.5, 126.5, 25, 1004],
  [20, 18, 19.6, 125.6, 30, 1000],
  [21, 0, 20.0, 125.0, 30, 1000],
  [21, 6, 20.4, 124.0, 35, 996],
  [21, 12, 20.1, 122.7, 45, 989],
  [21, 18, 20.0, 121.3, 45, 989],
  [22, 0, 20.1, 119.9, 50, 985],
  [22, 6, 20.4, 118.6, 60, 981],
  [22, 12, 20.6, 117.3, 75, 967],
  [22, 18, 21.0, 115.9, 80, 963],
  [23, 0, 21.5, 114.5, 90, 956],
  [23, 3, 21.9, 113.6, 100, 948],
  [23, 6, 22.2, 112.8, 85, 964],
  [23, 12, 22.7, 111.0, 60, 978],
  [23, 18, 23.3, 109.0, 45, 989],
  [24, 0, 23.5, 107.6, 35, 996],
  [24, 6, 23.8, 106.0, 30, 1000],
  [24, 12, 24.1, 104.2, 20, 1007],
];

/**
 * The best track of Hato, oldest fix first, winds converted from knots.
 * @type {readonly Readonly<TrackFix>[]}
 */
export const HATO_TRACK = Object.freeze(
  JTWC_HATO.map(([day, hour, latitudeDeg, longitudeDeg, windKt, centralPressureHpa]) =>
    Object.freeze({
      timeMs: Date.UTC(2017, 7, day, hour),
      latitudeDeg,
      longitudeDeg,
      maxWindMps: windKt * KNOT_MPS,
      centralPressureHpa,
    }),
  ),
);

/**
 * Storm motion at each fix, m/s. The derivative of the piecewise-linear track
 * jumps at every fix, which would make the motion-induced asymmetry jump in
 * time; a centred difference at each fix (one-sided at the ends), interpolated
 * linearly between fixes, keeps the motion continuous.
 * @type {readonly { eastMps: number, northMps: number }[]}
 */
const FIX_MOTION = HATO_TRACK.map((_, index) => {
  const before = HATO_TRACK[Math.max(index - 1, 0)];
  const after = HATO_TRACK[Math.min(index + 1, HATO_TRACK.length - 1)];
  const seconds = (after.timeMs - before.timeMs) / 1000;
  const meanLatitudeRad = ((before.latitudeDeg + after.latitudeDeg) / 2) * DEG;
  return {
    eastMps: ((after.longitudeDeg - before.longitudeDeg) * DEG * EARTH_RADIUS_M * Math.cos(meanLatitudeRad)) / seconds,
    northMps: ((after.latitudeDeg - before.latitudeDeg) * DEG * EARTH_RADIUS_M) / seconds,
  };
});

/**
 * The index of the fix that starts the segment holding `timeMs`
 * (0 … length − 2), by bisection.
 * @param {number} timeMs
 */
function segmentIndex(timeMs) {
  let low = 0;
  let high = HATO_TRACK.length - 1;
  while (high - low > 1) {
    const middle = (low + high) >> 1;
    if (HATO_TRACK[middle].timeMs <= timeMs) low = middle;
    else high = middle;
  }
  return low;
}

/**
 * Hato at any instant: latitude, longitude, maximum wind and central pressure
 * linear in time between fixes (the JTWC fixes are 3–6 h apart, short enough
 * for straight segments); motion as described at `FIX_MOTION`. Before the
 * first fix and after the last the storm is frozen at that fix, motion included,
 * so the result stays continuous.
 *
 * @example stormAtTime(Date.UTC(2017, 7, 23, 3)).maxWindMps // 51.44 (100 kt)
 * @param {number} timeMs UTC, milliseconds since 1970
 * @returns {StormState}
 */
export function stormAtTime(timeMs) {
  const first = HATO_TRACK[0].timeMs;
  const last = HATO_TRACK[HATO_TRACK.length - 1].timeMs;
  const clampedMs = Math.min(Math.max(timeMs, first), last);
  const index = segmentIndex(clampedMs);
  const from = HATO_TRACK[index];
  const to = HATO_TRACK[index + 1];
  const weight = (clampedMs - from.timeMs) / (to.timeMs - from.timeMs);
  /** @param {number} a @param {number} b */
  const mix = (a, b) => a + (b - a) * weight;
  return {
    timeMs,
    latitudeDeg: mix(from.latitudeDeg, to.latitudeDeg),
    longitudeDeg: mix(from.longitudeDeg, to.longitudeDeg),
    maxWindMps: mix(from.maxWindMps, to.maxWindMps),
    centralPressureHpa: mix(from.centralPressureHpa, to.centralPressureHpa),
    translationEastMps: mix(FIX_MOTION[index].eastMps, FIX_MOTION[index + 1].eastMps),
    translationNorthMps: mix(FIX_MOTION[index].northMps, FIX_MOTION[index + 1].northMps),
  };
}
