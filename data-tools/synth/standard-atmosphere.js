// @ts-check
// The U.S. Standard Atmosphere (1976) below 84 km, inverted to give height and
// temperature at a pressure: the background on which the vortex is laid.

/** Standard gravity, m s⁻². */
export const GRAVITY_MPS2 = 9.80665;

/** Gas constant of dry air, J kg⁻¹ K⁻¹ (R* / M of the 1976 standard). */
export const DRY_AIR_GAS_CONSTANT = 287.053;

const SEA_LEVEL_PRESSURE_HPA = 1013.25;
const SEA_LEVEL_TEMPERATURE_K = 288.15;

/** Layer bases: geopotential height, m, and lapse rate −dT/dz, K m⁻¹, above it. */
const LAYER_DEFINITIONS = [
  [0, 0.0065],
  [11_000, 0],
  [20_000, -0.001],
  [32_000, -0.0028],
  [47_000, 0],
  [51_000, 0.0028],
  [71_000, 0.002],
];

/**
 * Height of a level with base (zb, Tb, pb) and lapse rate L at pressure p.
 * @param {{ baseHeightM: number, baseTemperatureK: number, basePressureHpa: number, lapseKPerM: number }} layer
 * @param {number} pressureHpa
 */
function heightInLayerM(layer, pressureHpa) {
  const { baseHeightM, baseTemperatureK, basePressureHpa, lapseKPerM } = layer;
  if (lapseKPerM === 0) {
    return (
      baseHeightM + ((DRY_AIR_GAS_CONSTANT * baseTemperatureK) / GRAVITY_MPS2) * Math.log(basePressureHpa / pressureHpa)
    );
  }
  const exponent = (DRY_AIR_GAS_CONSTANT * lapseKPerM) / GRAVITY_MPS2;
  return baseHeightM + (baseTemperatureK / lapseKPerM) * (1 - Math.pow(pressureHpa / basePressureHpa, exponent));
}

/** Each layer's base temperature and pressure, chained upward from sea level (not typed by hand). */
const LAYERS = (() => {
  const layers = [];
  let baseTemperatureK = SEA_LEVEL_TEMPERATURE_K;
  let basePressureHpa = SEA_LEVEL_PRESSURE_HPA;
  for (let index = 0; index < LAYER_DEFINITIONS.length; index++) {
    const [baseHeightM, lapseKPerM] = LAYER_DEFINITIONS[index];
    layers.push({ baseHeightM, baseTemperatureK, basePressureHpa, lapseKPerM });
    const next = LAYER_DEFINITIONS[index + 1];
    if (!next) break;
    const depthM = next[0] - baseHeightM;
    const topTemperatureK = baseTemperatureK - lapseKPerM * depthM;
    basePressureHpa =
      lapseKPerM === 0
        ? basePressureHpa * Math.exp((-GRAVITY_MPS2 * depthM) / (DRY_AIR_GAS_CONSTANT * baseTemperatureK))
        : basePressureHpa *
          Math.pow(topTemperatureK / baseTemperatureK, GRAVITY_MPS2 / (DRY_AIR_GAS_CONSTANT * lapseKPerM));
    baseTemperatureK = topTemperatureK;
  }
  return layers;
})();

/** @param {number} pressureHpa */
function layerAt(pressureHpa) {
  let index = 0;
  while (index + 1 < LAYERS.length && pressureHpa < LAYERS[index + 1].basePressureHpa) index++;
  return LAYERS[index];
}

/**
 * Geopotential height of a pressure level in the standard atmosphere; below
 * sea level (p > 1013.25 hPa) the lowest layer is extended, as reanalyses do.
 * @example standardHeightM(500) // 5574
 * @param {number} pressureHpa > 0
 * @returns {number} geopotential height, m (geopotential / g₀)
 */
export function standardHeightM(pressureHpa) {
  return heightInLayerM(layerAt(pressureHpa), pressureHpa);
}

/**
 * Temperature of a pressure level in the standard atmosphere.
 * @example standardTemperatureK(500) // 251.9
 * @param {number} pressureHpa > 0
 * @returns {number} K
 */
export function standardTemperatureK(pressureHpa) {
  const layer = layerAt(pressureHpa);
  return layer.baseTemperatureK - layer.lapseKPerM * (heightInLayerM(layer, pressureHpa) - layer.baseHeightM);
}
