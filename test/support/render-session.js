// @ts-check
// One render session of the golden-image suites: the test server and one headless browser, shared by the cases of
// a test file, and the cases of a feature (test/render/<feature>/cases/<case>/scene.json).
import { readdirSync, readFileSync, statSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { launchBrowser } from "./browser.js";
import { decodeDataUrl } from "./compare.js";
import { openHarnessPage } from "./harness.js";
import { startTestServer } from "./server.js";

export const RENDER_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../render");

/**
 * Every case folder under test/render/<feature>/cases/ that holds a scene.json.
 * @param {string} feature
 */
export function listCases(feature) {
  const casesDir = path.join(RENDER_ROOT, feature, "cases");
  return readdirSync(casesDir)
    .map((name) => path.join(casesDir, name))
    .filter((dir) => statSync(dir).isDirectory() && statSync(path.join(dir, "scene.json"), { throwIfNoEntry: false }))
    .map((dir) => ({
      name: path.basename(dir),
      dir,
      spec: JSON.parse(readFileSync(path.join(dir, "scene.json"), "utf8")),
    }));
}

export async function openSession() {
  const server = await startTestServer();
  const { browser, close: closeBrowser } = await launchBrowser();
  return {
    /**
     * Renders a scene in a fresh page and returns the image and everything that went wrong on the page.
     * @param {any} spec
     */
    async render(spec) {
      const { page, problems } = await openHarnessPage(browser, server.url, { width: spec.width, height: spec.height });
      try {
        const result = await page.evaluate((s) => /** @type {any} */ (window).runScene(s), spec);
        return {
          image: decodeDataUrl(result.png),
          loadFrames: result.loadFrames,
          report: result.report,
          problems: [...problems, ...result.webglErrors],
        };
      } finally {
        await page.close();
      }
    },
    async close() {
      await closeBrowser();
      await server.close();
    },
  };
}
