// @ts-check
// Writes a benchmark's Markdown page formatted as the repository's prettier settings want it, so that a fresh
// `npm run bench` leaves `npm run lint` clean.
import { writeFileSync } from "node:fs";
import * as prettier from "prettier";

/** @param {string} file @param {string[]} lines */
export async function writeMarkdown(file, lines) {
  const options = (await prettier.resolveConfig(file)) ?? {};
  writeFileSync(file, await prettier.format(`${lines.join("\n")}\n`, { ...options, parser: "markdown" }));
}
