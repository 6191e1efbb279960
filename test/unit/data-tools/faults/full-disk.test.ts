// A disk that fills up in the middle of a build: one clear line naming --out,
// exit 1, and nothing half-written (neither the tile set nor its temporary folder).
// The disk is simulated by failing writeFile with ENOSPC after a few tiles, as
// a full file system does (checked by hand on a 512 KiB tmpfs: same message).
import { existsSync, mkdtempSync, readdirSync, rmSync } from "node:fs";
import * as realFs from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { jest } from "@jest/globals";

let writes = 0;
jest.unstable_mockModule("node:fs/promises", () => ({
  ...realFs,
  default: realFs,
  writeFile: async (...args: Parameters<typeof realFs.writeFile>) => {
    if (String(args[0]).endsWith(".png") && ++writes > 3) {
      throw Object.assign(new Error("ENOSPC: no space left on device, write"), { code: "ENOSPC" });
    }
    return realFs.writeFile(...args);
  },
}));
const { main } = await import("../../../../data-tools/cli/main.js");

const FIXTURE = fileURLToPath(new URL("../../../fixtures/era5-legacy.nc", import.meta.url));

test("a full disk mid-build: one line naming --out, exit 1, nothing left behind", async () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), "typhoon-full-"));
  const out = path.join(dir, "tiles");
  const errors: string[] = [];
  const spy = jest.spyOn(console, "error").mockImplementation((...args) => void errors.push(args.join(" ")));
  try {
    const code = await main(["build", FIXTURE, "--out", out]);
    expect(writes).toBeGreaterThan(3);
    expect(code).toBe(1);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toBe(
      `typhoon-tiles: ${out}: could not write ${errors[0].match(/could not write (\S+)/)?.[1]} of the tile set: no space left on the device (ENOSPC); nothing was written`,
    );
    expect(existsSync(out)).toBe(false);
    expect(readdirSync(dir)).toEqual([]);
  } finally {
    spy.mockRestore();
    rmSync(dir, { recursive: true, force: true });
  }
});
