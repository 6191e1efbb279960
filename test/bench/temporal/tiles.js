// @ts-check
// The tile sets of bench:temporal, written once under .tmp/bench-temporal by the tool itself (`typhoon-tiles synth`
// of the synthetic Hato, then `build`):
// - for the CPU twin, wind speed at 1000 hPa on 0.25° over 105–130° E × 10–35° N through the 24 h before landfall,
//   every 1, 3 and 6 h, each with its track found in the grid (`--track auto`) and with the storm's own track
//   (`--track FILE`, a plain CSV of the synthetic storm's centre);
// - for the GPU, the storm near landfall on 0.25° over 110–118° E × 18–25° N at three levels, pairs of steps 2, 3 and
//   6 h apart around 03Z (the file stores whole hours, so 03Z lies halfway, a third and halfway through them), and
//   the truth: the same storm every hour from 02Z to 04Z, drawn at 03Z itself.
import { existsSync, mkdirSync, rmSync, writeFileSync } from "node:fs";
import path from "node:path";
import { main } from "../../../data-tools/cli/main.js";
import { hatoStormAt } from "../../../data-tools/synth/hato.js";
import { REPO_ROOT } from "../../support/server.js";

export const WORK = path.join(REPO_ROOT, ".tmp/bench-temporal");
const HOUR = 3600_000;
export const CPU_START = Date.UTC(2017, 7, 22, 6);
export const CPU_SPAN_H = 24;
export const CPU_BBOX = "105,10,130,35";
export const GAPS_H = [1, 3, 6];
/** The GPU's time, and the pair of steps around it per gap (hours after 00Z). */
export const GPU_TIME = "2017-08-23T03:00:00Z";
export const GPU_PAIRS_H = /** @type {Record<number, [number, number]>} */ ({ 2: [2, 4], 3: [2, 5], 6: [0, 6] });

const iso = (/** @type {number} */ ms) => new Date(ms).toISOString().replace(".000Z", "Z");

/** synth then build, once; returns the tile set's folder. */
async function tileSet(/** @type {string} */ name, /** @type {string[]} */ synth, /** @type {string[]} */ build) {
  const dir = path.join(WORK, name);
  const tiles = path.join(dir, "tiles");
  if (existsSync(path.join(tiles, "manifest.json"))) return tiles;
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  const nc = path.join(dir, "storm.nc");
  if ((await main(["synth", "--out", nc, ...synth])) !== 0) throw new Error(`bench:temporal: synth failed for ${name}`);
  if ((await main(["build", nc, "--out", tiles, ...build])) !== 0) {
    throw new Error(`bench:temporal: build failed for ${name}`);
  }
  return tiles;
}

/** The synthetic storm's own track, hourly over the CPU span, as a plain CSV (time, latitude, longitude). */
function trueTrackCsv() {
  const file = path.join(WORK, "true-track.csv");
  mkdirSync(WORK, { recursive: true });
  const rows = ["time,latitude,longitude"];
  for (let h = 0; h <= CPU_SPAN_H; h++) {
    const storm = hatoStormAt(CPU_START + h * HOUR);
    rows.push(`${iso(CPU_START + h * HOUR)},${storm.latitudeDeg},${storm.longitudeDeg}`);
  }
  writeFileSync(file, `${rows.join("\n")}\n`);
  return file;
}

/**
 * Every tile set, built where missing: cpu[gap] = { found, true } folders; gpu[gap] folders; gpuTruth.
 * @returns {Promise<{ cpu: Record<number, { found: string, true: string }>, gpu: Record<number, string>, gpuTruth: string }>}
 */
export async function temporalTileSets() {
  const csv = trueTrackCsv();
  /** @type {Record<number, { found: string, true: string }>} */
  const cpu = {};
  /** @type {Record<number, string>} */
  const gpu = {};
  for (const gap of GAPS_H) {
    const times = ["--start", iso(CPU_START), "--end", iso(CPU_START + CPU_SPAN_H * HOUR), "--step", String(gap)];
    const synth = ["--bbox", CPU_BBOX, "--resolution", "0.25", "--levels", "1000", ...times];
    cpu[gap] = {
      found: await tileSet(`cpu-${gap}h-found`, synth, ["--track", "auto"]),
      true: await tileSet(`cpu-${gap}h-true`, synth, ["--track", csv]),
    };
  }
  for (const [gap, [first, last]] of Object.entries(GPU_PAIRS_H)) {
    const pair = ["--start", `2017-08-23T0${first}:00:00Z`, "--end", `2017-08-23T0${last}:00:00Z`, "--step", gap];
    gpu[Number(gap)] = await tileSet(
      `gpu-${gap}h`,
      ["--bbox", "110,18,118,25", "--resolution", "0.25", "--levels", "1000,850,500", ...pair],
      ["--track", "auto"],
    );
  }
  const truthTimes = ["--start", "2017-08-23T02:00:00Z", "--end", "2017-08-23T04:00:00Z", "--step", "1"];
  const gpuTruth = await tileSet(
    "gpu-truth",
    ["--bbox", "110,18,118,25", "--resolution", "0.25", "--levels", "1000,850,500", ...truthTimes],
    [],
  );
  return { cpu, gpu, gpuTruth };
}
