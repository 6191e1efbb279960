// @ts-check
// The storm's centre found in the gridded wind, one time step at a time (`typhoon-tiles build --track auto`), in two
// stages. First a guess: the centroid of the ring of strongest wind (the method bench:temporal measured,
// docs/accuracy.md). The eye itself is no use on a 0.25° grid: it is about one cell wide, so its weakest grid point
// jumps between cells, and the calm outside the storm is often weaker still. The ring leans to the storm's stronger
// side (the side where its motion adds to its spin), 35–55 km off for Hato while it was weak. Then the circulation's
// centre: within a disk around the guess the mean wind is taken as the environment's (the vortex's own wind
// averages out around it) and removed, and the point is found that the remaining winds turn around, the one from
// which every radius is most nearly perpendicular to the wind (least squares, weighted by the wind's speed; a
// constant inflow angle turns every line alike and moves nothing). Repeated with the disk moved to the new centre.

/** Points within this distance of the strongest wind make up its ring (about five radii of maximum wind). */
export const RING_SEARCH_KM = 150;

/** A point is in the ring above this share of the strongest wind. */
export const RING_FRACTION = 0.7;

/** Below this strongest wind, m/s, no storm is found at the step (a tropical depression's winds at most). */
export const DEFAULT_MINIMUM_WIND_MPS = 17;

/** The disk the circulation's centre is fitted in, km around the last estimate. */
export const CIRCULATION_RADIUS_KM = 300;

/** Fits of the circulation's centre, each in a disk around the last. */
const CIRCULATION_ITERATIONS = 4;

/** A fit that moves the centre farther than this from the ring's centroid is not trusted (the ring's is kept). */
const LARGEST_REFINEMENT_KM = 150;

/** How far the storm may move between steps, m/s, on top of {@link RING_SEARCH_KM}: a fast typhoon moves 15 m/s. */
const FASTEST_MOTION_MPS = 25;

const KM_PER_DEGREE = 111.195;

/**
 * @typedef {object} FoundCentre
 * @property {number} longitude degrees east, in the grid's longitudes (may run past 180)
 * @property {number} latitude degrees north
 * @property {number} peakWindMps the strongest wind the ring was built around
 * @property {number} ringPoints grid points in the ring (a handful means a storm too small for the grid)
 * @property {"circulation" | "ring"} method the circulation's centre, or the ring's centroid where the fit failed
 */

/**
 * @typedef {object} FinderGrid
 * @property {{ start: number, step: number, count: number }} longitude
 * @property {{ start: number, step: number, count: number }} latitude
 */

/**
 * One level of the wind at one time: nx × ny values each, x + nx × y, y from the south, NaN missing.
 * @typedef {{ u: ArrayLike<number>, v: ArrayLike<number>, speed: ArrayLike<number> }} WindLevel
 */

/**
 * Finds the storm's centre at each time step, in time order: `next(wind, timeMs)` takes one level of the wind and
 * returns the centre, or null where the strongest wind is under `minimumWindMps`. After a first centre, each step searches only as far from the last
 * one as the storm can have moved, so a stronger system elsewhere in the domain is not taken for it.
 * @param {FinderGrid} grid
 * @param {{ minimumWindMps?: number }} [options]
 */
export function createCentreFinder(grid, options = {}) {
  const minimumWindMps = options.minimumWindMps ?? DEFAULT_MINIMUM_WIND_MPS;
  const nx = grid.longitude.count;
  const ny = grid.latitude.count;
  const lonOf = (/** @type {number} */ i) => grid.longitude.start + grid.longitude.step * i;
  const latOf = (/** @type {number} */ j) => grid.latitude.start + grid.latitude.step * j;
  /** @type {{ longitude: number, latitude: number, timeMs: number } | undefined} */
  let last;

  /** Distance in km between a grid point and (longitude, latitude), flat near the storm. */
  const distanceKm = (
    /** @type {number} */ i,
    /** @type {number} */ j,
    /** @type {number} */ lon,
    /** @type {number} */ lat,
  ) => {
    const east = (lonOf(i) - lon) * Math.cos((lat * Math.PI) / 180);
    return KM_PER_DEGREE * Math.hypot(east, latOf(j) - lat);
  };

  /**
   * The circulation's centre, fitted from (longitude, latitude), or undefined where the fit is degenerate.
   * @param {WindLevel} wind
   * @param {number} longitude
   * @param {number} latitude
   */
  function circulationCentre(wind, longitude, latitude) {
    let [lon, lat] = [longitude, latitude];
    for (let iteration = 0; iteration < CIRCULATION_ITERATIONS; iteration++) {
      const cosLat = Math.cos((lat * Math.PI) / 180);
      const reachI = Math.ceil(CIRCULATION_RADIUS_KM / (KM_PER_DEGREE * grid.longitude.step * cosLat));
      const reachJ = Math.ceil(CIRCULATION_RADIUS_KM / (KM_PER_DEGREE * grid.latitude.step));
      const ci = Math.round((lon - grid.longitude.start) / grid.longitude.step);
      const cj = Math.round((lat - grid.latitude.start) / grid.latitude.step);
      /** @type {number[]} */
      const disk = [];
      let meanU = 0;
      let meanV = 0;
      for (let j = Math.max(0, cj - reachJ); j <= Math.min(ny - 1, cj + reachJ); j++) {
        for (let i = Math.max(0, ci - reachI); i <= Math.min(nx - 1, ci + reachI); i++) {
          const n = i + nx * j;
          if (
            distanceKm(i, j, lon, lat) > CIRCULATION_RADIUS_KM ||
            !(Number.isFinite(wind.u[n]) && Number.isFinite(wind.v[n]))
          )
            continue;
          disk.push(n);
          meanU += wind.u[n];
          meanV += wind.v[n];
        }
      }
      if (disk.length < 9) return undefined;
      meanU /= disk.length;
      meanV /= disk.length;
      // Minimise Σ |w| (d · (p − c))² over c, d the unit wind without the environment's, p in km east and north.
      let [a, b, c, r1, r2] = [0, 0, 0, 0, 0];
      for (const n of disk) {
        const du = wind.u[n] - meanU;
        const dv = wind.v[n] - meanV;
        const length = Math.hypot(du, dv);
        if (length === 0) continue;
        const [dx, dy] = [du / length, dv / length];
        const x = lonOf(n % nx) * cosLat;
        const y = latOf(Math.floor(n / nx));
        const along = dx * x + dy * y;
        a += length * dx * dx;
        b += length * dx * dy;
        c += length * dy * dy;
        r1 += length * dx * along;
        r2 += length * dy * along;
      }
      const determinant = a * c - b * b;
      if (!(Math.abs(determinant) > 1e-9 * (a * c))) return undefined;
      lon = (c * r1 - b * r2) / determinant / cosLat;
      lat = (a * r2 - b * r1) / determinant;
      if (!Number.isFinite(lon) || !Number.isFinite(lat)) return undefined;
    }
    return { longitude: lon, latitude: lat };
  }

  /**
   * @param {WindLevel} wind
   * @param {number} timeMs
   * @returns {FoundCentre | null}
   */
  function next(wind, timeMs) {
    const speed = wind.speed;
    for (const name of /** @type {const} */ (["u", "v", "speed"])) {
      if (wind[name].length !== nx * ny) {
        throw new RangeError(`track finder: a level of ${name} of ${wind[name].length} values, expected ${nx} × ${ny}`);
      }
    }
    const reachKm =
      last === undefined ? Infinity : RING_SEARCH_KM + (FASTEST_MOTION_MPS * Math.abs(timeMs - last.timeMs)) / 1e6;
    let peak = -1;
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const value = speed[i + nx * j];
        if (!(value > (peak < 0 ? -Infinity : speed[peak]))) continue;
        if (last !== undefined && distanceKm(i, j, last.longitude, last.latitude) > reachKm) continue;
        peak = i + nx * j;
      }
    }
    if (peak < 0 || !(speed[peak] >= minimumWindMps)) return null;
    const peakWind = speed[peak];
    const [pi, pj] = [peak % nx, Math.floor(peak / nx)];
    const [peakLon, peakLat] = [lonOf(pi), latOf(pj)];
    const reachI = Math.ceil(
      RING_SEARCH_KM / (KM_PER_DEGREE * grid.longitude.step * Math.cos((peakLat * Math.PI) / 180)),
    );
    const reachJ = Math.ceil(RING_SEARCH_KM / (KM_PER_DEGREE * grid.latitude.step));
    const floor = RING_FRACTION * peakWind;
    let sum = 0;
    let x = 0;
    let y = 0;
    let ringPoints = 0;
    for (let j = Math.max(0, pj - reachJ); j <= Math.min(ny - 1, pj + reachJ); j++) {
      for (let i = Math.max(0, pi - reachI); i <= Math.min(nx - 1, pi + reachI); i++) {
        if (distanceKm(i, j, peakLon, peakLat) > RING_SEARCH_KM) continue;
        const weight = speed[i + nx * j] - floor;
        if (!(weight > 0)) continue;
        sum += weight;
        x += weight * i;
        y += weight * j;
        ringPoints++;
      }
    }
    const [ringLon, ringLat] = [lonOf(x / sum), latOf(y / sum)];
    const fitted = circulationCentre(wind, ringLon, ringLat);
    const trusted =
      fitted !== undefined &&
      KM_PER_DEGREE *
        Math.hypot((fitted.longitude - ringLon) * Math.cos((ringLat * Math.PI) / 180), fitted.latitude - ringLat) <=
        LARGEST_REFINEMENT_KM;
    /** @type {FoundCentre} */
    const centre = trusted
      ? { ...fitted, peakWindMps: peakWind, ringPoints, method: "circulation" }
      : { longitude: ringLon, latitude: ringLat, peakWindMps: peakWind, ringPoints, method: "ring" };
    last = { longitude: centre.longitude, latitude: centre.latitude, timeMs };
    return centre;
  }

  return { next };
}
