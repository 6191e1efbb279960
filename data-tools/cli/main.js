// @ts-check
// typhoon-tiles: one file per subcommand in this folder; this file only
// dispatches and turns expected failures into one line and an exit code.
import { readFileSync } from "node:fs";
import { DataError, UsageError } from "../errors.js";
import { SHARED_FLAGS, formatFlagLines } from "./args.js";

/**
 * @typedef {{ summary: string, run: (argv: string[]) => Promise<void> }} Command
 */

/** Subcommands, loaded on demand so `inspect` never pays for the PNG encoder. */
const COMMANDS = /** @type {Record<string, { summary: string, load: () => Promise<{ run: Command["run"] }> }>} */ ({
  inspect: {
    summary: "print the dimensions, variables and detected roles of NetCDF files",
    load: () => import("./inspect.js"),
  },
  build: { summary: "build a texture tile set from NetCDF files", load: () => import("./build.js") },
  merge: {
    summary: "join the parts of a build sharded with build --shard I/N into one tile set",
    load: () => import("./merge.js"),
  },
  synth: {
    summary: "write the synthetic Super Typhoon Hato (2017) sample as NetCDF",
    load: () => import("./synth.js"),
  },
});

/** The tool's own flags, given instead of a command; -h and -v are their short forms. */
const TOOL_FLAGS = /** @type {Record<string, import("./args.js").FlagSpec>} */ ({
  help: SHARED_FLAGS.help,
  version: { type: "boolean", description: "print the version" },
});

function version() {
  const pkg = JSON.parse(readFileSync(new URL("../../package.json", import.meta.url), "utf8"));
  return String(pkg.version);
}

function usage() {
  const lines = ["usage: typhoon-tiles <command> [options]", "", "commands:"];
  for (const [name, command] of Object.entries(COMMANDS)) lines.push(`  ${name.padEnd(10)}${command.summary}`);
  lines.push("", "options:", ...formatFlagLines(TOOL_FLAGS));
  lines.push("", "Run `typhoon-tiles <command> --help` for the options of one command.");
  return lines.join("\n");
}

/**
 * Runs the tool and returns its exit code: 0 done, 1 bad data, 2 bad usage, 130 interrupted.
 * @param {string[]} argv
 * @returns {Promise<number>}
 */
export async function main(argv) {
  const [name, ...rest] = argv;
  if (name === undefined || name === "--help" || name === "-h" || name === "help") {
    console.log(usage());
    return name === undefined ? 2 : 0;
  }
  if (name === "--version" || name === "-v") {
    console.log(version());
    return 0;
  }
  const command = COMMANDS[name];
  if (!command) {
    console.error(`typhoon-tiles: unknown command "${name}"\n\n${usage()}`);
    return 2;
  }
  try {
    const module = await command.load();
    await module.run(rest);
    return 0;
  } catch (error) {
    if (error instanceof UsageError) {
      console.error(`typhoon-tiles: ${error.message}`);
      return 2;
    }
    if (error instanceof DataError) {
      console.error(`typhoon-tiles: ${error.message}`);
      return 1;
    }
    if (error && typeof error === "object" && "code" in error && error.code === "ABORT_ERR") {
      console.error("typhoon-tiles: interrupted; nothing was written");
      return 130;
    }
    // Anything else is a bug in the tool: keep the stack for the report.
    console.error(`typhoon-tiles: internal error (please report it): ${error instanceof Error ? error.stack : error}`);
    return 70;
  }
}
