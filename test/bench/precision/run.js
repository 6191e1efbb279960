// @ts-check
// npm run bench:precision: tile precision, 8 against 16 bits per sample, on the sample typhoon (examples/data):
// the worst quantization error of each variable (measured by encoding and decoding, as the manifest records it)
// against the bytes one time step of tiles takes; and what reaches the shaders: every decoded tile value of the finest
// level rounded to the R16F texel the field uploads (the field rounds on the CPU before the upload,
// lib/data/halfFloat.ts; this file rounds independently, to nearest even, as IEEE 754 says), against the tile's own
// value (R32F adds nothing). Writes docs/bench/precision.json, precision.svg, precision.md.
import { mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { main as typhoonTiles } from "../../../data-tools/cli/main.js";
import { decodeTilePng } from "../../../data-tools/tiles/png.js";
import { decodeCodes } from "../../../data-tools/tiles/quantize.js";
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

const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);
/**
 * binary16 nearest to x (round half to even), as a number: what an R16F texel holds.
 * @param {number} x
 */
function toHalf(x) {
  f32[0] = x;
  const bits = u32[0];
  const exponent = ((bits >>> 23) & 0xff) - 127;
  // Normal halves keep 10 fraction bits; below 2^-14 the spacing is fixed at 2^-24.
  const spacing = 2 ** (Math.max(exponent, -14) - 10);
  const q = x / spacing;
  const r = Math.round(q);
  const even = Math.abs(q - Math.trunc(q)) === 0.5 ? 2 * Math.round(q / 2) : r;
  return even * spacing;
}

/**
 * The worst |R16F texel − tile value| over the finest level of every time step of `variable`, and where: the
 * largest |value| (the spacing of halves grows with it).
 * @param {string} dir @param {any} manifest @param {string} variable
 */
function gpuCopyError(dir, manifest, variable) {
  const meta = manifest.variables[variable];
  const levelIndex = manifest.tiles.levels.length - 1;
  const level = manifest.tiles.levels[levelIndex];
  let worst = 0;
  let atValue = 0;
  for (let t = 0; t < manifest.times.length; t++) {
    for (let y = 0; y < level.tilesY; y++) {
      for (let x = 0; x < level.tilesX; x++) {
        const file = manifest.tiles.url
          .replace("{variable}", encodeURIComponent(variable))
          .replace("{time}", String(t))
          .replace("{level}", String(levelIndex))
          .replace("{x}", String(x))
          .replace("{y}", String(y));
        const image = decodeTilePng(readFileSync(path.join(dir, file)), file);
        const values = decodeCodes(image.codes, meta.quantization[t], image.bits);
        for (const v of values) {
          if (Number.isNaN(v)) continue;
          const error = Math.abs(toHalf(v) - v);
          if (error > worst) {
            worst = error;
            atValue = v;
          }
        }
      }
    }
  }
  return { worst, atValue };
}

await ensureSample();
const work = mkdtempSync(path.join(os.tmpdir(), "cesium-typhoon-precision-"));
/** @type {{ bits: number, bytesPerStep: number, variables: Record<string, { maxError: number, range: number, units: string, r16f: { worst: number, atValue: number } }> }[]} */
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
          { maxError: v.maxError, range: v.max - v.min, units: v.units, r16f: gpuCopyError(out, manifest, name) },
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
  "",
  "## What reaches the shaders",
  "",
  "The field uploads each tile value as an R16F texel by default (`preferFloatTextures: false`): a half float keeps",
  "11 significant bits, so it rounds by up to half its spacing, which grows with the value (2⁻⁶ m/s at 16–32 m/s,",
  "2⁻⁵ at 32–64). The worst |R16F texel − tile value| over the finest level of every time step, and the value",
  "where it occurs; R32F (where the GPU filters it) adds nothing:",
  "",
  `| bits | ${names.map((n) => `${n}: R16F adds (at)`).join(" | ")} |`,
  `| --- | ${names.map(() => "---").join(" | ")} |`,
  ...rows.map(
    (r) =>
      `| ${r.bits} | ${names
        .map((n) => `${r.variables[n].r16f.worst.toPrecision(3)} (${r.variables[n].r16f.atValue.toPrecision(3)})`)
        .join(" | ")} |`,
  ),
]);
console.log(`bench:precision: wrote docs/bench/precision.json, precision.md and precision.svg`);
