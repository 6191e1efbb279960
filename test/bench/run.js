// @ts-check
// npm run bench [-- --quick]: the rendering benchmarks in turn (test/bench/<name>/run.js), each in its own
// process, each writing its JSON, charts and page into docs/bench/. The tile builder's benchmark writes files of
// several GB and has its own command (`npm run bench:tiles`), as have the other long runs in this folder (fuzz,
// soak, docs-pictures).
import { spawnSync } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const quick = process.argv.includes("--quick") ? ["--quick"] : [];
const BENCHES = [
  ["volume/run.js", ...quick],
  ["particles/run.js", ...quick],
  ["precision/run.js"],
  ["temporal/run.js"],
  ["scale/run.js"],
  ["empty-space/run.js"],
  ["baseline-volume/run.js", ...quick],
  ["baseline-particles/run.js", ...quick],
  ["scene-modes/run.js", ...quick],
  ["stability-pictures/run.js"],
];
const started = performance.now();
for (const [script, ...args] of BENCHES) {
  console.log(`bench: ${script} ${args.join(" ")}`);
  const result = spawnSync(process.execPath, [path.join(HERE, script), ...args], { stdio: "inherit" });
  if (result.status !== 0) {
    console.error(`bench: ${script} failed (exit ${result.status})`);
    process.exit(result.status ?? 1);
  }
}
console.log(`bench: all done in ${((performance.now() - started) / 60000).toFixed(1)} min`);
