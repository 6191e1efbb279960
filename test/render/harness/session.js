// One render session: a static server over the repository and one headless
// browser, shared by the cases of a test file.
import { readdirSync, readFileSync, statSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { startServer } from "../../../examples/server.js";
import { launchBrowser, openPage } from "./browser.js";
import { decodeDataUrl } from "./compare.js";

export const RENDER_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

/**
 * Every case folder under test/render/<feature>/ that holds a scene.json.
 * @param {string} feature
 */
export function listCases(feature) {
  const featureDir = path.join(RENDER_ROOT, feature);
  return readdirSync(featureDir)
    .map((name) => path.join(featureDir, name))
    .filter((dir) => statSync(dir).isDirectory() && statSync(path.join(dir, "scene.json"), { throwIfNoEntry: false }))
    .map((dir) => ({
      name: path.basename(dir),
      dir,
      spec: JSON.parse(readFileSync(path.join(dir, "scene.json"), "utf8")),
    }));
}

export async function openSession() {
  const server = await startServer();
  const { browser, close: closeBrowser } = await launchBrowser();
  return {
    /**
     * Renders a scene in a fresh page and returns the image and everything that went wrong on the page.
     * @param {any} spec
     */
    async render(spec) {
      const { page, problems } = await openPage(browser, `${server.url}/test/render/page.html`, {
        width: spec.width,
        height: spec.height,
      });
      try {
        await page.waitForFunction("window.sceneRunnerReady === true", { timeout: 60_000 });
        const result = await page.evaluate((s) => window.runScene(s), spec);
        return {
          image: decodeDataUrl(result.png),
          loadFrames: result.loadFrames,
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
