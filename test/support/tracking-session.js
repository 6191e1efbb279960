// @ts-check
// Node side of the particle tracking runs (test/render/particles/tracking.test.js and the particles benchmark):
// writes each analytic flow's tile set under .tmp/, and runs test/support/page/tracking.js in a fresh page of one
// headless browser.
import path from "node:path";
import { FLOWS } from "./flows.js";
import { openHarness } from "./harness.js";
import { REPO_ROOT } from "./server.js";
import { writeFlowTileSets } from "./tiles.js";

export const WORK = path.join(REPO_ROOT, ".tmp/render-particles");

/**
 * Writes the tile sets of the named flows (16-bit, u and v).
 * @param {string[]} names
 */
export async function writeFlows(names) {
  await writeFlowTileSets(Object.fromEntries(names.map((name) => [name, FLOWS[name]])), WORK);
}

export async function openTrackingSession() {
  const harness = await openHarness();
  return {
    /**
     * Runs one tracking spec in a fresh page; returns its result and the page's problems.
     * @param {{ flow: string } & Record<string, unknown>} spec
     */
    async track(spec) {
      const manifestUrl = `${harness.server.url}/.tmp/render-particles/${spec.flow}/manifest.json`;
      const { result, problems } = await harness.run({
        width: 160,
        height: 120,
        module: "/test/support/page/tracking.js",
        exportName: "runTracking",
        spec: { ...spec, manifestUrl },
      });
      return { ...result, problems };
    },
    close: () => harness.close(),
  };
}
