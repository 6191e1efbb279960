// @ts-check
// Runs fuzz cases through `typhoon-tiles inspect` and `build` in this process
// and classifies each outcome. A case passes when every command ends in a
// clear error (exit 1 or 2, one line naming the file or option, no stack
// trace) or exit 0 with a complete tile set; it fails on an internal error
// (exit 70), a thrown exception, a partial output, a leftover temporary
// folder, or a run slower than the time bound.
import { cpSync, existsSync, mkdirSync, mkdtempSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { main } from "../../../data-tools/cli/main.js";
import { readManifest, readTile } from "../../../data-tools/index.js";
import { fuzzCases } from "./cases.js";

/**
 * Runs a command with the process's output captured.
 * @param {string[]} argv
 */
async function quietly(argv) {
  /** @type {string[]} */
  const errors = [];
  const writeOut = process.stdout.write;
  const writeErr = process.stderr.write;
  const consoleError = console.error;
  const consoleLog = console.log;
  process.stdout.write = () => true;
  process.stderr.write = /** @type {any} */ ((/** @type {string} */ chunk) => (errors.push(String(chunk)), true));
  console.error = (...args) => void errors.push(args.join(" "));
  console.log = () => undefined;
  try {
    const code = await main(argv);
    return { code, errors };
  } finally {
    process.stdout.write = writeOut;
    process.stderr.write = writeErr;
    console.error = consoleError;
    console.log = consoleLog;
  }
}

/**
 * @param {string} tilesDir
 */
async function completeTileSet(tilesDir) {
  const manifest = await readManifest(tilesDir);
  const variable = Object.keys(manifest.variables)[0];
  const finest = manifest.tiles.levels.length - 1;
  await readTile(tilesDir, variable, manifest.times.length - 1, { level: finest, x: 0, y: 0 });
}

/**
 * @param {{ name: string, bytes: Uint8Array, store?: { root: string, target: string } }[]} files
 * @param {{ count: number, seed: number, timeBoundMs: number }} options
 */
export async function runFuzz(files, { count, seed, timeBoundMs }) {
  // HDF5 loops forever on some corrupted files; the reader stops it after this long (30 s by default).
  process.env.TYPHOON_TILES_HDF5_TIME_LIMIT_MS ??= String(Math.floor(timeBoundMs / 3));
  const work = mkdtempSync(path.join(os.tmpdir(), "typhoon-fuzz-"));
  const outcomes = {
    "inspect: described": 0,
    "inspect: clear error": 0,
    "build: valid tile set": 0,
    "build: clear error": 0,
  };
  /** @type {{ index: number, file: string, kind: string, command: string, problem: string }[]} */
  const failures = [];
  const byKind = /** @type {Record<string, number>} */ ({});
  let slowestMs = 0;
  let peakRssBytes = 0;
  try {
    for (const testCase of fuzzCases(files, count, seed)) {
      byKind[testCase.kind] = (byKind[testCase.kind] ?? 0) + 1;
      const caseDir = path.join(work, `case-${testCase.index}`);
      const input = path.join(work, `case-${testCase.index}${testCase.store ? ".zarr" : ".nc"}`);
      if (testCase.store) {
        cpSync(testCase.store.root, input, { recursive: true });
        writeFileSync(path.join(input, testCase.store.target), testCase.bytes);
      } else {
        writeFileSync(input, testCase.bytes);
      }
      const out = path.join(caseDir, "tiles");
      for (const command of ["inspect", "build"]) {
        const argv = command === "inspect" ? ["inspect", input] : ["build", input, "--out", out];
        const started = performance.now();
        let result;
        try {
          if (command === "build") mkdirSync(caseDir, { recursive: true });
          result = await quietly(argv);
        } catch (error) {
          failures.push({ ...testCase, command, problem: `threw ${error instanceof Error ? error.stack : error}` });
          continue;
        }
        const elapsedMs = performance.now() - started;
        slowestMs = Math.max(slowestMs, elapsedMs);
        peakRssBytes = Math.max(peakRssBytes, process.memoryUsage().rss);
        const problem = await judge(command, result, out, caseDir, input, elapsedMs, timeBoundMs);
        if (problem)
          failures.push({ index: testCase.index, file: testCase.file, kind: testCase.kind, command, problem });
        else if (command === "inspect") outcomes[result.code === 0 ? "inspect: described" : "inspect: clear error"]++;
        else outcomes[result.code === 0 ? "build: valid tile set" : "build: clear error"]++;
      }
      rmSync(caseDir, { recursive: true, force: true });
      rmSync(input, { recursive: true, force: true });
    }
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
  return { count, seed, commands: count * 2, outcomes, byKind, failures, slowestMs, peakRssBytes };
}

/**
 * What is wrong with one command's outcome, or undefined when it is acceptable.
 * @param {string} command
 * @param {{ code: number, errors: string[] }} result
 * @param {string} out
 * @param {string} caseDir
 * @param {string} input
 * @param {number} elapsedMs
 * @param {number} timeBoundMs
 */
async function judge(command, result, out, caseDir, input, elapsedMs, timeBoundMs) {
  if (elapsedMs > timeBoundMs) return `took ${elapsedMs.toFixed(0)} ms (bound ${timeBoundMs} ms)`;
  if (result.code === 70) return `internal error: ${result.errors.join("")}`;
  if (result.code !== 0) {
    if (![1, 2].includes(result.code)) return `exit ${result.code}`;
    const text = result.errors.join("").trim();
    if (text.includes("\n    at ")) return `a stack trace: ${text}`;
    if (!text.startsWith("typhoon-tiles: ") || !text.includes(path.basename(input))) {
      return `the error does not name the file: ${text}`;
    }
  }
  if (command !== "build") return undefined;
  const left = readdirSync(caseDir).filter((name) => name !== "tiles");
  if (left.length > 0) return `left behind: ${left.join(", ")}`;
  if (result.code !== 0) return existsSync(out) ? "a failed build left an output folder" : undefined;
  try {
    await completeTileSet(out);
  } catch (error) {
    return `exit 0 but the tile set is incomplete: ${error instanceof Error ? error.message : error}`;
  }
  return undefined;
}
