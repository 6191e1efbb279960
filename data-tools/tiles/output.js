// @ts-check
// An output folder that appears whole or not at all. Everything is written
// into a hidden sibling of --out (same file system, so the final rename is
// atomic) and renamed into place at the end; a failure or Ctrl-C removes it.
import { randomBytes } from "node:crypto";
import { constants } from "node:fs";
import { access, mkdir, readdir, rename, rm, stat } from "node:fs/promises";
import { basename, dirname, join, resolve } from "node:path";
import { UsageError } from "../errors.js";

/**
 * @typedef {{ tmpDir: string, commit: () => Promise<void>, abort: () => Promise<void> }} PreparedOutput
 *   tmpDir: where to write; commit(): move it to the output folder; abort(): remove it (safe to call twice)
 */

/**
 * Checks --out and creates the temporary folder beside it. Fails before any work is done when --out exists
 * (without force), is not a folder, or its parent is missing or read-only. Removes the leftovers of runs that
 * were killed outright (SIGKILL) and restores an old tile set such a run had moved aside.
 * With force, an existing --out is replaced only if it is empty, a tile set (has manifest.json) or a part of one
 * (shard.json), so a mistyped --out cannot delete an unrelated folder.
 * @param {string} outDir the --out folder as the user named it
 * @param {{ force?: boolean }} [options]
 * @returns {Promise<PreparedOutput>}
 * @throws {UsageError}
 */
export async function prepareOutput(outDir, options = {}) {
  const target = resolve(outDir);
  const parent = dirname(target);
  const name = basename(target);
  await checkParent(outDir, parent);
  await recoverStale(parent, name, target);
  await checkTarget(outDir, target, options.force === true);
  const tmpDir = join(parent, `.${name}.tmp-${process.pid}-${randomBytes(4).toString("hex")}`);
  await mkdir(tmpDir);
  let finished = false;
  return {
    tmpDir,
    async commit() {
      if (finished) throw new Error(`prepareOutput: ${outDir} was already committed or aborted`);
      await swapIn(outDir, target, tmpDir, name, options.force === true);
      finished = true;
    },
    async abort() {
      finished = true;
      await rm(tmpDir, { recursive: true, force: true });
    },
  };
}

/**
 * @param {string} outDir
 * @param {string} parent
 */
async function checkParent(outDir, parent) {
  const info = await stat(parent).catch(() => null);
  if (!info) throw new UsageError(`--out ${outDir}: the folder ${parent} does not exist`);
  if (!info.isDirectory()) throw new UsageError(`--out ${outDir}: ${parent} is not a folder`);
  try {
    await access(parent, constants.W_OK | constants.X_OK);
  } catch {
    throw new UsageError(`--out ${outDir}: the folder ${parent} is not writable`);
  }
}

/**
 * @param {string} outDir
 * @param {string} target
 * @param {boolean} force
 */
async function checkTarget(outDir, target, force) {
  const info = await stat(target).catch(() => null);
  if (!info) return;
  if (!info.isDirectory()) throw new UsageError(`--out ${outDir} exists and is not a folder`);
  if (!force) throw new UsageError(`--out ${outDir} already exists; pass --force to replace it`);
  const entries = await readdir(target);
  if (entries.length > 0 && !entries.includes("manifest.json") && !entries.includes("shard.json")) {
    throw new UsageError(
      `--out ${outDir} is not a tile set (no manifest.json) nor a part of one (no shard.json); refusing to replace it ` +
        "even with --force",
    );
  }
}

/**
 * Renames the finished folder into place. With an old tile set there, it is first renamed aside, so --out only
 * ever holds a complete tile set; if the second rename fails the old one is put back.
 * @param {string} outDir
 * @param {string} target
 * @param {string} tmpDir
 * @param {string} name
 * @param {boolean} force
 */
async function swapIn(outDir, target, tmpDir, name, force) {
  const exists = await stat(target).then(
    () => true,
    () => false,
  );
  if (!exists) {
    await rename(tmpDir, target);
    return;
  }
  // --out appeared while this run worked (another run finished first): the same rule as at the start.
  if (!force) throw new UsageError(`--out ${outDir} already exists; pass --force to replace it`);
  const aside = join(dirname(target), `.${name}.old-${process.pid}-${randomBytes(4).toString("hex")}`);
  await rename(target, aside);
  try {
    await rename(tmpDir, target);
  } catch (error) {
    await rename(aside, target);
    throw error;
  }
  await rm(aside, { recursive: true, force: true });
}

/**
 * Deals with the hidden folders of runs whose process is gone: a temporary folder is deleted; an old tile set moved
 * aside is deleted when --out exists (the swap finished) and put back when it does not (the run died between the
 * two renames). Folders of live processes, this one included, are left alone: they may be running now.
 * @param {string} parent
 * @param {string} name
 * @param {string} target
 */
async function recoverStale(parent, name, target) {
  const pattern = new RegExp(`^\\.${escapeRegExp(name)}\\.(tmp|old)-(\\d+)-[0-9a-f]+$`);
  for (const entry of await readdir(parent)) {
    const match = pattern.exec(entry);
    if (!match || isAlive(Number(match[2]))) continue;
    const path = join(parent, entry);
    const targetExists = await stat(target).then(
      () => true,
      () => false,
    );
    if (match[1] === "old" && !targetExists) await rename(path, target);
    else await rm(path, { recursive: true, force: true });
  }
}

/**
 * @param {number} pid
 * @returns {boolean}
 */
function isAlive(pid) {
  try {
    process.kill(pid, 0);
    return true;
  } catch (error) {
    // EPERM: it exists but belongs to someone else, so it is alive.
    return /** @type {NodeJS.ErrnoException} */ (error).code === "EPERM";
  }
}

/** @param {string} text */
function escapeRegExp(text) {
  return text.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");
}
