// @ts-check
// npm run soak [-- --frames N --sample-every K --change-every C --remake-every R]: the long soak of the sample scene
// in a headless browser (the browser suite runs a short one, test/browser/soak/soak.test.js, with the same bounds).
// Prints the summary, writes it to docs/bench/soak.json and exits 1 when a bound is broken.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { soakViolations } from "../../support/soak-bounds.js";
import { runSoakSession } from "../../support/soak-session.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const argument = (/** @type {string} */ name, /** @type {number} */ fallback) => {
  const index = process.argv.indexOf(name);
  return index === -1 ? fallback : Number(process.argv[index + 1]);
};
const frames = argument("--frames", 10_000);
const sampleEvery = argument("--sample-every", 250);
const changeEvery = argument("--change-every", 250);
const remakeEvery = argument("--remake-every", 1000);
const started = performance.now();
const result = await runSoakSession({
  frames,
  sampleEvery,
  changeEvery,
  remakeEvery,
  onProgress: (done) => {
    if (done % 1000 === 0) console.log(`soak: ${done} frames, ${((performance.now() - started) / 1000).toFixed(0)} s`);
  },
});
const violations = soakViolations(result);
const report = {
  date: new Date().toISOString(),
  frames,
  sampleEvery,
  changeEvery,
  remakeEvery,
  seconds: (performance.now() - started) / 1000,
  msPerFrame: result.msPerFrame,
  summary: result.summary,
  violations,
  samples: result.samples,
};
mkdirSync(path.join(ROOT, "docs/bench"), { recursive: true });
writeFileSync(path.join(ROOT, "docs/bench/soak.json"), `${JSON.stringify(report, null, 2)}\n`);
console.log(
  JSON.stringify({ ...report, samples: `${report.samples.length} samples in docs/bench/soak.json` }, null, 2),
);
process.exitCode = violations.length === 0 ? 0 : 1;
