// @ts-check
// Every tile set the browser tests and benchmarks load, written on disk under .tmp/ (which the test server serves):
// the examples' sample (examples/sample.js, shared with `npm start`), the synthetic Hato cut small by
// `typhoon-tiles synth` + `build`, the uniform slab of the fusion probes, and the analytic flows of the particle
// tracking tests (test/support/flows.js). Unit tests of the writer and the loader build theirs in memory instead
// (test/unit/data-tools/tiles/synthetic.ts, test/unit/lib/support/tileSet.ts).
import { existsSync, mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { main } from "../../data-tools/cli/main.js";
import { writeTileSet } from "../../data-tools/tiles/writer.js";
import { ensureSample, SAMPLE_DIR, SAMPLE_TILES } from "../../examples/sample.js";
import { gridOf, slabOf, trackOf } from "./flows.js";
import { REPO_ROOT } from "./server.js";

export { ensureSample, SAMPLE_DIR, SAMPLE_TILES };

/** The sample's three times, 3 h apart, 2017-08-23 00–06 UTC (the `typhoon-tiles synth` flags). */
const SAMPLE_TIMES = ["--start", "2017-08-23T00:00:00Z", "--end", "2017-08-23T06:00:00Z", "--step", "3"];

/**
 * `typhoon-tiles synth` of the sample typhoon at the sample's three times into `nc`, then `build` into `tiles`.
 * Throws naming the step that failed.
 * @param {{ nc: string, tiles: string, levels: string, resolution?: string, bbox?: string, times?: string[],
 *   build?: string[] }} options
 *   levels: hPa, comma-separated; resolution: degrees (default synth's); bbox: "west,south,east,north"; times: the
 *   synth's --start/--end/--step flags (default the sample's); build: more `build` flags
 */
export async function synthSampleTiles({ nc, tiles, levels, resolution, bbox, times, build = [] }) {
  const synth = ["synth", "--out", nc];
  if (resolution) synth.push("--resolution", resolution);
  synth.push("--levels", levels);
  if (bbox) synth.push("--bbox", bbox);
  if ((await main([...synth, ...(times ?? SAMPLE_TIMES)])) !== 0)
    throw new Error(`typhoon-tiles synth failed for ${nc}`);
  if ((await main(["build", nc, "--out", tiles, ...build])) !== 0) {
    throw new Error(`typhoon-tiles build failed for ${nc}`);
  }
}

/**
 * The sample typhoon as the particle tests draw it (0.5° cells, four pressure levels, three times), written anew
 * into `workDir` (emptied first): `workDir/hato-small.nc` and `workDir/tiles/`.
 * @param {string} workDir
 */
export async function writeParticleSampleTiles(workDir) {
  rmSync(workDir, { recursive: true, force: true });
  mkdirSync(workDir, { recursive: true });
  await synthSampleTiles({
    nc: path.join(workDir, "hato-small.nc"),
    tiles: path.join(workDir, "tiles"),
    resolution: "0.5",
    levels: "1000,850,500,200",
  });
}

/** The URL path of a tile set of `makeSampleTiles` under the test server. */
export function manifestPath(/** @type {string} */ name) {
  return `/.tmp/render-volume/${name}/tiles/manifest.json`;
}

/**
 * The sample typhoon as a small tile set, written once (kept in .tmp/render-volume/<name> for later test files):
 * 1° cells over the default domain (105–130° E, 10–30° N) unless `resolution` or `bbox` say otherwise, six pressure
 * levels, three times 3 h apart. Returns the manifest's URL path.
 * @param {string} name folder under .tmp/render-volume
 * @param {{ bbox?: string, resolution?: string, levels?: string, times?: string[], build?: string[] }} [options]
 *   levels, times and build as in {@link synthSampleTiles}
 */
export async function makeSampleTiles(name, options = {}) {
  const work = path.join(REPO_ROOT, ".tmp/render-volume", name);
  if (existsSync(path.join(work, "tiles/manifest.json"))) return manifestPath(name);
  rmSync(work, { recursive: true, force: true });
  mkdirSync(work, { recursive: true });
  await synthSampleTiles({
    nc: path.join(work, "hato.nc"),
    tiles: path.join(work, "tiles"),
    resolution: options.resolution ?? "1",
    levels: options.levels ?? "1000,850,700,500,300,200",
    bbox: options.bbox,
    times: options.times,
    build: options.build,
  });
  return manifestPath(name);
}

/**
 * A 16-bit tile set of a field given by `readSlab` (no source file: empty provenance).
 * @param {string} outDir
 * @param {{ grid: any, times: string[], variables: { name: string, units: string, role: any }[],
 *   readSlab: (variable: string, timeIndex: number) => Promise<Float32Array>, track?: any }} field
 *   track: the manifest's optional storm track
 */
export function writeAnalyticTileSet(outDir, { grid, times, variables, readSlab, track }) {
  return writeTileSet({
    outDir,
    grid,
    times,
    variables,
    readSlab,
    track: track === undefined ? undefined : () => track,
    bits: 16,
    provenance: { sources: [], conversions: [], options: {} },
  });
}

/**
 * A grid on height levels (metres), as the analytic tile sets use.
 * @param {{ start: number, step: number, count: number }} longitude
 * @param {{ start: number, step: number, count: number }} latitude
 * @param {number[]} heights
 */
function heightGrid(longitude, latitude, heights) {
  return {
    longitude,
    latitude,
    heights,
    vertical: { name: "height", units: "m", values: heights, heightSource: "height" },
  };
}

const SLAB_WORK = path.join(REPO_ROOT, ".tmp/render-fusion");
/** The URL path of the slab's manifest under the test server. */
export const SLAB_MANIFEST_URL = "/.tmp/render-fusion/slab/manifest.json";

/**
 * The fusion probes' slab: a uniform wind (20 m/s eastward) on a 10° × 10° box with six levels from 0 to 10 km,
 * so that the volume is a slab of even opacity and every probe's expected colour follows from the slab's opacity in
 * front of it. Written anew each call.
 */
export async function writeSlabTiles() {
  mkdirSync(SLAB_WORK, { recursive: true });
  await writeUniformWindTiles(path.join(SLAB_WORK, "slab"), { start: 120, step: 0.5, count: 21 });
}

/**
 * A uniform wind (u 20 m/s, v 0, speed 20) on 0.5° cells from 15° N (21 rows) over `longitude`, six levels from 0
 * to 10 km, two times 6 h apart, written anew into `outDir`.
 * @param {string} outDir @param {{ start: number, step: number, count: number }} longitude
 */
export async function writeUniformWindTiles(outDir, longitude) {
  rmSync(outDir, { recursive: true, force: true });
  const latitude = { start: 15, step: 0.5, count: 21 };
  const heights = [0, 2000, 4000, 6000, 8000, 10000];
  const cells = longitude.count * latitude.count * heights.length;
  /** @type {Record<string, number>} */
  const values = { u: 20, v: 0, speed: 20 };
  await writeAnalyticTileSet(outDir, {
    grid: heightGrid(longitude, latitude, heights),
    times: ["2017-08-22T00:00:00Z", "2017-08-22T06:00:00Z"],
    variables: [
      { name: "u", units: "m s-1", role: "u" },
      { name: "v", units: "m s-1", role: "v" },
      { name: "speed", units: "m s-1", role: "speed" },
    ],
    readSlab: async (variable) => new Float32Array(cells).fill(values[variable]),
  });
}

/**
 * Each analytic flow's tile set (16-bit u and v, and w where it has one) under workDir/<name>, emptying workDir.
 * @param {Record<string, any>} flows from test/support/flows.js
 * @param {string} workDir
 */
export async function writeFlowTileSets(flows, workDir) {
  rmSync(workDir, { recursive: true, force: true });
  mkdirSync(workDir, { recursive: true });
  for (const [name, flow] of Object.entries(flows)) {
    await writeAnalyticTileSet(path.join(workDir, name), {
      grid: gridOf(flow),
      times: flow.times,
      variables: [
        { name: "u", units: "m s-1", role: "u" },
        { name: "v", units: "m s-1", role: "v" },
        ...(flow.withW ? [{ name: "w", units: "m s-1", role: "w" }] : []),
      ],
      readSlab: async (variable, t) => slabOf(flow, variable, t),
      track: trackOf(flow),
    });
  }
}

/**
 * A field built to expose brick edges (lib/field/brickLayout.ts): 0.5° cells, 300 × 140 columns from 60° E, 30° S
 * (two levels: 5 × 3 bricks of 64 columns at the finest, 3 × 2 at level 0), six levels from 0 to 10 km, two times
 * 3 h apart. Speed ramps up across each finest brick (0.4 m/s a column, 0.3 a row) and drops back at its edges, with
 * 20 m/s more in every other brick column: a sharp front at every brick edge of both levels, which a read across an
 * edge without the right border blurs or shifts. The later step is 6 m/s faster. Written once; returns the manifest's
 * URL path.
 */
export async function makeBrickEdgeTiles() {
  const name = "brick-edges";
  const outDir = path.join(REPO_ROOT, ".tmp/render-volume", name, "tiles");
  if (existsSync(path.join(outDir, "manifest.json"))) return manifestPath(name);
  rmSync(outDir, { recursive: true, force: true });
  mkdirSync(path.dirname(outDir), { recursive: true });
  const longitude = { start: 60, step: 0.5, count: 300 };
  const latitude = { start: -30, step: 0.5, count: 140 };
  const heights = [0, 2000, 4000, 6000, 8000, 10000];
  const columns = 64;
  const speedAt = (
    /** @type {number} */ x,
    /** @type {number} */ y,
    /** @type {number} */ z,
    /** @type {number} */ t,
  ) => 4 + 0.4 * (x % columns) + 0.3 * (y % columns) + (Math.floor(x / columns) % 2) * 20 - z + 6 * t;
  await writeAnalyticTileSet(outDir, {
    grid: heightGrid(longitude, latitude, heights),
    times: ["2017-08-23T03:00:00Z", "2017-08-23T06:00:00Z"],
    variables: [{ name: "speed", units: "m s-1", role: "speed" }],
    readSlab: async (_variable, t) => {
      const slab = new Float32Array(longitude.count * latitude.count * heights.length);
      for (let z = 0; z < heights.length; z++)
        for (let y = 0; y < latitude.count; y++)
          for (let x = 0; x < longitude.count; x++)
            slab[x + longitude.count * (y + latitude.count * z)] = speedAt(x, y, z, t);
      return slab;
    },
  });
  return manifestPath(name);
}
