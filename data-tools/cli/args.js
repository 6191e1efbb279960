// @ts-check
// Flag parsing shared by every subcommand: --name value, --name=value, boolean
// --flag, and positional arguments. Unknown flags are a UsageError.
import { UsageError } from "../errors.js";

/**
 * @typedef {{ type: "string" | "boolean" | "number", description: string, default?: unknown, valueName?: string }} FlagSpec
 */

/**
 * @param {string[]} argv arguments after the subcommand name
 * @param {Record<string, FlagSpec>} flags
 * @param {string} command for messages
 * @returns {{ positional: string[], values: Record<string, any> }}
 */
export function parseArgs(argv, flags, command) {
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
 * The help text of a subcommand.
 * @param {string} usage
 * @param {Record<string, FlagSpec>} flags
 */
export function formatHelp(usage, flags) {
  const lines = [`usage: ${usage}`, "", "options:"];
  for (const [name, spec] of Object.entries(flags)) {
    const value = spec.type === "boolean" ? "" : ` ${spec.valueName ?? spec.type.toUpperCase()}`;
    const fallback = spec.default !== undefined && spec.type !== "boolean" ? ` (default ${spec.default})` : "";
    lines.push(`  --${name}${value}`.padEnd(30) + spec.description + fallback);
  }
  return lines.join("\n");
}
