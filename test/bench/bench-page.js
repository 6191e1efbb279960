// @ts-check
// Node side of a browser benchmark: a fresh page of the render harness (test/render/page.html, Cesium and the UMD
// build loaded), one exported function of a page module run with `spec`, and the page's problems turned into an
// error naming the benchmark.
import { existsSync } from "node:fs";
import { REPO_ROOT } from "../../examples/server.js";
import { openPage } from "../render/harness/browser.js";

/**
 * @param {{ browser: import("puppeteer-core").Browser, serverUrl: string, width: number, height: number,
 *   label: string, pageModule: string, exportName: string, spec: unknown }} run
 */
export async function runInBenchPage({ browser, serverUrl, width, height, label, pageModule, exportName, spec }) {
  if (!existsSync(`${REPO_ROOT}/dist/cesium-typhoon.umd.js`)) {
    throw new Error(`${label}: dist/cesium-typhoon.umd.js is missing: run npm run build first (npm run bench does)`);
  }
  const { page, problems } = await openPage(browser, `${serverUrl}/test/render/page.html`, { width, height });
  try {
    await page.waitForFunction("window.sceneRunnerReady === true", { timeout: 60_000 });
    const result = await page.evaluate(
      async (module, name, s) => (await import(module))[name](s),
      pageModule,
      exportName,
      /** @type {any} */ (spec),
    );
    if (problems.length > 0) throw new Error(`${label}: the page reported ${problems.join("; ")}`);
    return result;
  } finally {
    await page.close();
  }
}
