// @ts-check
// mergeTileSets: the parts of a sharded build (`build --shard I/N`) in, one tile set out, the one a single build
// would have written (apart from provenance.created). Every part is checked against the first before anything is
// written: the same build (grid, times, variables, pyramid, sources, options, track source), each of 1…N once.
// Tiles are hard-linked where the file system allows (else copied), so the parts stay as they were and merging
// costs no tile bytes, into a temporary folder beside --out, renamed into place at the end.
import { copyFile, link, mkdir, readdir, writeFile } from "node:fs/promises";
import { dirname, join, relative } from "node:path";
import { DataError, UsageError } from "../errors.js";
import { buildManifest } from "./manifest.js";
import { prepareOutput } from "./output.js";
import { readShardRecord, SHARD_FILE } from "./shard.js";

/**
 * @typedef {import("./shard.js").ShardRecord} ShardRecord
 * @typedef {import("./manifest.js").VariableEntry} VariableEntry
 */

/**
 * What must be equal in every part of one build, by name: the part's value as canonical JSON.
 * @type {Record<string, (record: ShardRecord) => unknown>}
 */
const SAME_BUILD = {
  "part count": (r) => r.shard.count,
  grid: (r) => r.grid,
  times: (r) => r.times,
  "tile pyramid": (r) => [r.levels, r.maxColumns],
  variables: (r) =>
    Object.entries(r.variables).map(([name, v]) => [name, v.role, v.units, v.longName, v.standardName, v.bits]),
  "source files": (r) => r.provenance.sources,
  "build options": (r) => [r.provenance.options, r.provenance.conversions, r.provenance.toolVersion],
  "track source": (r) => r.track?.source ?? null,
};

/**
 * Joins `partDirs` into one tile set at `outDir`.
 * @param {string[]} partDirs the parts' folders, in any order
 * @param {string} outDir
 * @param {{ force?: boolean }} [options]
 * @returns {Promise<{ manifest: import("./manifest.js").Manifest, outDir: string, partCount: number }>}
 * @throws {UsageError} for no parts or an --out that exists (without force); {DataError} naming the part at fault
 */
export async function mergeTileSets(partDirs, outDir, options = {}) {
  if (partDirs.length === 0)
    throw new UsageError("merge: no part given (usage: typhoon-tiles merge PART... --out DIR)");
  const records = await Promise.all(partDirs.map((dir) => readShardRecord(dir)));
  checkParts(partDirs, records);
  const output = await prepareOutput(outDir, { force: options.force });
  try {
    for (const dir of partDirs) await linkTiles(dir, output.tmpDir);
    const manifest = mergedManifest(records);
    // Written last, as the writer does: a folder with manifest.json is a complete tile set.
    await writeFile(join(output.tmpDir, "manifest.json"), `${JSON.stringify(manifest, null, 2)}\n`);
    await output.commit();
    return { manifest, outDir, partCount: records.length };
  } catch (error) {
    await output.abort();
    throw error;
  }
}

/**
 * Every file of a part but shard.json into `into`, at the same relative path: a hard link, or a copy where the two
 * folders are on different file systems (or links are not allowed).
 * @param {string} part
 * @param {string} into
 */
async function linkTiles(part, into) {
  const made = new Set();
  for (const entry of await readdir(part, { recursive: true, withFileTypes: true })) {
    if (!entry.isFile()) continue;
    const from = join(entry.parentPath, entry.name);
    const path = relative(part, from);
    if (path === SHARD_FILE) continue;
    const to = join(into, path);
    const folder = dirname(to);
    if (!made.has(folder)) await mkdir(folder, { recursive: true });
    made.add(folder);
    try {
      await link(from, to);
    } catch (error) {
      const code = /** @type {NodeJS.ErrnoException} */ (error).code;
      if (code !== "EXDEV" && code !== "EPERM" && code !== "ENOTSUP" && code !== "EMLINK") throw error;
      await copyFile(from, to);
    }
  }
}

/**
 * Refuses parts that do not make one whole build: another build's part, a part twice, a part missing.
 * @param {string[]} dirs
 * @param {ShardRecord[]} records
 */
function checkParts(dirs, records) {
  const first = records[0];
  records.forEach((record, i) => {
    for (const [what, of] of Object.entries(SAME_BUILD)) {
      if (JSON.stringify(of(record)) !== JSON.stringify(of(first))) {
        throw new DataError(
          join(dirs[i], SHARD_FILE),
          `is not a part of the same build as ${join(dirs[0], SHARD_FILE)} (its ${what}: not the same)`,
        );
      }
    }
  });
  const count = first.shard.count;
  /** @type {(string | undefined)[]} */
  const seen = Array.from({ length: count }, () => undefined);
  records.forEach((record, i) => {
    const earlier = seen[record.shard.index - 1];
    if (earlier !== undefined) {
      throw new DataError(dirs[i], `is part ${record.shard.index} of ${count}, as ${earlier} is: give each part once`);
    }
    seen[record.shard.index - 1] = dirs[i];
  });
  const missing = seen.flatMap((dir, i) => (dir === undefined ? [i + 1] : []));
  if (missing.length > 0) {
    throw new UsageError(
      `merge: part${missing.length > 1 ? "s" : ""} ${missing.join(", ")} of ${count} missing; nothing was written`,
    );
  }
  // Parts of one build cover each step once; a record that says otherwise was edited or is corrupt.
  const covered = new Array(first.times.length).fill(0);
  for (const record of records) for (const t of record.timeIndices) covered[t]++;
  const wrong = covered.findIndex((n) => n !== 1);
  if (wrong >= 0) {
    throw new DataError(dirs[0], `the parts cover time step ${wrong} (${first.times[wrong]}) ${covered[wrong]} times`);
  }
}

/**
 * The manifest of the whole build: each step's quantization and track point from the part that wrote it, extremes
 * and errors over all parts, provenance of the first part dated now.
 * @param {ShardRecord[]} records
 */
function mergedManifest(records) {
  const first = records[0];
  // The part that wrote each step: checkParts found every step covered once, and readShardRecord each part's own
  // steps' quantization present.
  /** @type {ShardRecord[]} */
  const ownerOf = [];
  for (const record of records) for (const t of record.timeIndices) ownerOf[t] = record;
  /** @type {Record<string, VariableEntry>} */
  const variables = {};
  for (const [name, entry] of Object.entries(first.variables)) {
    const parts = records.map((record) => record.variables[name]);
    variables[name] = {
      ...entry,
      quantization: ownerOf.map(
        (owner, t) => /** @type {{ offset: number, scale: number }} */ (owner.variables[name].quantization[t]),
      ),
      maxError: Math.max(...parts.map((part) => part.maxError)),
      min: Math.min(...parts.map((part) => part.min)),
      max: Math.max(...parts.map((part) => part.max)),
    };
  }
  const track =
    first.track === undefined
      ? undefined
      : { source: first.track.source, points: ownerOf.map((owner, t) => owner.track?.points[t] ?? null) };
  return buildManifest({
    grid: first.grid,
    times: first.times,
    variables,
    levels: first.levels,
    maxColumns: first.maxColumns,
    provenance: { ...first.provenance, created: new Date().toISOString().replace(/\.\d+Z$/, "Z") },
    track,
  });
}
