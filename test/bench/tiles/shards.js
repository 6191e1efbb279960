// @ts-check
// npm run bench:shards: a build sharded N ways (`typhoon-tiles build … --shard I/N`, the parts run in parallel, as
// GNU parallel would run them) and merged (`typhoon-tiles merge`), against the single build of the same file: wall
// times side by side in one run, and whether the merged set equals the single one (every tile, the manifest but its
// date). Input: the regional synthetic Hato of bench:tiles (335 MB, NetCDF3). Writes docs/bench/shards.json and .md.
import { spawn } from "node:child_process";
import { mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { median } from "../shared/frame-timer.js";
import { writeMarkdown } from "../shared/markdown.js";
import { machineDescription } from "../shared/machine.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const BIN = path.join(ROOT, "data-tools/cli/bin.js");
const workDir = process.env.TYPHOON_BENCH_DIR ?? path.join(os.tmpdir(), "cesium-typhoon-bench");
const PART_COUNTS = [2, 4];
const REPEATS = 3;
mkdirSync(workDir, { recursive: true });

/** Runs the tool; resolves with its wall time in seconds. */
function tool(/** @type {string[]} */ args) {
  return new Promise((resolve, reject) => {
    const started = process.hrtime.bigint();
    const child = spawn(process.execPath, [BIN, ...args], { stdio: ["ignore", "ignore", "pipe"] });
    let stderr = "";
    child.stderr.on("data", (chunk) => (stderr += chunk));
    child.on("close", (code) =>
      code === 0
        ? resolve(Number(process.hrtime.bigint() - started) / 1e9)
        : reject(new Error(`typhoon-tiles ${args[0]} failed (exit ${code}): ${stderr}`)),
    );
  });
}

/** Every file of a tile set but manifest.json, and the manifest without its date, as one comparable string. */
function contentsOf(/** @type {string} */ dir) {
  const files = readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((entry) => entry.isFile() && entry.name !== "manifest.json")
    .map((entry) => path.join(entry.parentPath, entry.name))
    .sort();
  const manifest = JSON.parse(readFileSync(path.join(dir, "manifest.json"), "utf8"));
  delete manifest.provenance.created;
  return {
    files: files.map((file) => /** @type {[string, Buffer]} */ ([path.relative(dir, file), readFileSync(file)])),
    manifest: JSON.stringify(manifest),
  };
}

const same = (/** @type {ReturnType<typeof contentsOf>} */ a, /** @type {ReturnType<typeof contentsOf>} */ b) =>
  a.manifest === b.manifest &&
  a.files.length === b.files.length &&
  a.files.every(([name, bytes], i) => name === b.files[i][0] && Buffer.compare(bytes, b.files[i][1]) === 0);

const input = path.join(workDir, "regional.shards.nc");
const synth = ["--bbox", "95,0,145,40", "--resolution", "0.25", "--start", "2017-08-20T00:00:00Z"];
synth.push("--end", "2017-08-24T12:00:00Z", "--step", "3", "--format", "netcdf3-64bit");
console.log("bench:shards: writing the input");
await tool(["synth", "--out", input, "--force", ...synth]);
const inputMB = statSync(input).size / 1e6;
const single = path.join(workDir, "single.tiles");
/** @type {Record<string, number[]>} */
const seconds = { single: [], ...Object.fromEntries(PART_COUNTS.map((n) => [`${n}`, []])) };
/** @type {Record<string, number[]>} */
const mergeSeconds = Object.fromEntries(PART_COUNTS.map((n) => [`${n}`, []]));
/** @type {Record<string, boolean>} */
const identical = {};
for (let repeat = 0; repeat < REPEATS; repeat++) {
  seconds.single.push(await tool(["build", input, "--out", single, "--force"]));
  for (const n of PART_COUNTS) {
    const started = process.hrtime.bigint();
    const parts = Array.from({ length: n }, (_, i) => path.join(workDir, `part-${i + 1}-of-${n}`));
    await Promise.all(
      parts.map((part, i) => tool(["build", input, "--out", part, "--force", "--shard", `${i + 1}/${n}`])),
    );
    const merged = path.join(workDir, `merged-${n}.tiles`);
    mergeSeconds[n].push(await tool(["merge", ...parts, "--out", merged, "--force"]));
    seconds[n].push(Number(process.hrtime.bigint() - started) / 1e9);
    if (repeat === 0) identical[n] = same(contentsOf(single), contentsOf(merged));
    for (const part of parts) rmSync(part, { recursive: true, force: true });
    rmSync(merged, { recursive: true, force: true });
  }
  console.log(
    `bench:shards: repeat ${repeat + 1}: ${JSON.stringify(Object.fromEntries(Object.entries(seconds).map(([k, v]) => [k, v.at(-1)])))}`,
  );
}
rmSync(single, { recursive: true, force: true });
rmSync(input, { force: true });

const machine = machineDescription();
const singleS = median(seconds.single);
const rows = PART_COUNTS.map((n) => ({
  parts: n,
  seconds: median(seconds[n]),
  mergeSeconds: median(mergeSeconds[n]),
  ratio: median(seconds[n]) / singleS,
  identical: identical[n],
}));
const report = { date: new Date().toISOString(), machine, inputMB, singleSeconds: singleS, repeats: REPEATS, rows };
writeFileSync(path.join(ROOT, "docs/bench/shards.json"), `${JSON.stringify(report, null, 1)}\n`);
await writeMarkdown(path.join(ROOT, "docs/bench/shards.md"), [
  "# typhoon-tiles build --shard: parts in parallel, then merge",
  "",
  `Measured by \`npm run bench:shards\` on ${report.date.slice(0, 10)}: ${machine}. Input: the regional synthetic Hato ` +
    `of bench:tiles (${inputMB.toFixed(0)} MB of NetCDF3, 37 time steps). The single build and the sharded ones run ` +
    `one after the other in each of ${REPEATS} rounds; medians. A sharded build's time is all its parts run at ` +
    "once (one process each) plus the merge.",
  "",
  "| build | wall time | of which merge | against the single build | merged set equals the single one |",
  "| --- | --- | --- | --- | --- |",
  `| single | ${singleS.toFixed(1)} s | | 1.00 | |`,
  ...rows.map(
    (r) =>
      `| ${r.parts} parts in parallel | ${r.seconds.toFixed(1)} s | ${r.mergeSeconds.toFixed(1)} s | ` +
      `${r.ratio.toFixed(2)} | ${r.identical ? "yes" : "NO"} |`,
  ),
]);
console.log(`bench:shards: ${JSON.stringify(rows)}`);
