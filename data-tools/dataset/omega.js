// @ts-check
// ERA5's vertical velocity is omega, dp/dt in Pa s-1, positive downwards. The
// volume and the particles need w in m s-1, positive upwards. Hydrostatic
// balance gives w ≈ −ω/(ρ g); without temperature in the file, ρ comes from
// the standard atmosphere at the level's pressure.
import { G0_MPS2, R_DRY, isaTemperatureK, pressureToHeightM } from "./vertical.js";

/** The provenance line of the conversion. */
export const OMEGA_CONVERSION =
  "w: omega (Pa s-1) to m s-1 as w = −ω/(ρ g), ρ from the standard atmosphere at each level";

/**
 * ISA air density at a pressure level: ρ = p / (R_d T_ISA(h(p))).
 * @param {number} pressureHpa
 * @returns {number} kg m-3
 */
export function isaDensityKgM3(pressureHpa) {
  return (pressureHpa * 100) / (R_DRY * isaTemperatureK(pressureToHeightM(pressureHpa)));
}

/**
 * Factor f with w = f × ω at a pressure level: f = −1/(ρ g).
 * @param {number} pressureHpa
 * @returns {number} (m s-1) per (Pa s-1)
 */
export function omegaToWFactor(pressureHpa) {
  return -1 / (isaDensityKgM3(pressureHpa) * G0_MPS2);
}

/**
 * Converts an omega slab to w in place.
 * @param {Float32Array} slab nx × ny × nz, level slowest
 * @param {number[]} pressuresHpa pressure of each of the slab's levels
 * @returns {Float32Array} the same array
 */
export function omegaToW(slab, pressuresHpa) {
  const cells = slab.length / pressuresHpa.length;
  pressuresHpa.forEach((pressureHpa, level) => {
    const factor = omegaToWFactor(pressureHpa);
    for (let index = level * cells; index < (level + 1) * cells; index++) slab[index] *= factor;
  });
  return slab;
}

/**
 * Whether units mean a pressure tendency (omega) rather than a velocity.
 * @param {string | undefined} units
 */
export function isPressureTendency(units) {
  return units !== undefined && /^(h?pa)\s*(s\*\*-1|s-1|\/s|s\^-1)$/i.test(units.trim());
}
