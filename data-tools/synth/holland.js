// @ts-check
// The Holland (1980) gradient-wind vortex and the parameters it needs: the
// radius of maximum wind (Willoughby et al. 2006), the shape parameter B and
// the Coriolis parameter.

/** Air density of Holland's formula, kg m⁻³ (near-surface tropical air). */
export const AIR_DENSITY_KG_PER_M3 = 1.15;

/**
 * Pressure of the storm's environment, hPa. 1010 hPa is the outer closed
 * isobar typical of the South China Sea in August, and the weakest fixes of
 * Hato (1007 hPa) must still have a positive deficit.
 */
export const ENVIRONMENT_PRESSURE_HPA = 1010;

/** Earth's rotation rate, rad s⁻¹ (sidereal day). */
export const EARTH_ROTATION_RAD_PER_S = 7.2921e-5;

/** Holland B is held to the range seen in observed storms (Holland 1980; Vickery and Wadhera 2008). */
const MIN_B = 1;
const MAX_B = 2.5;

/**
 * The vortex parameters of Holland's profile.
 * @typedef {object} HollandVortex
 * @property {number} radiusOfMaxWindKm Rm, km
 * @property {number} b Holland's shape parameter B, dimensionless
 * @property {number} pressureDeficitPa Δp = p_env − p_c, Pa (≥ 0)
 * @property {number} coriolisPerS f at the storm centre, s⁻¹
 */

/**
 * Coriolis parameter f = 2Ω sin φ.
 * @param {number} latitudeDeg
 * @returns {number} s⁻¹, positive in the northern hemisphere
 */
export function coriolisPerS(latitudeDeg) {
  return 2 * EARTH_ROTATION_RAD_PER_S * Math.sin((latitudeDeg * Math.PI) / 180);
}

/**
 * Radius of maximum wind from Willoughby, Darling and Rahn (2006, eq. 7a):
 * Rm = 46.4 exp(−0.0155 Vm + 0.0169 |φ|) km, for storms with no observed Rm.
 * Their Vm is the flight-level (gradient-level) maximum wind.
 * @example willoughbyRadiusKm(50, 20) // 29.97
 * @param {number} maxWindMps Vm, m/s
 * @param {number} latitudeDeg φ
 * @returns {number} km
 */
export function willoughbyRadiusKm(maxWindMps, latitudeDeg) {
  return 46.4 * Math.exp(-0.0155 * maxWindMps + 0.0169 * Math.abs(latitudeDeg));
}

/**
 * Holland's B from V(Rm) ≈ Vm in the cyclostrophic limit: B = ρ e Vm² / Δp,
 * clamped to [1, 2.5] so that weak or badly matched fixes keep a realistic
 * profile (the clamp is where V(Rm) departs from Vm).
 * @param {number} maxWindMps gradient-level Vm, m/s
 * @param {number} pressureDeficitPa Δp, Pa (> 0)
 */
export function hollandB(maxWindMps, pressureDeficitPa) {
  const b = (AIR_DENSITY_KG_PER_M3 * Math.E * maxWindMps * maxWindMps) / pressureDeficitPa;
  return Math.min(Math.max(b, MIN_B), MAX_B);
}

/**
 * The gradient wind of Holland (1980):
 * V(r) = sqrt((B/ρ)(Rm/r)^B Δp e^(−(Rm/r)^B) + (rf/2)²) − rf/2.
 * @example hollandWindMps(30, { radiusOfMaxWindKm: 30, b: 1.5, pressureDeficitPa: 5000, coriolisPerS: 5e-5 }) // 48.24
 * @param {number} radiusKm distance from the centre, km (≥ 0)
 * @param {HollandVortex} vortex
 * @returns {number} tangential wind speed, m/s (0 at the centre)
 */
export function hollandWindMps(radiusKm, vortex) {
  if (radiusKm <= 0) return 0;
  const scaled = Math.pow(vortex.radiusOfMaxWindKm / radiusKm, vortex.b);
  const halfRf = (radiusKm * 1000 * vortex.coriolisPerS) / 2;
  const cyclostrophic = (vortex.b / AIR_DENSITY_KG_PER_M3) * scaled * vortex.pressureDeficitPa * Math.exp(-scaled);
  return Math.sqrt(cyclostrophic + halfRf * halfRf) - halfRf;
}

/**
 * How far below the environment the pressure is at radius r:
 * Δp (1 − e^(−(Rm/r)^B)), the profile from which Holland's wind is the
 * gradient-wind balance. Δp at the centre, → 0 far away.
 * @param {number} radiusKm km (≥ 0)
 * @param {HollandVortex} vortex
 * @returns {number} Pa (≥ 0)
 */
export function hollandPressureDepressionPa(radiusKm, vortex) {
  if (radiusKm <= 0) return vortex.pressureDeficitPa;
  const scaled = Math.pow(vortex.radiusOfMaxWindKm / radiusKm, vortex.b);
  return vortex.pressureDeficitPa * -Math.expm1(-scaled);
}
