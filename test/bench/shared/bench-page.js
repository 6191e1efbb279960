// @ts-check
// Node side of a browser benchmark: a fresh harness page (test/support/page/page.html, Cesium and the UMD build
// loaded), one exported function of a page module run with `spec`, and the page's problems turned into an error
// naming the benchmark.
import { existsSync } from "node:fs";
import { runInHarnessPage } from "../../support/harness.js";
import { REPO_ROOT } from "../../support/server.js";

/**
 * @param {{ browser: import("puppeteer-core").Browser, serverUrl: string, width: number, height: number,
 *   label: string, pageModule: string, exportName: string, spec: unknown }} run
 */
export async function runInBenchPage({ browser, serverUrl, width, height, label, pageModule, exportName, spec }) {
  if (!existsSync(`${REPO_ROOT}/dist/cesium-typhoon.umd.js`)) {
    throw new Error(`${label}: dist/cesium-typhoon.umd.js is missing: run npm run build first (npm run bench does)`);
  }
  const { result, problems } = await runInHarnessPage(browser, serverUrl, {
    width,
    height,
    module: pageModule,
    exportName,
    spec,
  });
  if (problems.length > 0) throw new Error(`${label}: the page reported ${problems.join("; ")}`);
  return result;
}
