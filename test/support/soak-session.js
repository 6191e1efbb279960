// Node side of the soak run: one headless browser over the sample tiles runs test/support/page/soak.js, and the
// samples are summed up into what must stay flat. Used by test/browser/soak/soak.test.js (a short run in CI) and
// by `npm run soak` (test/bench/soak/run.js, the long run that writes docs/bench/soak.json).
import { launchBrowser } from "./browser.js";
import { openHarnessPage } from "./harness.js";
import { startTestServer } from "./server.js";
import { makeSampleTiles } from "./tiles.js";

const KINDS = ["Texture", "Framebuffer", "Buffer", "VertexArray", "Renderbuffer", "Program"];
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

/** Frames per page call. */
const CHUNK_FRAMES = 200;

/**
 * @param {{ frames: number, sampleEvery: number, changeEvery: number, remakeEvery: number,
 *   onProgress?: (frames: number) => void }} spec
 */
export async function runSoakSession(spec) {
  const { onProgress, ...pageSpec } = spec;
  const manifestUrl = await makeSampleTiles("fine", { resolution: "0.5" });
  const server = await startTestServer();
  const chromium = await launchBrowser();
  try {
    const { page, problems } = await openHarnessPage(chromium.browser, server.url, { width: 96, height: 72 });
    try {
      await page.evaluate(
        async (s) => (await import("/test/support/page/soak.js")).startSoak(s),
        /** @type {any} */ ({ ...pageSpec, manifestUrl }),
      );
      // In chunks: one evaluate call for thousands of frames would outlast the DevTools protocol's timeout.
      for (let done = 0; done < spec.frames;) {
        const chunk = Math.min(CHUNK_FRAMES, spec.frames - done);
        done = await page.evaluate((n) => /** @type {any} */ (window).soak.run(n), chunk);
        onProgress?.(done);
      }
      const result = await page.evaluate(() => /** @type {any} */ (window).soak.finish());
      return { ...result, problems: [...problems], summary: summarize(result.samples) };
    } finally {
      await page.close();
    }
  } finally {
    await chromium.close();
    await server.close();
  }
}

/**
 * What must stay flat, from the samples after the first fifth (warm-up: shaders, the first pairs of textures):
 * per kind of WebGL object its range and its growth (median of the last third − median of the first third), the
 * same growth for the JS heap, and the largest resident field bytes.
 */
export function summarize(samples) {
  const settled = samples.slice(Math.floor(samples.length / 5));
  const third = Math.max(1, Math.floor(settled.length / 3));
  const growth = (values) => median(values.slice(-third)) - median(values.slice(0, third));
  const live = Object.fromEntries(
    KINDS.map((kind) => {
      const values = settled.map((s) => s.live[kind]);
      return [kind, { min: Math.min(...values), max: Math.max(...values), growth: growth(values) }];
    }),
  );
  const heaps = settled.map((s) => s.heapBytes).filter((h) => h !== null);
  return {
    samples: settled.length,
    live,
    heapGrowthBytes: heaps.length > 0 ? growth(heaps) : null,
    heapMaxBytes: heaps.length > 0 ? Math.max(...heaps) : null,
    fieldMaxBytes: {
      gpu: Math.max(...settled.map((s) => s.field.gpu)),
      cpu: Math.max(...settled.map((s) => s.field.cpu)),
    },
  };
}
