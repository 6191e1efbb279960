// @ts-check
// Runs the browser tests (test/render/ and test/browser/): `npm run test:render [-- --update] [-- jest args]`.
// --update rewrites the golden images from this run; it is the only way they change.
import { spawnSync } from "node:child_process";
import { fileURLToPath } from "node:url";

const args = process.argv.slice(2);
const update = args.includes("--update");
const jestArgs = args.filter((arg) => arg !== "--update");
const jest = fileURLToPath(new URL("../../../node_modules/jest/bin/jest.js", import.meta.url));
const result = spawnSync(
  process.execPath,
  ["--experimental-vm-modules", jest, "--selectProjects", "render", "--runInBand", "--testTimeout=600000", ...jestArgs],
  { stdio: "inherit", env: { ...process.env, TYPHOON_UPDATE_GOLDEN: update ? "1" : "0" } },
);
process.exit(result.status ?? 1);
