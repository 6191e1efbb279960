// @ts-check
// The synthetic Super Typhoon Hato (2017): a balanced, warm-core Holland vortex
// carried along the JTWC track, with a boundary layer, a secondary circulation
// and the standard atmosphere around it. A pure, cheap function of place,
// pressure level and time, so it is also the ground truth of accuracy tests.
import {
  AIR_DENSITY_KG_PER_M3,
  ENVIRONMENT_PRESSURE_HPA,
  coriolisPerS,
  hollandB,
  hollandPressureDepressionPa,
  hollandWindMps,
  willoughbyRadiusKm,
} from "./holland.js";
import { DRY_AIR_GAS_CONSTANT, GRAVITY_MPS2, standardHeightM, standardTemperatureK } from "./standard-atmosphere.js";
import { EARTH_RADIUS_M, SURFACE_TO_GRADIENT_WIND_RATIO, stormAtTime } from "./track.js";

const DEG = Math.PI / 180;
const KM_PER_DEG = (EARTH_RADIUS_M / 1000) * DEG;

/** Where the warm core has eroded the vortex completely, hPa (the storm's outflow layer top). */
const VORTEX_TOP_HPA = 150;
const LOG_VORTEX_DEPTH = Math.log(ENVIRONMENT_PRESSURE_HPA / VORTEX_TOP_HPA);

/** The boundary layer: friction reduces the wind below 900 hPa to 0.8× gradient at 1000 hPa … */
const GRADIENT_LEVEL_HPA = 900;
/** … and turns it inward by 22° at 1000 hPa, fading to 0° at 850 hPa (Zhang and Uhlhorn 2012 give 20–25°). */
const SURFACE_INFLOW_RAD = 22 * DEG;
const INFLOW_TOP_HPA = 850;

/** Upper-level outflow: peaks at 200 hPa, 300 km out, at 0.15 × the gradient-level maximum wind. */
const OUTFLOW_LEVEL_HPA = 200;
const OUTFLOW_LOG_WIDTH = 0.3;
const OUTFLOW_RADIUS_KM = 300;
const OUTFLOW_PER_MAX_WIND = 0.15;

/** The steering flow and motion asymmetry: 0.55 × storm motion turned 20° to the left (Lin and Chavas 2012). */
const MOTION_FRACTION = 0.55;
const MOTION_TURN_RAD = 20 * DEG;

/** Vertical motion: eyewall ascent of 0.08 Pa s⁻¹ per m/s of gradient-level Vm (−5 Pa s⁻¹ for Hato at peak). */
const OMEGA_PER_MAX_WIND = 0.08;
const EYEWALL_HALF_WIDTH = 0.5; // in units of Rm
const EYE_SUBSIDENCE_FRACTION = 0.3;
const EYE_RADIUS = 0.4; // in units of Rm
const OMEGA_TOP_HPA = 100;

/**
 * Everything about the storm that depends on time only.
 * @typedef {import("./track.js").StormState & import("./holland.js").HollandVortex & {
 *   gradientMaxWindMps: number, environmentEastMps: number, environmentNorthMps: number }} HatoStorm
 */

/**
 * The model's state at one point.
 * @typedef {object} HatoSample
 * @property {number} uMps eastward wind, m/s
 * @property {number} vMps northward wind, m/s
 * @property {number} speedMps horizontal wind speed, m/s
 * @property {number} omegaPaPerS vertical velocity in pressure coordinates, Pa/s (negative = ascent)
 * @property {number} wMps vertical velocity, m/s (positive = ascent)
 * @property {number} geopotentialM2PerS2 geopotential, m² s⁻²
 * @property {number} temperatureK air temperature, K
 */

/**
 * The storm's parameters at one instant: the track interpolated in time, the
 * JTWC surface wind raised to gradient level, Rm from Willoughby et al. (2006)
 * (Hato's track has no radius observations) and Holland's B.
 * @param {number} timeMs UTC, milliseconds since 1970
 * @returns {HatoStorm}
 */
export function hatoStormAt(timeMs) {
  const state = stormAtTime(timeMs);
  const gradientMaxWindMps = state.maxWindMps / SURFACE_TO_GRADIENT_WIND_RATIO;
  const pressureDeficitPa = (ENVIRONMENT_PRESSURE_HPA - state.centralPressureHpa) * 100;
  const cos = Math.cos(MOTION_TURN_RAD);
  const sin = Math.sin(MOTION_TURN_RAD);
  return {
    timeMs: state.timeMs,
    latitudeDeg: state.latitudeDeg,
    longitudeDeg: state.longitudeDeg,
    maxWindMps: state.maxWindMps,
    centralPressureHpa: state.centralPressureHpa,
    translationEastMps: state.translationEastMps,
    translationNorthMps: state.translationNorthMps,
    gradientMaxWindMps,
    pressureDeficitPa,
    radiusOfMaxWindKm: willoughbyRadiusKm(gradientMaxWindMps, state.latitudeDeg),
    b: hollandB(gradientMaxWindMps, pressureDeficitPa),
    coriolisPerS: coriolisPerS(state.latitudeDeg),
    environmentEastMps: MOTION_FRACTION * (cos * state.translationEastMps - sin * state.translationNorthMps),
    environmentNorthMps: MOTION_FRACTION * (sin * state.translationEastMps + cos * state.translationNorthMps),
  };
}

/** @param {number} x */
const smoothstep = (x) => (x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x));

/**
 * Height in the vortex, 0 at the environment pressure to 1 at its top, linear in ln p.
 * @param {number} pressureHpa
 */
function vortexHeight(pressureHpa) {
  const height = Math.log(ENVIRONMENT_PRESSURE_HPA / pressureHpa) / LOG_VORTEX_DEPTH;
  return Math.min(Math.max(height, 0), 1);
}

/**
 * The fraction of the surface pressure (height) depression left at vortex
 * height ζ: D = 1 − ζ + sin(2πζ)/2π. Hydrostatically that is a warm anomaly
 * ∝ sin²(πζ), peaking near 390 hPa as in observed warm cores; D(0) = 1 with zero
 * slope, so the boundary layer feels the full depression, and D = 0 at the top.
 * @param {number} height ζ
 */
const depressionFraction = (height) => 1 - height + Math.sin(2 * Math.PI * height) / (2 * Math.PI);

/**
 * The eyewall ring of ascent and the weaker subsidence of the eye, as the
 * radial shape of omega (−1 at Rm): x = r / Rm.
 * @param {number} x
 */
function omegaShape(x) {
  const ring = (x - 1) / EYEWALL_HALF_WIDTH;
  const eye = x / EYE_RADIUS;
  return -Math.exp(-ring * ring) + EYE_SUBSIDENCE_FRACTION * Math.exp(-eye * eye);
}

/**
 * Omega's vertical shape: zero at the environment pressure and at 100 hPa, largest mid-troposphere.
 * @param {number} pressureHpa
 */
function omegaProfile(pressureHpa) {
  if (pressureHpa >= ENVIRONMENT_PRESSURE_HPA || pressureHpa <= OMEGA_TOP_HPA) return 0;
  return Math.sin((Math.PI * (ENVIRONMENT_PRESSURE_HPA - pressureHpa)) / (ENVIRONMENT_PRESSURE_HPA - OMEGA_TOP_HPA));
}

/** Scratch for the vortex of one level, so a call allocates nothing for it. */
const levelVortex = { radiusOfMaxWindKm: 0, b: 0, pressureDeficitPa: 0, coriolisPerS: 0 };

/**
 * Radial (outward positive) and tangential (cyclonic positive) wind at one point.
 * The tangential wind is the gradient wind balancing the depression at that
 * level (Holland's profile with Δp scaled by D), so wind and geopotential agree
 * and the wind weakens upward with the warm core.
 * @param {HatoStorm} storm
 * @param {number} radiusKm
 * @param {number} pressureHpa
 * @param {number} depression D at this level
 */
function vortexWind(storm, radiusKm, pressureHpa, depression) {
  levelVortex.radiusOfMaxWindKm = storm.radiusOfMaxWindKm;
  levelVortex.b = storm.b;
  levelVortex.coriolisPerS = storm.coriolisPerS;
  levelVortex.pressureDeficitPa = storm.pressureDeficitPa * depression;
  const gradientMps = hollandWindMps(radiusKm, levelVortex);
  const friction = 1 - (1 - SURFACE_TO_GRADIENT_WIND_RATIO) * smoothstep((pressureHpa - GRADIENT_LEVEL_HPA) / 100);
  const inflowRad = SURFACE_INFLOW_RAD * smoothstep((pressureHpa - INFLOW_TOP_HPA) / (1000 - INFLOW_TOP_HPA));
  const speedMps = friction * gradientMps;
  const outflowLog = Math.log(pressureHpa / OUTFLOW_LEVEL_HPA) / OUTFLOW_LOG_WIDTH;
  const outflowRadius = radiusKm / OUTFLOW_RADIUS_KM;
  const outflowMps =
    OUTFLOW_PER_MAX_WIND *
    storm.gradientMaxWindMps *
    outflowRadius *
    Math.exp(1 - outflowRadius - outflowLog * outflowLog);
  return { radialMps: outflowMps - speedMps * Math.sin(inflowRad), tangentialMps: speedMps * Math.cos(inflowRad) };
}

/**
 * The model at one point of a storm from `hatoStormAt` (the fast path when many
 * points share a time). Distances are on a locally flat earth around the
 * centre (under 1 % off within 1000 km at these latitudes).
 * @param {HatoStorm} storm
 * @param {number} longitudeDeg °E
 * @param {number} latitudeDeg °N
 * @param {number} pressureHpa pressure level, hPa (> 0)
 * @returns {HatoSample}
 */
export function evaluateStorm(storm, longitudeDeg, latitudeDeg, pressureHpa) {
  const eastKm =
    (longitudeDeg - storm.longitudeDeg) * KM_PER_DEG * Math.cos(((latitudeDeg + storm.latitudeDeg) / 2) * DEG);
  const northKm = (latitudeDeg - storm.latitudeDeg) * KM_PER_DEG;
  const radiusKm = Math.hypot(eastKm, northKm);
  const height = vortexHeight(pressureHpa);
  const depression = depressionFraction(height);
  const { radialMps, tangentialMps } = vortexWind(storm, radiusKm, pressureHpa, depression);
  // Unit vectors: radial (east, north)/r, cyclonic (counter-clockwise in the north) (−north, east)/r.
  const cosAzimuth = radiusKm > 0 ? eastKm / radiusKm : 0;
  const sinAzimuth = radiusKm > 0 ? northKm / radiusKm : 0;
  const uMps = storm.environmentEastMps + radialMps * cosAzimuth - tangentialMps * sinAzimuth;
  const vMps = storm.environmentNorthMps + radialMps * sinAzimuth + tangentialMps * cosAzimuth;

  // Hydrostatic near the surface: the height depression is the pressure depression over ρ.
  const surfaceDepressionM2PerS2 = -hollandPressureDepressionPa(radiusKm, storm) / AIR_DENSITY_KG_PER_M3;
  const geopotentialM2PerS2 = GRAVITY_MPS2 * standardHeightM(pressureHpa) + surfaceDepressionM2PerS2 * depression;
  // T' = −(1/R) ∂Φ'/∂ln p with Φ' = Φ'_sfc D(ζ): the warm core that thins the vortex upward.
  const warmCore = Math.sin(Math.PI * height);
  const temperatureK =
    standardTemperatureK(pressureHpa) -
    (2 * surfaceDepressionM2PerS2 * warmCore * warmCore) / (DRY_AIR_GAS_CONSTANT * LOG_VORTEX_DEPTH);

  const omegaPaPerS =
    OMEGA_PER_MAX_WIND *
    storm.gradientMaxWindMps *
    omegaShape(radiusKm / storm.radiusOfMaxWindKm) *
    omegaProfile(pressureHpa);
  const airDensityKgPerM3 = (pressureHpa * 100) / (DRY_AIR_GAS_CONSTANT * temperatureK);
  return {
    uMps,
    vMps,
    speedMps: Math.hypot(uMps, vMps),
    omegaPaPerS,
    wMps: -omegaPaPerS / (airDensityKgPerM3 * GRAVITY_MPS2),
    geopotentialM2PerS2,
    temperatureK,
  };
}

/**
 * The synthetic Hato at one point and instant: a pure function, cheap enough
 * to call per grid cell (about a microsecond; `evaluateStorm` with one
 * `hatoStormAt` per time step skips the track look-up).
 * @example evaluateHato({ longitudeDeg: 113.6, latitudeDeg: 21.6, pressureHpa: 1000, timeMs: Date.UTC(2017, 7, 23, 3) }).speedMps
 * @param {{ longitudeDeg: number, latitudeDeg: number, pressureHpa: number, timeMs: number }} point
 * @returns {HatoSample}
 */
export function evaluateHato({ longitudeDeg, latitudeDeg, pressureHpa, timeMs }) {
  return evaluateStorm(hatoStormAt(timeMs), longitudeDeg, latitudeDeg, pressureHpa);
}
