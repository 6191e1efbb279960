// @ts-check
// npm run bench:tiles — input throughput and peak memory of `typhoon-tiles build`
// on synthetic Hato files of a few hundred MB (regional) and a few GB (global), NetCDF3 and NetCDF4,
// and on a Zarr store in ARCO-ERA5's layout read over HTTP (test/bench/tiles/zarr-case.js).
// Writes docs/bench/tiles.json and docs/bench/tiles.md.
//
// `-- --only legacy,zarr` measures just the named cases (CASE_NAMES) and replaces their rows in
// docs/bench/tiles.json, keeping the others with the date each was measured.
//
// Each build runs in its own process (test/bench/tiles/measure-build.js) so its peak
// RSS is its own. Files are written to $TYPHOON_BENCH_DIR (default: a folder
// in the OS temp dir) and deleted afterwards unless --keep is given.
import { spawnSync } from "node:child_process";
import { existsSync, mkdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { writeMarkdown } from "../shared/markdown.js";
import { ARCO_LEVELS_HPA } from "./arco-store.js";
import { measureZarrCase } from "./zarr-case.js";
import { machineDescription } from "../shared/machine.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const BIN = path.join(ROOT, "data-tools/cli/bin.js");
const keep = process.argv.includes("--keep");
const quick = process.argv.includes("--quick");
const onlyAt = process.argv.indexOf("--only");
/** The cases to measure (undefined: all of them). */
const only = onlyAt === -1 ? undefined : new Set((process.argv[onlyAt + 1] ?? "").split(","));
/** The --only name of a result row: its case, "zarr" for the Zarr row. @param {Record<string, any>} row */
const caseOf = (row) => (String(row.format).startsWith("zarr") ? "zarr" : row.case);
const workDir = process.env.TYPHOON_BENCH_DIR ?? path.join(os.tmpdir(), "cesium-typhoon-bench");
mkdirSync(workDir, { recursive: true });

const LEVELS = "1000,975,950,925,900,850,800,700,600,500,400,300,250,200";
/** ARCO-ERA5's 37 pressure levels, hPa, from the ground up. */
const ARCO_DOWNWARD_HPA = [...ARCO_LEVELS_HPA].sort((a, b) => b - a);
const ARCO_LEVELS = ARCO_DOWNWARD_HPA.join(",");
/** The 27 of them from 1000 to 100 hPa, a legacy CDS request's. */
const LEGACY_LEVELS = ARCO_DOWNWARD_HPA.filter((hPa) => hPa >= 100).join(",");
/**
 * Synthetic inputs. The 2 GB case is a near-global domain at 0.25° so one time
 * step is large (about 180 MB of float32 for u, v, w, z), as a user's global
 * ERA5 download would be; the 100 MB case is the Hato region over many hours.
 * @type {{ name: string, args: string[], buildArgs?: string[],
 *   formats?: { name: string, synth: string, packing?: string, deflate?: number }[] }[]}
 */
const CASES = [
  {
    name: "regional",
    args: [
      "--bbox",
      "95,0,145,40",
      "--resolution",
      "0.25",
      "--levels",
      LEVELS,
      "--start",
      "2017-08-20T00:00:00Z",
      "--end",
      "2017-08-24T12:00:00Z",
      "--step",
      "3",
    ],
  },
  ...(quick
    ? []
    : [
        {
          // ERA5 as the CDS delivered it until 2024 for a long storm: int16-packed, record dimension time, hourly.
          name: "legacy",
          formats: [{ name: "netcdf3-int16", synth: "netcdf3-64bit", packing: "int16" }],
          args: [
            "--bbox",
            "105,10,135,35",
            "--resolution",
            "0.25",
            "--levels",
            LEGACY_LEVELS,
            "--start",
            "2017-08-01T00:00:00Z",
            "--end",
            "2017-09-04T03:00:00Z",
            "--step",
            "1",
          ],
        },
        {
          // ERA5 chunked as ARCO-ERA5 and the CDS chunk it: one deflated chunk per variable and hour, a whole global
          // 37-level field (154 MB of float32); two hours, built for Hato's crop.
          name: "chunked",
          formats: [{ name: "netcdf4-deflate", synth: "netcdf4", deflate: 1 }],
          args: [
            "--bbox",
            "-180,-90,179.75,90",
            "--resolution",
            "0.25",
            "--levels",
            ARCO_LEVELS,
            "--start",
            "2017-08-22T00:00:00Z",
            "--end",
            "2017-08-22T01:00:00Z",
            "--step",
            "1",
          ],
          buildArgs: ["--bbox", "105,10,135,35"],
        },
        {
          name: "global",
          args: [
            "--bbox",
            "-180,-80,179.75,80",
            "--resolution",
            "0.25",
            "--levels",
            LEVELS,
            "--start",
            "2017-08-22T00:00:00Z",
            "--end",
            "2017-08-24T18:00:00Z",
            "--step",
            "6",
          ],
        },
      ]),
];
/** @type {{ name: string, synth: string, packing?: string, deflate?: number }[]} */
const FORMATS = [
  { name: "netcdf3", synth: "netcdf3-64bit" },
  { name: "netcdf4", synth: "netcdf4" },
];

/**
 * @param {string[]} args
 * @param {string} label
 */
function run(args, label) {
  const started = process.hrtime.bigint();
  const result = spawnSync(process.execPath, args, { encoding: "utf8", maxBuffer: 64 * 1024 * 1024 });
  const seconds = Number(process.hrtime.bigint() - started) / 1e9;
  if (result.status !== 0) throw new Error(`${label} failed (exit ${result.status}):\n${result.stderr}`);
  return { seconds, stdout: result.stdout, stderr: result.stderr };
}

const CASE_NAMES = [...CASES.map((c) => c.name), "zarr"];
const unknown = [...(only ?? [])].filter((name) => !CASE_NAMES.includes(name));
if (unknown.length > 0)
  throw new Error(`bench:tiles: --only ${unknown.join(",")}: the cases are ${CASE_NAMES.join(", ")}`);
const measures = (/** @type {string} */ name) => only === undefined || only.has(name);
const measuredOn = new Date().toISOString();
/** @type {Record<string, any>[]} */
const results = [];
for (const benchCase of CASES.filter((c) => measures(c.name))) {
  for (const format of benchCase.formats ?? FORMATS) {
    const input = path.join(workDir, `${benchCase.name}.${format.name}.nc`);
    const out = path.join(workDir, `${benchCase.name}.${format.name}.tiles`);
    rmSync(out, { recursive: true, force: true });
    console.log(`bench:tiles: writing ${path.basename(input)}`);
    const packing = format.packing ? ["--packing", format.packing] : [];
    const deflate = format.deflate ? ["--deflate", String(format.deflate)] : [];
    run(
      [BIN, "synth", "--out", input, "--format", format.synth, ...packing, ...deflate, "--force", ...benchCase.args],
      "synth",
    );
    const inputBytes = statSync(input).size;
    console.log(`bench:tiles: building tiles from ${(inputBytes / 1e6).toFixed(0)} MB`);
    const measured = run(
      [
        path.join(ROOT, "test/bench/tiles/measure-build.js"),
        input,
        "--out",
        out,
        "--force",
        ...(benchCase.buildArgs ?? []),
      ],
      "build",
    );
    const { maxRssBytes, seconds } = JSON.parse(measured.stdout.trim().split("\n").pop() ?? "{}");
    results.push({
      date: measuredOn,
      case: benchCase.name,
      format: format.name,
      inputMB: inputBytes / 1e6,
      seconds,
      inputMBps: inputBytes / 1e6 / seconds,
      peakRssMB: maxRssBytes / 1e6,
    });
    console.log(`bench:tiles: ${JSON.stringify(results.at(-1))}`);
    if (!keep) {
      rmSync(input, { force: true });
      rmSync(out, { recursive: true, force: true });
    }
  }
}

/** @type {Record<string, any> | undefined} */
let zarr;
if (!quick && measures("zarr")) {
  const measured = { date: measuredOn, ...(await measureZarrCase(workDir, { keep })) };
  results.push(measured);
  zarr = measured;
  console.log(`bench:tiles: ${JSON.stringify(measured)}`);
}

const machine = machineDescription({ memory: true });
mkdirSync(path.join(ROOT, "docs/bench"), { recursive: true });
const jsonPath = path.join(ROOT, "docs/bench/tiles.json");
if (only !== undefined && existsSync(jsonPath)) {
  // The rows not measured now, as measured before (each with its date; the file's date for older rows).
  const before = JSON.parse(readFileSync(jsonPath, "utf8"));
  const kept = before.results
    .filter((/** @type {any} */ r) => !measures(caseOf(r)))
    .map((/** @type {any} */ r) => ({ date: before.date, ...r }));
  results.unshift(...kept);
  results.sort((a, b) => CASE_NAMES.indexOf(caseOf(a)) - CASE_NAMES.indexOf(caseOf(b)));
  zarr ??= results.find((r) => caseOf(r) === "zarr");
}
writeFileSync(jsonPath, JSON.stringify({ date: measuredOn, machine, results }, null, 2) + "\n");
const rows = results.map(
  (r) =>
    `| ${r.case} | ${r.format} | ${r.inputMB.toFixed(0)} | ${r.seconds.toFixed(1)} | ${r.inputMBps.toFixed(1)} | ${r.peakRssMB.toFixed(0)} | ${r.date.slice(0, 16).replace("T", " ")} |`,
);
await writeMarkdown(path.join(ROOT, "docs/bench/tiles.md"), [
  "# typhoon-tiles build: throughput and memory",
  "",
  `Measured by \`npm run bench:tiles\` (the date of each row below): ${machine}. One build process per row,`,
  "16-bit tiles of u, v, w (omega converted) and speed derived from u and v; z is read for the level heights. Input MB/s is the NetCDF",
  "file size over the build's wall time; peak RSS is the build process's maximum resident set size.",
  "Goals: peak RSS that does not grow with the file size (under 400 MB for the 2 GB files), at least 30 MB/s of input on one core.",
  "The regional input is 95–145° E, 0–40° N at 0.25°, 14 levels, 3-hourly for 4.5 days; the global one 180° W–180° E, 80° S–80° N",
  "at 0.25°, 14 levels, 6-hourly for 2.75 days (one time step of one variable is 52 MB of float32). The legacy input is ERA5 as",
  "the CDS delivered it until 2024 for a month-long storm: NetCDF3 64-bit offset, z t u v w int16-packed, record dimension time,",
  "820 hourly steps of 121 × 101 × 27 (105–135° E, 10–35° N); its goal is 30 MB/s on this 2-core machine. The build reads four of",
  "its five variables (t is not tiled), so of its file rate four fifths are bytes read:",
  ...results
    .filter((r) => r.case === "legacy")
    .map(
      (r) =>
        `${((r.inputMBps * 4) / 5).toFixed(1)} MB/s of the variables read (u, v, w, z) against ${r.inputMBps.toFixed(1)} MB/s of file.`,
    ),
  "The chunked input is NetCDF4 chunked as ARCO-ERA5 and the CDS chunk it: global 0.25°, ARCO-ERA5's 37 levels, two hourly",
  "steps, each variable's field at one hour one deflated chunk of 1 × 37 × 721 × 1440 float32 (154 MB); built for Hato's",
  "crop (105–135° E, 10–35° N). Its goal is a peak RSS under 400 MB.",
  "",
  "| input | format | input MB | build s | input MB/s | peak RSS MB | measured (UTC) |",
  "| --- | --- | --- | --- | --- | --- | --- |",
  ...rows,
  "",
  ...(zarr
    ? [
        "The Zarr row is a store in ARCO-ERA5's layout (global 0.25°, 37 levels, 48 hourly steps; u, v and omega, each",
        "hour of each variable one chunk of 1 × 37 × 721 × 1440 float32 compressed with Blosc LZ4 and byte shuffle;",
        `${zarr.storeMB.toFixed(0)} MB of chunks), written by test/bench/tiles/arco-store.js and served over HTTP from the bench`,
        "process. The build is Hato's crop (105–135° E, 10–35° N) of the second day, from the store's URL; input MB is",
        "the bytes the server sent. Goals: at least 30 MB/s of chunk bytes, peak RSS under 400 MB, no chunk outside the",
        `selection. Chunks read: ${zarr.chunksRead} (${zarr.chunksDistinct} distinct) of the store's ${zarr.chunksInStore}, ${zarr.chunksOutsideSelection} outside the 24 hours asked for;`,
        `${zarr.requests} HTTP requests in all.`,
        "",
      ]
    : []),
]);
console.log("bench:tiles: wrote docs/bench/tiles.json and docs/bench/tiles.md");
