// @ts-check
// `npm start`: builds the library, makes sure the sample data exist, serves
// the examples on localhost and prints the URL.
import { spawnSync } from "node:child_process";
import { ensureSample } from "./sample.js";
import { startServer } from "./server.js";

/**
 * @param {string} label
 * @param {string} command
 * @param {string[]} args
 */
function step(label, command, args) {
  console.log(`start: ${label}`);
  const result = spawnSync(command, args, { stdio: "inherit" });
  if (result.status !== 0) {
    console.error(`start: ${label} failed (exit ${result.status})`);
    process.exit(result.status ?? 1);
  }
}

step("building the library (dist/)", process.execPath, ["node_modules/rollup/dist/bin/rollup", "-c", "--silent"]);

console.log("start: the sample typhoon and its tiles (examples/data/)");
await ensureSample();

const port = Number(process.env.PORT ?? 8080);
const server = await startServer({ port, quiet: false });
console.log(`\ncesium-typhoon examples: ${server.url}/examples/\n(Ctrl-C to stop)`);
