// Transfer functions the volume panel offers: colour and opacity stops over [0, 1] of the value range, so each
// one suits any variable once its range is set (docs/volume.md, colorStops and opacityStops).
/* global CesiumTyphoon */

export const TRANSFER_FUNCTIONS = {
  // The library's default, after the paper: blue (calm, clear) through red (the eyewall, dense).
  paper: {
    label: "Paper (blue → red)",
    colorStops: CesiumTyphoon.VOLUME_DEFAULTS.colorStops,
    opacityStops: CesiumTyphoon.VOLUME_DEFAULTS.opacityStops,
  },
  // Only the strongest winds are opaque, so the eyewall stands out and the rest of the storm stays see-through.
  eyewall: {
    label: "Eyewall only",
    colorStops: [
      { position: 0, color: "#fde725" },
      { position: 0.7, color: "#f98e09" },
      { position: 1, color: "#bc3754" },
    ],
    opacityStops: [
      { position: 0, opacity: 0 },
      { position: 0.6, opacity: 0 },
      { position: 1, opacity: 0.5 },
    ],
  },
  // For signed variables (u, v, w): both signs opaque, zero clear, on a symmetric value range.
  diverging: {
    label: "Diverging (− blue, + red)",
    colorStops: [
      { position: 0, color: "#2166ac" },
      { position: 0.5, color: "#f7f7f7" },
      { position: 1, color: "#b2182b" },
    ],
    opacityStops: [
      { position: 0, opacity: 0.35 },
      { position: 0.4, opacity: 0.01 },
      { position: 0.5, opacity: 0 },
      { position: 0.6, opacity: 0.01 },
      { position: 1, opacity: 0.35 },
    ],
  },
};

/** The preset's name whose stops the volume has, or "paper" for stops set elsewhere. */
export function transferFunctionOf(volume) {
  const name = Object.keys(TRANSFER_FUNCTIONS).find((key) => TRANSFER_FUNCTIONS[key].colorStops === volume.colorStops);
  return name ?? "paper";
}
