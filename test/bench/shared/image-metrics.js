// Image error against a reference, for the benchmarks: RMSE of RGB and SSIM of luminance, over the whole image or
// inside a mask. Plain functions over RGBA rows (Uint8Array), used in the page (no imports) and in Node.

/** Luminance (Rec. 601) of each pixel, 0–255. */
function luminance(rgba) {
  const out = new Float32Array(rgba.length / 4);
  for (let p = 0; p < out.length; p++) out[p] = 0.299 * rgba[4 * p] + 0.587 * rgba[4 * p + 1] + 0.114 * rgba[4 * p + 2];
  return out;
}

/**
 * Root mean square RGB difference (0–255) over the pixels where `mask` is set (all pixels without a mask).
 * @param {Uint8Array} image @param {Uint8Array} reference @param {Uint8Array} [mask] one byte per pixel
 */
export function rmse(image, reference, mask) {
  let sum = 0;
  let count = 0;
  for (let p = 0; p < image.length / 4; p++) {
    if (mask && !mask[p]) continue;
    for (let c = 0; c < 3; c++) {
      const d = image[4 * p + c] - reference[4 * p + c];
      sum += d * d;
    }
    count += 3;
  }
  return count === 0 ? 0 : Math.sqrt(sum / count);
}

/**
 * Mean SSIM (Wang et al. 2004) of luminance over 8×8 windows every 4 pixels, the constants of the paper
 * (K1 = 0.01, K2 = 0.03, L = 255); with a mask, over the windows whose centre is in it. 1 is identical.
 * @param {Uint8Array} image @param {Uint8Array} reference @param {number} width @param {number} height
 * @param {Uint8Array} [mask]
 */
export function ssim(image, reference, width, height, mask) {
  const a = luminance(image);
  const b = luminance(reference);
  const c1 = (0.01 * 255) ** 2;
  const c2 = (0.03 * 255) ** 2;
  const size = 8;
  let total = 0;
  let windows = 0;
  for (let y = 0; y + size <= height; y += 4) {
    for (let x = 0; x + size <= width; x += 4) {
      if (mask && !mask[(y + size / 2) * width + x + size / 2]) continue;
      let ma = 0;
      let mb = 0;
      for (let j = 0; j < size; j++) {
        for (let i = 0; i < size; i++) {
          ma += a[(y + j) * width + x + i];
          mb += b[(y + j) * width + x + i];
        }
      }
      const n = size * size;
      ma /= n;
      mb /= n;
      let va = 0;
      let vb = 0;
      let cov = 0;
      for (let j = 0; j < size; j++) {
        for (let i = 0; i < size; i++) {
          const da = a[(y + j) * width + x + i] - ma;
          const db = b[(y + j) * width + x + i] - mb;
          va += da * da;
          vb += db * db;
          cov += da * db;
        }
      }
      va /= n - 1;
      vb /= n - 1;
      cov /= n - 1;
      total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      windows++;
    }
  }
  return windows === 0 ? 1 : total / windows;
}

/** One byte per pixel: 1 where any RGB channel of `rgba` is above `level`. */
export function maskOf(rgba, level = 8) {
  const mask = new Uint8Array(rgba.length / 4);
  for (let p = 0; p < mask.length; p++) {
    mask[p] = rgba[4 * p] > level || rgba[4 * p + 1] > level || rgba[4 * p + 2] > level ? 1 : 0;
  }
  return mask;
}
