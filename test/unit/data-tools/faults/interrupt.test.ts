// typhoon-tiles build killed at any moment: no partial tile set is ever visible
// at --out, SIGINT and SIGTERM clean up at once, and after SIGKILL the next run
// removes what the killed one left in its temporary folder.
import { spawn } from "node:child_process";
import { existsSync, mkdtempSync, readdirSync, rmSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { main } from "../../../../data-tools/cli/main.js";

// Jest's timeouts here only catch a hang; the waits above are on events, so a slow, busy machine is only slower.
const HANG_TIMEOUT_MS = 600_000;
const BIN = fileURLToPath(new URL("../../../../data-tools/cli/bin.js", import.meta.url));
let dir: string;
let input: string;
beforeAll(async () => {
  dir = mkdtempSync(path.join(os.tmpdir(), "typhoon-kill-"));
  input = path.join(dir, "hato.nc");
  // The default sample: a build of about a second, long enough to be killed in the middle.
  const log = console.log;
  console.log = () => undefined;
  try {
    expect(await main(["synth", "--out", input])).toBe(0);
  } finally {
    console.log = log;
  }
}, HANG_TIMEOUT_MS);
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const temporaryFolders = () => readdirSync(dir).filter((name) => name.startsWith(".tiles.tmp-"));

/**
 * Starts a build and sends `signal` once its temporary folder holds tiles (the middle of the run). It waits on that
 * event however long the machine takes, not on a clock; a build that ends before it is seen fails the test.
 */
async function buildKilledBy(signal: NodeJS.Signals, out: string) {
  const child = spawn(process.execPath, [BIN, "build", input, "--out", out], { stdio: ["ignore", "pipe", "pipe"] });
  let stderr = "";
  child.stderr.on("data", (chunk) => (stderr += chunk));
  let exitCode: number | null | undefined;
  const exited = new Promise<number | null>((resolve) =>
    child.on("exit", (code) => {
      exitCode = code;
      resolve(code);
    }),
  );
  const holdsTiles = () => {
    const [tmp] = temporaryFolders();
    return tmp !== undefined && readdirSync(path.join(dir, tmp)).length > 0;
  };
  while (exitCode === undefined && !holdsTiles()) await new Promise((resolve) => setTimeout(resolve, 10));
  expect(exitCode).toBeUndefined();
  expect(temporaryFolders()).toHaveLength(1);
  expect(existsSync(out)).toBe(false);
  child.kill(signal);
  return { code: await exited, stderr };
}

test.each(["SIGINT", "SIGTERM"] as const)(
  "%s mid-build: exit 130, nothing at --out, no temporary folder left",
  async (signal) => {
    const out = path.join(dir, "tiles");
    const { code, stderr } = await buildKilledBy(signal, out);
    expect(code).toBe(130);
    expect(stderr).toMatch(/interrupted; nothing was written/);
    expect(existsSync(out)).toBe(false);
    expect(temporaryFolders()).toEqual([]);
  },
  HANG_TIMEOUT_MS,
);

test(
  "SIGKILL mid-build leaves no tile set at --out, and the next run cleans the temporary folder and succeeds",
  async () => {
    const out = path.join(dir, "tiles");
    await buildKilledBy("SIGKILL", out);
    expect(existsSync(out)).toBe(false);
    expect(temporaryFolders()).toHaveLength(1);
    const log = console.log;
    console.log = () => undefined;
    try {
      expect(await main(["build", input, "--out", out])).toBe(0);
    } finally {
      console.log = log;
    }
    expect(existsSync(path.join(out, "manifest.json"))).toBe(true);
    expect(temporaryFolders()).toEqual([]);
  },
  HANG_TIMEOUT_MS,
);
