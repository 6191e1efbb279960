// @ts-check
// Runs one `typhoon-tiles build` in this process and prints its wall time and
// peak RSS as the last line of stdout (JSON), for test/bench/tiles/run.js.
//
// The peak is Linux's VmHWM of this process's own memory map. getrusage's maxRSS is not: Linux carries the
// high-water mark of the forked copy of the parent across exec, so a child of a large parent (bench:tiles after
// writing the Zarr store held 600 MB) reports the parent's size as its own peak.
import { readFileSync } from "node:fs";
import { main } from "../../../data-tools/cli/main.js";

/** Peak resident set size of this process, bytes. */
function peakRssBytes() {
  try {
    const match = /^VmHWM:\s+(\d+) kB$/m.exec(readFileSync("/proc/self/status", "utf8"));
    if (match) return Number(match[1]) * 1024;
  } catch {
    // Not Linux: getrusage's figure.
  }
  return process.resourceUsage().maxRSS * 1024;
}

const started = performance.now();
const code = await main(["build", ...process.argv.slice(2)]);
const seconds = (performance.now() - started) / 1000;
process.stdout.write(`\n${JSON.stringify({ code, seconds, maxRssBytes: peakRssBytes() })}\n`);
process.exitCode = code;
