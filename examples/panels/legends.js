// The colour legends, with units: the volume's transfer function (redrawn when its variable or stops change)
// and the particles' speed ramp.
/* global CesiumTyphoon */

/**
 * @param {{ volume: any, particles: any }} layers
 * @returns {() => void} redraws the volume's legend from `layers.volume`
 */
export function showLegends(layers) {
  document.getElementById("particle-legend").append(
    CesiumTyphoon.createSpeedLegend(layers.particles.options.colorRamp, {
      widthPx: 220,
      heightPx: 30,
      // The data's own units; both legends format them for people (m s**-1 reads m s⁻¹).
      units: layers.particles.field.variables.u.units,
    }),
  );
  const canvas = document.getElementById("volume-legend");
  const label = document.getElementById("volume-legend-label");
  return () => {
    const { volume } = layers;
    const meta = volume.field.variables[volume.variable];
    label.textContent = `Volume: ${meta.longName}`;
    CesiumTyphoon.drawVolumeLegend(canvas, {
      table: volume.transferFunctionTable,
      valueRange: volume.valueRange,
      units: meta.units,
    });
  };
}
