// @ts-check
// The sample the examples show: a synthetic Super Typhoon Hato (2017) written
// by `typhoon-tiles synth`, and its tiles, made once under examples/data/.
import { existsSync, mkdirSync, readFileSync } from "node:fs";
import path from "node:path";
import { main as typhoonTiles } from "../data-tools/cli/main.js";
import { REPO_ROOT } from "./server.js";

export const SAMPLE_DIR = path.join(REPO_ROOT, "examples/data");
export const SAMPLE_TILES = path.join(SAMPLE_DIR, "tiles");

/**
 * Writes examples/data/hato.nc and examples/data/tiles/ (with the storm's track found in the wind) unless those
 * tiles exist. Throws if the tool fails.
 */
export async function ensureSample() {
  const manifest = path.join(SAMPLE_TILES, "manifest.json");
  // A sample built before tile sets carried a track is built again.
  if (existsSync(manifest) && "track" in JSON.parse(readFileSync(manifest, "utf8"))) return;
  const nc = path.join(SAMPLE_DIR, "hato.nc");
  mkdirSync(SAMPLE_DIR, { recursive: true });
  if (!existsSync(nc) && (await typhoonTiles(["synth", "--out", nc])) !== 0) {
    throw new Error("typhoon-tiles synth failed");
  }
  if ((await typhoonTiles(["build", nc, "--out", SAMPLE_TILES, "--force", "--track", "auto"])) !== 0) {
    throw new Error("typhoon-tiles build failed");
  }
}
