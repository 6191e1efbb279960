// Node side of the particle tracking tests: writes each analytic flow's tile set under .tmp/, and runs
// tracking-page.js in a fresh page of one headless browser.
import { mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { writeTileSet } from "../../../data-tools/tiles/writer.js";
import { REPO_ROOT, startServer } from "../../../examples/server.js";
import { launchBrowser, openPage } from "../harness/browser.js";
import { FLOWS, gridOf, slabOf } from "./flows.js";

export const WORK = path.join(REPO_ROOT, ".tmp/render-particles");

/** Writes the tile sets of the named flows (16-bit, u and v). */
export async function writeFlows(names) {
  await writeFlowTileSets(Object.fromEntries(names.map((name) => [name, FLOWS[name]])), WORK);
}

/** Writes each flow's tile set (16-bit u and v, and w where it has one) under workDir/<name>, emptying workDir. */
export async function writeFlowTileSets(flows, workDir) {
  rmSync(workDir, { recursive: true, force: true });
  mkdirSync(workDir, { recursive: true });
  for (const [name, flow] of Object.entries(flows)) {
    await writeTileSet({
      outDir: path.join(workDir, name),
      grid: gridOf(flow),
      times: flow.times,
      variables: [
        { name: "u", units: "m s-1", role: "u" },
        { name: "v", units: "m s-1", role: "v" },
        ...(flow.withW ? [{ name: "w", units: "m s-1", role: "w" }] : []),
      ],
      readSlab: async (variable, t) => slabOf(flow, variable, t),
      bits: 16,
      provenance: { sources: [], conversions: [], options: {} },
    });
  }
}

export async function openTrackingSession() {
  const server = await startServer();
  const chromium = await launchBrowser();
  return {
    /** Runs one tracking spec in a fresh page; returns its result and the page's problems. */
    async track(spec) {
      const { page, problems } = await openPage(chromium.browser, `${server.url}/test/render/page.html`, {
        width: 160,
        height: 120,
      });
      try {
        await page.waitForFunction("window.sceneRunnerReady === true", { timeout: 60_000 });
        const manifestUrl = `${server.url}/.tmp/render-particles/${spec.flow}/manifest.json`;
        const result = await page.evaluate(
          async (s) => (await import("/test/render/particles/tracking-page.js")).runTracking(s),
          { ...spec, manifestUrl },
        );
        return { ...result, problems };
      } finally {
        await page.close();
      }
    },
    async close() {
      await chromium.close();
      await server.close();
    },
  };
}
