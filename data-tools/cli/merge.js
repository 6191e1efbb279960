// @ts-check
// typhoon-tiles merge PART... --out DIR: the parts of a build sharded with `build --shard I/N` joined into one tile
// set (data-tools/tiles/merge.js), which prints one summary line.
import { UsageError } from "../errors.js";
import { mergeTileSets } from "../tiles/merge.js";
import { SHARED_FLAGS, formatHelp, parseArgs } from "./args.js";

const USAGE = "typhoon-tiles merge PART... --out DIR [--force]";

/** @type {Record<string, import("./args.js").FlagSpec>} */
const FLAGS = {
  out: { type: "string", valueName: "DIR", description: "tile set folder to write (required)" },
  force: SHARED_FLAGS.force,
};

/**
 * Runs `typhoon-tiles merge`.
 * @param {string[]} argv the arguments after "merge"
 * @param {{ stdout?: { write: (text: string) => unknown } }} [overrides] for tests
 * @throws {UsageError | import("../errors.js").DataError}
 */
export async function run(argv, overrides = {}) {
  const stdout = overrides.stdout ?? process.stdout;
  const { positional, values } = parseArgs(argv, FLAGS, "merge");
  if (values.help) {
    stdout.write(`${formatHelp(USAGE, FLAGS)}\n`);
    return;
  }
  if (values.out === undefined) throw new UsageError("merge: --out DIR is required (the tile set folder to write)");
  const result = await mergeTileSets(positional, values.out, { force: values.force === true });
  const m = result.manifest;
  stdout.write(
    `merged ${result.partCount} parts into ${result.outDir}: ${m.times.length} times, ` +
      `${Object.keys(m.variables).length} variables\n`,
  );
}
