import { spawnSync } from "node:child_process";
import { mkdir, readdir, readFile, rename, stat, writeFile } from "node:fs/promises";
import { join } from "node:path";
import { DataError, UsageError } from "../../../../data-tools/errors.js";
import { prepareOutput } from "../../../../data-tools/tiles/output.js";
import { writeTileSet } from "../../../../data-tools/tiles/writer.js";
import { analyticOptions, scratchFolder, testGrid } from "./synthetic.js";

const grid = testGrid(20, 10);
let scratch: Awaited<ReturnType<typeof scratchFolder>>;
beforeEach(async () => {
  scratch = await scratchFolder();
});
afterEach(async () => {
  await scratch.remove();
});

/** The pid of a process that has exited, as a run killed by SIGKILL leaves behind. */
function deadPid(): number {
  const child = spawnSync(process.execPath, ["-e", ""]);
  if (child.pid === undefined) throw new Error("could not start a child process");
  return child.pid;
}

async function entries() {
  return (await readdir(scratch.dir)).sort();
}

async function timesOf(dir: string): Promise<string[]> {
  return JSON.parse(await readFile(join(dir, "manifest.json"), "utf8")).times;
}

describe("an existing --out", () => {
  test("is refused without --force, before readSlab is ever called", async () => {
    const out = join(scratch.dir, "tiles");
    await mkdir(out);
    let reads = 0;
    const readSlab = async () => {
      reads++;
      return new Float32Array(0);
    };
    const options = { ...analyticOptions(out, grid, 16), readSlab };
    const run = writeTileSet(options);
    await expect(run).rejects.toBeInstanceOf(UsageError);
    await expect(run).rejects.toThrow(`--out ${out} already exists; pass --force to replace it`);
    expect(reads).toBe(0);
    expect(await entries()).toEqual(["tiles"]);
  });

  test("is replaced with --force, and no old or temporary folder is left", async () => {
    const out = join(scratch.dir, "tiles");
    await writeTileSet(analyticOptions(out, grid, 16));
    await writeFile(join(out, "stale-marker.txt"), "from the first run");
    const second = { ...analyticOptions(out, grid, 8), times: ["2020-01-01T00:00:00Z", "2020-01-01T06:00:00Z"] };
    await writeTileSet({ ...second, force: true });
    expect(await timesOf(out)).toEqual(second.times);
    await expect(stat(join(out, "stale-marker.txt"))).rejects.toThrow();
    expect(await entries()).toEqual(["tiles"]);
  });

  test("that is a non-empty folder without manifest.json is not replaced even with --force", async () => {
    const out = join(scratch.dir, "home");
    await mkdir(out);
    await writeFile(join(out, "thesis.tex"), "precious");
    await expect(prepareOutput(out, { force: true })).rejects.toThrow(/is not a tile set \(no manifest\.json\)/);
    expect(await readFile(join(out, "thesis.tex"), "utf8")).toBe("precious");
  });

  test("that is a file is refused", async () => {
    const out = join(scratch.dir, "file.txt");
    await writeFile(out, "x");
    await expect(prepareOutput(out, { force: true })).rejects.toThrow(
      new UsageError(`--out ${out} exists and is not a folder`),
    );
  });
});

describe("a run that fails", () => {
  test("in readSlab half-way leaves neither --out nor a temporary folder", async () => {
    const out = join(scratch.dir, "tiles");
    const options = analyticOptions(out, grid, 16);
    let reads = 0;
    const readSlab = async (name: string, t: number) => {
      if (++reads === 3) throw new DataError("analytic.nc", "variable u: truncated file");
      return options.readSlab(name, t);
    };
    await expect(writeTileSet({ ...options, readSlab })).rejects.toThrow("analytic.nc: variable u: truncated file");
    expect(reads).toBe(3);
    expect(await entries()).toEqual([]);
  });

  test("with --force leaves the old tile set as it was", async () => {
    const out = join(scratch.dir, "tiles");
    const options = analyticOptions(out, grid, 16);
    await writeTileSet(options);
    const readSlab = async () => {
      throw new Error("disk on fire");
    };
    await expect(writeTileSet({ ...options, times: ["2030-01-01T00:00:00Z"], force: true, readSlab })).rejects.toThrow(
      "disk on fire",
    );
    expect(await timesOf(out)).toEqual(options.times);
    expect(await entries()).toEqual(["tiles"]);
  });

  test("aborted by its signal (Ctrl-C) rejects with the abort reason and leaves nothing", async () => {
    const out = join(scratch.dir, "tiles");
    const controller = new AbortController();
    const run = writeTileSet({
      ...analyticOptions(out, grid, 16),
      signal: controller.signal,
      onProgress: (done) => {
        if (done === 2) controller.abort();
      },
    });
    await expect(run).rejects.toMatchObject({ name: "AbortError" });
    expect(await entries()).toEqual([]);
  });

  test("with an all-missing time step names the file, variable and time", async () => {
    const out = join(scratch.dir, "tiles");
    const options = analyticOptions(out, grid, 16);
    const readSlab = async (name: string, t: number) =>
      name === "v" && t === 1 ? new Float32Array(20 * 10 * 3).fill(NaN) : options.readSlab(name, t);
    const run = writeTileSet({ ...options, readSlab });
    await expect(run).rejects.toBeInstanceOf(DataError);
    await expect(run).rejects.toThrow("analytic.nc: variable v at time 2017-08-22T03:00:00Z: all values missing");
    expect(await entries()).toEqual([]);
  });

  test("with a slab of the wrong size says how many values came and how many were expected", async () => {
    const options = analyticOptions(join(scratch.dir, "tiles"), grid, 16);
    await expect(writeTileSet({ ...options, readSlab: async () => new Float32Array(7) })).rejects.toThrow(
      "analytic.nc: variable u at time 2017-08-22T00:00:00Z: read 7 values, expected 600 (longitude × latitude × levels)",
    );
  });

  test("with infinite values refuses them rather than quantizing to garbage", async () => {
    const options = analyticOptions(join(scratch.dir, "tiles"), grid, 16);
    const readSlab = async () => new Float32Array(600).fill(Infinity, 0, 1);
    await expect(writeTileSet({ ...options, readSlab })).rejects.toThrow(/holds infinite values/);
  });
});

describe("leftovers of killed runs", () => {
  test("a temporary folder of a dead process is removed by the next run; one of a live process is kept", async () => {
    const names = [
      `.tiles.tmp-${deadPid()}-0badf00d`,
      `.tiles.tmp-${process.ppid}-0123abcd`,
      `.other.tmp-${deadPid()}-0badf00d`,
    ];
    for (const name of names) await mkdir(join(scratch.dir, name));
    await writeFile(join(scratch.dir, names[0], "u.png"), "half a tile");
    await writeTileSet(analyticOptions(join(scratch.dir, "tiles"), grid, 16));
    expect(await entries()).toEqual([names[2], names[1], "tiles"]);
  });

  test("an old tile set moved aside by a run killed between its two renames is put back", async () => {
    const out = join(scratch.dir, "tiles");
    await writeTileSet(analyticOptions(out, grid, 16));
    await rename(out, join(scratch.dir, `.tiles.old-${deadPid()}-00ff00ff`));
    const prepared = await prepareOutput(out, { force: true });
    await prepared.abort();
    expect(await timesOf(out)).toEqual(analyticOptions(out, grid, 16).times);
    expect(await entries()).toEqual(["tiles"]);
  });
});

describe("prepareOutput", () => {
  test("names its temporary folder .<name>.tmp-<pid>-<random> beside --out and removes it on abort", async () => {
    const prepared = await prepareOutput(join(scratch.dir, "tiles"));
    expect(prepared.tmpDir).toMatch(new RegExp(`/\\.tiles\\.tmp-${process.pid}-[0-9a-f]{8}$`));
    expect(await entries()).toHaveLength(1);
    await prepared.abort();
    await prepared.abort();
    expect(await entries()).toEqual([]);
  });

  test("commit renames the temporary folder to --out", async () => {
    const out = join(scratch.dir, "tiles");
    const prepared = await prepareOutput(out);
    await writeFile(join(prepared.tmpDir, "manifest.json"), "{}");
    await prepared.commit();
    expect(await entries()).toEqual(["tiles"]);
    expect(await readFile(join(out, "manifest.json"), "utf8")).toBe("{}");
  });

  test("commit refuses an --out that appeared while the run worked (without --force)", async () => {
    const out = join(scratch.dir, "tiles");
    const prepared = await prepareOutput(out);
    await mkdir(out);
    await expect(prepared.commit()).rejects.toThrow(
      new UsageError(`--out ${out} already exists; pass --force to replace it`),
    );
    await prepared.abort();
    expect(await entries()).toEqual(["tiles"]);
  });

  test("a missing parent folder is a usage error naming --out", async () => {
    const out = join(scratch.dir, "no", "such", "tiles");
    await expect(prepareOutput(out)).rejects.toThrow(
      new UsageError(`--out ${out}: the folder ${join(scratch.dir, "no", "such")} does not exist`),
    );
  });

  test("a parent that is a file is a usage error naming --out", async () => {
    const parent = join(scratch.dir, "file.txt");
    await writeFile(parent, "x");
    await expect(prepareOutput(join(parent, "tiles"))).rejects.toThrow(
      new UsageError(`--out ${join(parent, "tiles")}: ${parent} is not a folder`),
    );
  });
});
