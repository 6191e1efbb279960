// @ts-check
// Compares a rendered PNG with a case's golden image. Goldens change only when
// the tests run with --update (TYPHOON_UPDATE_GOLDEN=1); on a mismatch the
// actual image and a diff are written next to the golden for inspection.
import { existsSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import path from "node:path";
import pixelmatch from "pixelmatch";
import { PNG } from "pngjs";

export const UPDATE_GOLDEN = process.env.TYPHOON_UPDATE_GOLDEN === "1";

/**
 * The default tolerance (see docs/testing.md for how it was chosen):
 * `threshold` is pixelmatch's per-pixel colour distance (0–1, YIQ), and
 * `maxDiffRatio` the share of pixels allowed past it.
 */
export const DEFAULT_TOLERANCE = { threshold: 0.1, maxDiffRatio: 0.002 };

/** @param {string} dataUrl */
export function decodeDataUrl(dataUrl) {
  return PNG.sync.read(Buffer.from(dataUrl.replace(/^data:image\/png;base64,/, ""), "base64"));
}

/**
 * @param {PNG} actual
 * @param {PNG} expected
 * @param {{ threshold: number, maxDiffRatio: number }} tolerance
 */
export function diffImages(actual, expected, tolerance) {
  if (actual.width !== expected.width || actual.height !== expected.height) {
    return {
      ok: false,
      diffPixels: actual.width * actual.height,
      ratio: 1,
      diff: undefined,
      message: `size ${actual.width}×${actual.height} differs from the golden's ${expected.width}×${expected.height}`,
    };
  }
  const diff = new PNG({ width: actual.width, height: actual.height });
  const diffPixels = pixelmatch(actual.data, expected.data, diff.data, actual.width, actual.height, {
    threshold: tolerance.threshold,
  });
  const ratio = diffPixels / (actual.width * actual.height);
  return {
    ok: ratio <= tolerance.maxDiffRatio,
    diffPixels,
    ratio,
    diff,
    message: `${diffPixels} pixels (${(ratio * 100).toFixed(3)} %) differ past threshold ${tolerance.threshold}; allowed ${(tolerance.maxDiffRatio * 100).toFixed(3)} %`,
  };
}

/**
 * Checks `actual` against `<caseDir>/expected.png`, or writes it there in update mode.
 * @param {string} caseDir
 * @param {PNG} actual
 * @param {{ threshold: number, maxDiffRatio: number }} tolerance
 */
export function compareWithGolden(caseDir, actual, tolerance) {
  const expectedPath = path.join(caseDir, "expected.png");
  const actualPath = path.join(caseDir, "actual.png");
  const diffPath = path.join(caseDir, "diff.png");
  rmSync(actualPath, { force: true });
  rmSync(diffPath, { force: true });
  if (UPDATE_GOLDEN) {
    writeFileSync(expectedPath, PNG.sync.write(actual));
    return { ok: true, updated: true, message: `wrote ${expectedPath}` };
  }
  if (!existsSync(expectedPath)) {
    writeFileSync(actualPath, PNG.sync.write(actual));
    return {
      ok: false,
      updated: false,
      message: `no golden image at ${expectedPath}; run \`npm run test:render -- --update\` to create it (actual image: ${actualPath})`,
    };
  }
  const expected = PNG.sync.read(readFileSync(expectedPath));
  const result = diffImages(actual, expected, tolerance);
  if (!result.ok) {
    writeFileSync(actualPath, PNG.sync.write(actual));
    if (result.diff) writeFileSync(diffPath, PNG.sync.write(result.diff));
  }
  return {
    ok: result.ok,
    updated: false,
    ratio: result.ratio,
    message: `${path.relative(process.cwd(), caseDir)}: ${result.message}${result.ok ? "" : ` (see ${actualPath} and ${diffPath})`}`,
  };
}
