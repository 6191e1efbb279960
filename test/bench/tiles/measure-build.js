// @ts-check
// Runs one `typhoon-tiles build` in this process and prints its wall time and
// peak RSS as the last line of stdout (JSON), for test/bench/tiles/run.js.
import { main } from "../../../data-tools/cli/main.js";

const started = performance.now();
const code = await main(["build", ...process.argv.slice(2)]);
const seconds = (performance.now() - started) / 1000;
process.stdout.write(`\n${JSON.stringify({ code, seconds, maxRssBytes: process.resourceUsage().maxRSS * 1024 })}\n`);
process.exitCode = code;
