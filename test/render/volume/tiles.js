// The sample typhoon as a small tile set for the volume's render tests: 1° cells
// over the default domain (105–130° E, 10–30° N), six pressure levels, three
// times 3 h apart. Written once per test file into .tmp/, which the test server serves.
import { existsSync, mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { main } from "../../../data-tools/cli/main.js";
import { REPO_ROOT } from "../../../examples/server.js";

/** The URL path of a tile set's manifest under the test server. */
export function manifestPath(name) {
  return `/.tmp/render-volume/${name}/tiles/manifest.json`;
}

/**
 * Writes the sample typhoon's tiles (unless `name` exists) and returns the manifest's URL path.
 * @param {string} name folder under .tmp/render-volume
 * @param {{ bbox?: string, resolution?: string }} [options]
 */
export async function makeSampleTiles(name, options = {}) {
  const work = path.join(REPO_ROOT, ".tmp/render-volume", name);
  if (existsSync(path.join(work, "tiles/manifest.json"))) return manifestPath(name);
  rmSync(work, { recursive: true, force: true });
  mkdirSync(work, { recursive: true });
  const nc = path.join(work, "hato.nc");
  const synth = [
    "synth",
    "--out",
    nc,
    "--resolution",
    options.resolution ?? "1",
    "--levels",
    "1000,850,700,500,300,200",
  ];
  if (options.bbox) synth.push("--bbox", options.bbox);
  const times = ["--start", "2017-08-23T00:00:00Z", "--end", "2017-08-23T06:00:00Z", "--step", "3"];
  if ((await main([...synth, ...times])) !== 0) throw new Error(`synth failed for ${name}`);
  if ((await main(["build", nc, "--out", path.join(work, "tiles")])) !== 0) throw new Error(`build failed for ${name}`);
  return manifestPath(name);
}
