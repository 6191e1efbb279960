// @ts-check
// npm run bench:precision: tile precision, 8 against 16 bits per sample, on the sample typhoon (examples/data):
// the worst quantization error of each variable (measured by encoding and decoding, as the manifest records it)
// against the bytes one time step of tiles takes. Writes docs/bench/precision.json, precision.svg, precision.md.
import { mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { main as typhoonTiles } from "../../../data-tools/cli/main.js";
import { ensureSample, SAMPLE_DIR } from "../../support/tiles.js";
import { scatterChart } from "../shared/chart.js";
import { writeMarkdown } from "../shared/markdown.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const OUT = path.join(ROOT, "docs/bench");

/** @param {string} dir @returns {number} */
function bytesUnder(dir) {
  let total = 0;
  for (const entry of readdirSync(dir, { withFileTypes: true, recursive: true })) {
    if (entry.isFile() && entry.name.endsWith(".png")) total += statSync(path.join(entry.parentPath, entry.name)).size;
  }
  return total;
}

await ensureSample();
const work = mkdtempSync(path.join(os.tmpdir(), "cesium-typhoon-precision-"));
/** @type {{ bits: number, bytesPerStep: number, variables: Record<string, { maxError: number, range: number, units: string }> }[]} */
const rows = [];
try {
  for (const bits of [8, 16]) {
    const out = path.join(work, `tiles-${bits}`);
    const code = await typhoonTiles([
      "build",
      path.join(SAMPLE_DIR, "hato.nc"),
      "--out",
      out,
      "--precision",
      String(bits),
    ]);
    if (code !== 0) throw new Error(`bench:precision: typhoon-tiles build --precision ${bits} failed (exit ${code})`);
    const manifest = JSON.parse(readFileSync(path.join(out, "manifest.json"), "utf8"));
    rows.push({
      bits,
      bytesPerStep: bytesUnder(out) / manifest.times.length,
      variables: Object.fromEntries(
        Object.entries(manifest.variables).map(([name, v]) => [
          name,
          { maxError: v.maxError, range: v.max - v.min, units: v.units },
        ]),
      ),
    });
  }
} finally {
  rmSync(work, { recursive: true, force: true });
}
const report = { date: new Date().toISOString(), input: "examples/data/hato.nc (the sample)", rows };
writeFileSync(path.join(OUT, "precision.json"), `${JSON.stringify(report, null, 1)}\n`);
const names = Object.keys(rows[0].variables);
writeFileSync(
  path.join(OUT, "precision.svg"),
  scatterChart({
    title: "Tile precision: worst quantization error against bytes per time step (sample typhoon)",
    xLabel: "tile bytes per time step (all variables, all levels of detail), MB",
    yLabel: "worst quantization error, variable's units",
    series: names.map((name) => ({
      name,
      line: true,
      points: rows.map((r) => ({ x: r.bytesPerStep / 1e6, y: r.variables[name].maxError, label: `${r.bits} bits` })),
    })),
    logY: true,
  }),
);
await writeMarkdown(path.join(OUT, "precision.md"), [
  "# Tile precision: 8 against 16 bits",
  "",
  `Measured by \`npm run bench:precision\` on ${report.date.slice(0, 10)} over ${report.input}. The error is the`,
  "worst |decoded − source| over every sample, as `typhoon-tiles build` measures it by encoding and decoding;",
  "bytes are the PNG tiles of one time step, every variable and level of detail.",
  "",
  "![precision](precision.svg)",
  "",
  `| bits | MB per step | ${names.map((n) => `${n} worst error`).join(" | ")} |`,
  `| --- | --- | ${names.map(() => "---").join(" | ")} |`,
  ...rows.map(
    (r) =>
      `| ${r.bits} | ${(r.bytesPerStep / 1e6).toFixed(2)} | ${names
        .map((n) => `${r.variables[n].maxError.toPrecision(3)} ${r.variables[n].units}`)
        .join(" | ")} |`,
  ),
]);
console.log(`bench:precision: wrote docs/bench/precision.json, precision.md and precision.svg`);
