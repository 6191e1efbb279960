// Node side of the fusion probes: a tile set of a uniform wind (20 m/s eastward) on a 10° × 10° box with six
// levels from 0 to 10 km, so that the volume is a slab of even opacity and every probe's expected colour
// follows from the slab's opacity in front of it.
import { mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { writeTileSet } from "../../../data-tools/tiles/writer.js";
import { REPO_ROOT } from "../../../examples/server.js";

export const FUSION_WORK = path.join(REPO_ROOT, ".tmp/render-fusion");
export const SLAB_MANIFEST_URL = "/.tmp/render-fusion/slab/manifest.json";

const LON = { start: 120, step: 0.5, count: 21 };
const LAT = { start: 15, step: 0.5, count: 21 };
const HEIGHTS = [0, 2000, 4000, 6000, 8000, 10000];

export async function writeSlabTiles() {
  const outDir = path.join(FUSION_WORK, "slab");
  rmSync(outDir, { recursive: true, force: true });
  mkdirSync(FUSION_WORK, { recursive: true });
  const cells = LON.count * LAT.count * HEIGHTS.length;
  const values = { u: 20, v: 0, speed: 20 };
  await writeTileSet({
    outDir,
    grid: {
      longitude: LON,
      latitude: LAT,
      heights: HEIGHTS,
      vertical: { name: "height", units: "m", values: HEIGHTS, heightSource: "height" },
    },
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"],
    variables: [
      { name: "u", units: "m s-1", role: "u" },
      { name: "v", units: "m s-1", role: "v" },
      { name: "speed", units: "m s-1", role: "speed" },
    ],
    readSlab: async (variable) => new Float32Array(cells).fill(values[variable]),
    bits: 16,
    provenance: { sources: [], conversions: [], options: {} },
  });
}
