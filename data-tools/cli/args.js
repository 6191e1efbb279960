// @ts-check
// Flag parsing shared by every subcommand: --name value, --name=value, boolean
// --flag, and positional arguments. Unknown flags are a UsageError. The flags
// several subcommands take are declared here, once, so every --help words them alike.
import { UsageError } from "../errors.js";

/**
 * @typedef {{ type: "string" | "boolean" | "number", description: string, default?: unknown, valueName?: string }} FlagSpec
 */

/**
 * Flags that mean the same wherever they appear. `help` is added to every subcommand by parseArgs and formatHelp;
 * a subcommand that writes to --out lists `force: SHARED_FLAGS.force` among its own flags.
 */
export const SHARED_FLAGS = Object.freeze({
  /** @type {FlagSpec} */
  force: { type: "boolean", description: "replace --out if it exists" },
  /** @type {FlagSpec} */
  help: { type: "boolean", description: "print this help" },
});

/**
 * A subcommand's flags with the shared --help last.
 * @param {Record<string, FlagSpec>} flags
 * @returns {Record<string, FlagSpec>}
 */
const withHelp = (flags) => ({ ...flags, help: SHARED_FLAGS.help });

/**
 * Parses a subcommand's arguments; `values.help` is true when --help was given.
 * @param {string[]} argv arguments after the subcommand name
 * @param {Record<string, FlagSpec>} ownFlags the subcommand's flags, without --help
 * @param {string} command for messages
 * @returns {{ positional: string[], values: Record<string, any> }}
 * @throws {UsageError} for an unknown flag, a missing value or a number that is not one
 */
export function parseArgs(argv, ownFlags, command) {
  const flags = withHelp(ownFlags);
  /** @type {Record<string, any>} */
  const values = {};
  for (const [name, spec] of Object.entries(flags)) {
    if (spec.default !== undefined) values[name] = spec.default;
  }
  /** @type {string[]} */
  const positional = [];
  for (let index = 0; index < argv.length; index++) {
    const argument = argv[index];
    if (argument === "--") {
      positional.push(...argv.slice(index + 1));
      break;
    }
    if (!argument.startsWith("--") || argument === "-") {
      positional.push(argument);
      continue;
    }
    const equals = argument.indexOf("=");
    const name = argument.slice(2, equals === -1 ? undefined : equals);
    const spec = flags[name];
    if (!spec) {
      const known = Object.keys(flags)
        .map((flag) => `--${flag}`)
        .join(", ");
      throw new UsageError(`${command}: unknown option --${name} (known: ${known})`);
    }
    if (spec.type === "boolean") {
      if (equals !== -1) throw new UsageError(`${command}: --${name} takes no value`);
      values[name] = true;
      continue;
    }
    let raw = equals === -1 ? argv[++index] : argument.slice(equals + 1);
    if (raw === undefined || (equals === -1 && raw.startsWith("--"))) {
      throw new UsageError(`${command}: --${name} needs a value (${spec.valueName ?? spec.type})`);
    }
    if (spec.type === "number") {
      const number = Number(raw);
      if (!Number.isFinite(number)) throw new UsageError(`${command}: --${name} must be a number, got "${raw}"`);
      values[name] = number;
    } else {
      values[name] = raw;
    }
  }
  return { positional, values };
}

/**
 * One line per flag: the flag, its value's name, the description and the default.
 * @param {Record<string, FlagSpec>} flags
 * @returns {string[]}
 */
export function formatFlagLines(flags) {
  return Object.entries(flags).map(([name, spec]) => {
    const value = spec.type === "boolean" ? "" : ` ${spec.valueName ?? spec.type.toUpperCase()}`;
    const fallback = spec.default !== undefined && spec.type !== "boolean" ? ` (default ${spec.default})` : "";
    return `  --${name}${value}`.padEnd(30) + spec.description + fallback;
  });
}

/**
 * The help text of a subcommand, --help included.
 * @param {string} usage
 * @param {Record<string, FlagSpec>} ownFlags the subcommand's flags, as given to parseArgs
 */
export function formatHelp(usage, ownFlags) {
  return [`usage: ${usage}`, "", "options:", ...formatFlagLines(withHelp(ownFlags))].join("\n");
}
