// @ts-check
// Node side of a browser test or benchmark: the test server and one headless browser, and the harness page
// (test/support/page/page.html: Cesium and the UMD build loaded, then the scene runner) opened fresh for each run
// of a page module. What went wrong on the page (errors, failed requests) comes back with the result.
import { launchBrowser, openPage } from "./browser.js";
import { startTestServer } from "./server.js";

/** The harness page's URL path under the test server. */
export const HARNESS_PAGE = "/test/support/page/page.html";

/**
 * Opens the harness page and waits until its modules have loaded.
 * @param {import("puppeteer-core").Browser} browser
 * @param {string} serverUrl
 * @param {{ width: number, height: number }} viewport
 */
export async function openHarnessPage(browser, serverUrl, viewport) {
  const opened = await openPage(browser, `${serverUrl}${HARNESS_PAGE}`, viewport);
  await opened.page.waitForFunction("window.sceneRunnerReady === true");
  return opened;
}

/**
 * Runs `exportName` of the page module `module` (a URL path) with `spec` in a fresh harness page.
 * @param {import("puppeteer-core").Browser} browser
 * @param {string} serverUrl
 * @param {{ width: number, height: number, module: string, exportName: string, spec?: unknown }} run
 * @returns {Promise<{ result: any, problems: string[] }>}
 */
export async function runInHarnessPage(browser, serverUrl, { width, height, module, exportName, spec }) {
  const { page, problems } = await openHarnessPage(browser, serverUrl, { width, height });
  try {
    const result = await page.evaluate(
      async (m, name, s) => (await import(m))[name](s),
      module,
      exportName,
      /** @type {any} */ (spec),
    );
    return { result, problems: [...problems] };
  } finally {
    await page.close();
  }
}

/** The test server and a browser for one test file; `run` is runInHarnessPage on them. */
export async function openHarness() {
  const server = await startTestServer();
  const chromium = await launchBrowser();
  return {
    server,
    browser: chromium.browser,
    /** @param {{ width: number, height: number, module: string, exportName: string, spec?: unknown }} run */
    run: (run) => runInHarnessPage(chromium.browser, server.url, run),
    async close() {
      await chromium.close();
      await server.close();
    },
  };
}
