// @ts-check
// The GPU's blend: the volume primitive drawing each GPU tile set at 03Z from above, in "motion" and "linear"
// blending (test/render/volume/reference-page.js: the GPU image and its CPU twin's), against the truth, the 1-hourly
// set drawn at 03Z itself (a step, no blending). Differences are per-pixel RGB (0–255), the worst channel, averaged.
import path from "node:path";
import { REPO_ROOT } from "../../support/server.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { GHOST_CAMERA, GHOST_VOLUME } from "../../support/ghost-scene.js";
import { GPU_TIME } from "./tiles.js";

export const GPU_WIDTH = 96;
export const GPU_HEIGHT = 72;

/**
 * The GPU image of the tile set in `folder` at GPU_TIME in `timeBlending`, with how far it is from its CPU twin.
 * @param {{ browser: import("puppeteer-core").Browser, serverUrl: string }} session
 * @param {string} folder @param {"motion" | "linear"} timeBlending
 */
export async function gpuImage(session, folder, timeBlending) {
  const result = await runInBenchPage({
    ...session,
    width: GPU_WIDTH,
    height: GPU_HEIGHT,
    label: "bench:temporal",
    pageModule: "/test/render/volume/reference-page.js",
    exportName: "runReference",
    spec: {
      width: GPU_WIDTH,
      height: GPU_HEIGHT,
      time: GPU_TIME,
      camera: GHOST_CAMERA,
      manifest: `/${path.relative(REPO_ROOT, path.join(folder, "manifest.json"))}`,
      field: { timeBlending },
      modes: ["trilinear"],
      volume: GHOST_VOLUME,
      returnImages: true,
    },
  });
  const r = result.results.trilinear;
  return {
    image: r.images.gpu,
    twinMean: r.mean,
    twinMax: r.max,
    frameMs: r.frameMs,
    weight: result.weight,
    motion: result.motionActive,
  };
}
