// Analytic wind fields for the particle tracking tests, loadable both in Node (to write their tile sets with
// writeTileSet) and in the browser page (as the CPU twin's sampler). Each flow gives the wind in m/s at
// (lon°, lat°, height m, seconds since its first time), linear in time between its time steps, as the field
// blends them (Eq. 13).
const R = 6371000;
const RAD = Math.PI / 180;

/** Solid-body rotation about (120°E, 20°N): circles of constant radius in X = Δλ·cos φc, Y = Δφ. */
const OMEGA = (2 * Math.PI) / (48 * 3600);
const ROT_LON = 120;
const ROT_LAT = 20;

/** The moving flow's storm centres at its three steps. */
const MOVING_TRACK = [
  [118, 19],
  [120, 19],
  [120, 21],
];

/** The moving flow at step k: a rotation about that step's centre. */
function movingStepWind(k, lon, lat, _h, out) {
  const rate = [2, 6, 2][k];
  const [x, y] = MOVING_TRACK[k];
  out[0] = -rate * (lat - y);
  out[1] = rate * (lon - x);
  out[2] = 0;
}

/** @type {Record<string, any>} */
export const FLOWS = {
  rotation: {
    grid: { lon: [110, 0.25, 81], lat: [10, 0.25, 81] },
    heights: [500, 1500],
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"],
    camera: { longitude: 120, latitude: 20, height: 6.0e6 },
    center: [ROT_LON, ROT_LAT],
    omega: OMEGA,
    wind(lon, lat, _h, _t, out) {
      out[0] = (-OMEGA * R * Math.cos(lat * RAD) * (lat - ROT_LAT) * RAD) / Math.cos(ROT_LAT * RAD);
      out[1] = OMEGA * R * (lon - ROT_LON) * RAD * Math.cos(ROT_LAT * RAD);
      out[2] = 0;
    },
  },
  antimeridian: {
    // 170°E to 200°E (160°W): the domain crosses the antimeridian.
    grid: { lon: [170, 0.25, 121], lat: [10, 0.25, 41] },
    heights: [1000],
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"],
    camera: { longitude: 185, latitude: 15, height: 5.0e6 },
    wind(_lon, _lat, _h, _t, out) {
      out[0] = 20;
      out[1] = 0;
      out[2] = 0;
    },
  },
  pole: {
    // All longitudes (2° cells), 80°N to 89.75°N: particles run north-east into the last cells before the pole.
    grid: { lon: [0, 2, 180], lat: [80, 0.25, 40] },
    heights: [1000],
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"],
    camera: { longitude: 0, latitude: 90, height: 4.0e6 },
    wind(_lon, _lat, _h, _t, out) {
      out[0] = 10;
      out[1] = 5;
      out[2] = 0;
    },
  },
  rising: {
    // A steady updraft of 0.05 m/s under a weak eastward wind: with verticalMotion particles climb w·t.
    grid: { lon: [110, 0.25, 41], lat: [10, 0.25, 41] },
    heights: [500, 1500, 3000],
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"],
    camera: { longitude: 115, latitude: 15, height: 4.0e6 },
    withW: true,
    wind(_lon, _lat, _h, _t, out) {
      out[0] = 2;
      out[1] = 0;
      out[2] = 0.05;
    },
  },
  unsteady: {
    // Eastward at the first step, northward at the second, 6 h later: pathlines and streamlines part ways.
    grid: { lon: [110, 0.25, 81], lat: [10, 0.25, 81] },
    heights: [1000],
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"],
    camera: { longitude: 120, latitude: 20, height: 6.0e6 },
    wind(_lon, _lat, _h, t, out) {
      const s = Math.min(1, Math.max(0, t / 21600));
      out[0] = 20 * (1 - s);
      out[1] = 20 * s;
      out[2] = 0;
    },
  },
  turning: {
    // Three steps 6 h apart: eastward, northward, westward. A pathline through 12 h crosses the change of time-step
    // pair at 6 h, where the field's blend moves from steps (0, 1) to (1, 2).
    grid: { lon: [110, 0.25, 81], lat: [10, 0.25, 81] },
    heights: [1000],
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z", "2017-08-22T12:00:00Z"],
    camera: { longitude: 120, latitude: 20, height: 6.0e6 },
    wind(_lon, _lat, _h, t, out) {
      const s = Math.min(2, Math.max(0, t / 21600));
      out[0] = s <= 1 ? 20 * (1 - s) : -20 * (s - 1);
      out[1] = s <= 1 ? 20 * s : 20 * (2 - s);
      out[2] = 0;
    },
  },
  moving: {
    // Three steps 6 h apart, each a rotation about the storm's centre at that step (the flow's `track`: 2° east, then
    // 2° north) at 2, 6 and 2 m/s per degree from it. Linear in longitude and latitude, so the tiles' trilinear
    // reads are exact wherever a blend reads them. "motion" blending turns the particles about the moving centre;
    // "linear" blends two rotations about different centres: the two pathlines part by tenths of a degree.
    grid: { lon: [110, 0.25, 81], lat: [10, 0.25, 81] },
    heights: [1000],
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z", "2017-08-22T12:00:00Z"],
    camera: { longitude: 120, latitude: 20, height: 6.0e6 },
    track: MOVING_TRACK,
    stepWind: movingStepWind,
    wind(lon, lat, h, t, out) {
      linearBlendOf(movingStepWind, 3, lon, lat, h, t, out);
    },
  },
};

/** Step winds (`stepWind`, steps 6 h apart) blended linearly in time between the steps (Eq. 13), clamped at the ends. */
function linearBlendOf(stepWind, stepCount, lon, lat, h, t, out) {
  const s = Math.min(stepCount - 1, Math.max(0, t / 21600));
  const k = Math.min(stepCount - 2, Math.floor(s));
  const f = s - k;
  const later = new Float64Array(3);
  stepWind(k, lon, lat, h, out);
  stepWind(k + 1, lon, lat, h, later);
  for (let c = 0; c < 3; c++) out[c] += (later[c] - out[c]) * f;
}

/** The flow's track as a tile set carries it (manifest `track`), or undefined for a flow without one. */
export function trackOf(flow) {
  if (flow.track === undefined) return undefined;
  return { source: "analytic", points: flow.track.map(([longitude, latitude]) => ({ longitude, latitude })) };
}

/** The flow's grid as a tile-format grid. */
export function gridOf(flow) {
  const axis = ([start, step, count]) => ({ start, step, count });
  return {
    longitude: axis(flow.grid.lon),
    latitude: axis(flow.grid.lat),
    heights: flow.heights,
    vertical: { name: "height", units: "m", values: flow.heights, heightSource: "height" },
  };
}

/** The flow's domain: outer cell edges and the height range, as the field reports it. */
export function domainOf(flow) {
  const [lon0, dLon, nLon] = flow.grid.lon;
  const [lat0, dLat, nLat] = flow.grid.lat;
  return {
    west: lon0 - dLon / 2,
    east: lon0 + (nLon - 0.5) * dLon,
    south: lat0 - dLat / 2,
    north: lat0 + (nLat - 0.5) * dLat,
    minimumHeightM: flow.heights[0],
    maximumHeightM: flow.heights[flow.heights.length - 1],
  };
}

/** One slab (variable at a time index) for writeTileSet: index x + nx·(y + ny·z). */
export function slabOf(flow, variable, timeIndex) {
  const [lon0, dLon, nx] = flow.grid.lon;
  const [lat0, dLat, ny] = flow.grid.lat;
  const nz = flow.heights.length;
  const t = (Date.parse(flow.times[timeIndex]) - Date.parse(flow.times[0])) / 1000;
  const component = { u: 0, v: 1, w: 2 }[variable];
  const out = new Float64Array(3);
  const slab = new Float32Array(nx * ny * nz);
  for (let z = 0; z < nz; z++)
    for (let y = 0; y < ny; y++)
      for (let x = 0; x < nx; x++) {
        flow.wind(lon0 + x * dLon, lat0 + y * dLat, flow.heights[z], t, out);
        slab[x + nx * (y + ny * z)] = out[component];
      }
  return slab;
}
