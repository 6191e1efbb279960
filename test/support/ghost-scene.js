// @ts-check
// The scene of the ghost of a moving eye (issue 18), shared by its render test (test/render/volume/ghost.test.js)
// and bench:temporal's GPU part (test/bench/temporal/gpu.js): the synthetic Hato near landfall seen from above, the
// volume's settings, and the image difference both report.

/** From above the eye at 03Z 23 Aug 2017. */
export const GHOST_CAMERA = { longitude: 113.6, latitude: 21.9, height: 1.6e6 };

/** Hardware trilinear, the wind speed from 0 to 40 m/s, nearly clear where calm and dense in the eyewall. */
export const GHOST_VOLUME = {
  interpolation: "trilinear",
  stepVoxels: 0.5,
  maximumSamples: 96,
  earlyTerminationAlpha: 0.98,
  valueRange: [0, 40],
  opacityStops: [
    { position: 0, opacity: 0.02 },
    { position: 1, opacity: 0.6 },
  ],
};

/** Mean over the pixels of two RGBA images of the worst RGB channel's difference (0–255). */
export function meanRgbDifference(/** @type {ArrayLike<number>} */ a, /** @type {ArrayLike<number>} */ b) {
  let sum = 0;
  for (let p = 0; p < a.length / 4; p++) {
    let worst = 0;
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(a[4 * p + c] - b[4 * p + c]));
    sum += worst;
  }
  return sum / (a.length / 4);
}
