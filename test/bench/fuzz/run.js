// @ts-check
// npm run fuzz [-- --cases N --seed S]: the long fuzz run of typhoon-tiles
// (the unit suite runs a shorter one). Prints the outcome counts and writes
// them to docs/bench/fuzz.json; a failing case is replayed with the same seed.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { FUZZ_FIXTURES, FUZZ_GRIB2_FIXTURES, FUZZ_STORES, loadFuzzInputs } from "../../support/fuzz/fixtures.js";
import { runFuzz } from "../../support/fuzz/runner.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const argument = (/** @type {string} */ name, /** @type {number} */ fallback) => {
  const index = process.argv.indexOf(name);
  return index === -1 ? fallback : Number(process.argv[index + 1]);
};
const count = argument("--cases", 5000);
const seed = argument("--seed", 20170823);
const files = loadFuzzInputs(path.join(ROOT, "test/fixtures"));
const started = performance.now();
const result = await runFuzz(files, { count, seed, timeBoundMs: 10_000 });
const summary = {
  date: new Date().toISOString(),
  fixtures: [...FUZZ_FIXTURES, ...FUZZ_GRIB2_FIXTURES],
  stores: FUZZ_STORES,
  seconds: (performance.now() - started) / 1000,
  ...result,
};
mkdirSync(path.join(ROOT, "docs/bench"), { recursive: true });
writeFileSync(path.join(ROOT, "docs/bench/fuzz.json"), `${JSON.stringify(summary, null, 2)}\n`);
console.log(JSON.stringify({ ...summary, failures: summary.failures.slice(0, 20) }, null, 2));
process.exitCode = result.failures.length === 0 ? 0 : 1;
