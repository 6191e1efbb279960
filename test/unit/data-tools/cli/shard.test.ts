// A build sharded four ways (`build --shard I/4`) and merged (`merge`) is the single build: every tile byte for
// byte, the manifest equal apart from provenance.created; merge refuses parts that do not make one whole build, and
// writes nothing then.
import { existsSync } from "node:fs";
import { cp, mkdtemp, readdir, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join, relative } from "node:path";
import { jest } from "@jest/globals";
import { main } from "../../../../data-tools/cli/main.js";
import { parseShard, timeIndicesOf } from "../../../../data-tools/tiles/shard.js";

let scratch: string;
let nc: string;
const quietly = async (argv: string[]) => {
  const log = jest.spyOn(console, "log").mockImplementation(() => undefined);
  const error = jest.spyOn(console, "error").mockImplementation(() => undefined);
  const write = jest.spyOn(process.stdout, "write").mockImplementation(() => true);
  try {
    const code = await main(argv);
    return { code, errors: error.mock.calls.map((call) => String(call[0])).join("\n") };
  } finally {
    log.mockRestore();
    error.mockRestore();
    write.mockRestore();
  }
};
const build = (out: string, ...flags: string[]) => quietly(["build", nc, "--out", join(scratch, out), ...flags]);

/** Every file under dir, by path relative to it. */
async function filesOf(dir: string): Promise<Map<string, Buffer>> {
  const files = new Map<string, Buffer>();
  for (const entry of await readdir(dir, { recursive: true, withFileTypes: true })) {
    if (!entry.isFile()) continue;
    const path = join(entry.parentPath, entry.name);
    files.set(relative(dir, path), await readFile(path));
  }
  return files;
}

const withoutCreated = (text: string) => {
  const manifest = JSON.parse(text);
  delete manifest.provenance.created;
  return manifest;
};

beforeAll(async () => {
  scratch = await mkdtemp(join(tmpdir(), "typhoon-shard-"));
  nc = join(scratch, "storm.nc");
  const synth = await quietly([
    "synth",
    ...["--out", nc, "--bbox", "110,15,120,25", "--resolution", "0.5", "--levels", "1000,850,500"],
    ...["--start", "2017-08-22T00:00Z", "--end", "2017-08-23T00:00Z", "--step", "3"],
  ]);
  expect(synth.code).toBe(0);
  expect((await build("whole", "--track", "auto")).code).toBe(0);
  for (let i = 1; i <= 4; i++) expect((await build(`part${i}`, "--track", "auto", "--shard", `${i}/4`)).code).toBe(0);
}, 120_000);
afterAll(async () => {
  await rm(scratch, { recursive: true, force: true });
});

test("the parts split the nine steps into blocks of 2, 2, 2 and 3, and are not tile sets themselves", async () => {
  expect([1, 2, 3, 4].map((index) => timeIndicesOf({ index, count: 4 }, 9))).toEqual([
    [0, 1],
    [2, 3],
    [4, 5],
    [6, 7, 8],
  ]);
  const part = await filesOf(join(scratch, "part2"));
  expect(part.has("manifest.json")).toBe(false);
  expect(part.has("shard.json")).toBe(true);
  expect([...new Set([...part.keys()].filter((f) => f !== "shard.json").map((f) => f.split("/")[1]))].sort()).toEqual([
    "2",
    "3",
  ]);
});

test("merge joins the four parts into the single build: every tile byte for byte, the manifest but its date", async () => {
  const parts = [3, 1, 4, 2].map((i) => join(scratch, `part${i}`));
  expect((await quietly(["merge", ...parts, "--out", join(scratch, "merged")])).code).toBe(0);
  const whole = await filesOf(join(scratch, "whole"));
  const merged = await filesOf(join(scratch, "merged"));
  expect([...merged.keys()].sort()).toEqual([...whole.keys()].sort());
  for (const [path, bytes] of whole) {
    if (path === "manifest.json") continue;
    expect(merged.get(path)!.equals(bytes)).toBe(true);
  }
  const wholeManifest = withoutCreated(whole.get("manifest.json")!.toString("utf8"));
  expect(withoutCreated(merged.get("manifest.json")!.toString("utf8"))).toEqual(wholeManifest);
  expect(wholeManifest.track.points.filter((p: unknown) => p !== null)).toHaveLength(9);
  // The parts are left as they were.
  expect(existsSync(join(scratch, "part1", "shard.json"))).toBe(true);
});

describe("merge refuses parts that are not one whole build, and writes nothing", () => {
  const out = () => join(scratch, "refused");
  afterEach(() => expect(existsSync(out())).toBe(false));

  test("a part missing", async () => {
    const result = await quietly(["merge", ...[1, 2, 3].map((i) => join(scratch, `part${i}`)), "--out", out()]);
    expect(result.code).toBe(2);
    expect(result.errors).toContain("part 4 of 4 missing; nothing was written");
  });

  test("a part given twice", async () => {
    const parts = [1, 2, 2, 3, 4].map((i) => join(scratch, `part${i}`));
    const result = await quietly(["merge", ...parts, "--out", out()]);
    expect(result.code).toBe(1);
    expect(result.errors).toMatch(/part2: is part 2 of 4, as .*part2 is: give each part once/);
  });

  test("a part of another build (other levels), and a whole tile set given as a part", async () => {
    expect((await build("other3", "--track", "auto", "--shard", "3/4", "--levels", "1000,850")).code).toBe(0);
    const mixed = [1, 2, 4].map((i) => join(scratch, `part${i}`)).concat(join(scratch, "other3"));
    const result = await quietly(["merge", ...mixed, "--out", out()]);
    expect(result.code).toBe(1);
    expect(result.errors).toMatch(
      /other3\/shard\.json: is not a part of the same build as .*part1\/shard\.json \(its grid: not the same\)/,
    );
    const whole = await quietly(["merge", join(scratch, "whole"), "--out", out()]);
    expect(whole.code).toBe(1);
    expect(whole.errors).toContain("is missing: this is a whole tile set, not a part of one");
  });
});

test("a part whose shard.json is cut short, edited or corrupt is refused with one line naming the key", async () => {
  const record = JSON.parse(await readFile(join(scratch, "part1", "shard.json"), "utf8"));
  // eslint-disable-next-line @typescript-eslint/no-explicit-any -- a parsed record, corrupted key by key
  const cases: [string, (r: any) => void, string][] = [
    ["format", (r) => (r.format = "x"), "is not a part this tool reads"],
    ["shard", (r) => (r.shard = { index: 5, count: 4 }), "shard must be { index, count }"],
    ["timeIndices", (r) => (r.timeIndices = [0, 99]), "timeIndices must be an array of time indices in [0, 8]"],
    ["quantization", (r) => (r.variables.u.quantization[1] = null), "variables.u.quantization[1] must be"],
    ["extremes", (r) => delete r.variables.v.max, "variables.v.max must be a number"],
    ["track", (r) => r.track.points.pop(), "track.points must hold one entry per time"],
  ];
  for (const [name, corrupt, message] of cases) {
    const copy = join(scratch, `corrupt-${name}`);
    await cp(join(scratch, "part1"), copy, { recursive: true });
    const bad = structuredClone(record);
    corrupt(bad);
    await writeFile(join(copy, "shard.json"), JSON.stringify(bad));
    const parts = [copy, ...[2, 3, 4].map((i) => join(scratch, `part${i}`))];
    const result = await quietly(["merge", ...parts, "--out", join(scratch, "refused")]);
    expect([name, result.code]).toEqual([name, 1]);
    expect(result.errors).toContain(message);
    expect(existsSync(join(scratch, "refused"))).toBe(false);
  }
  await writeFile(join(scratch, "corrupt-format", "shard.json"), "{ not json");
  const result = await quietly(["merge", join(scratch, "corrupt-format"), "--out", join(scratch, "refused")]);
  expect(result.errors).toContain("shard.json: is not valid JSON");
});

test("--shard must be I/N with 1 ≤ I ≤ N, and N at most the number of time steps", async () => {
  for (const text of ["0/4", "5/4", "2", "a/b", "1/0"]) {
    expect(() => parseShard(text)).toThrow(
      `--shard must be I/N with 1 ≤ I ≤ N ≤ 10000 (2/4: the second of four parts), got ${text}`,
    );
  }
  const tooMany = await build("too-many", "--shard", "1/10");
  expect(tooMany.code).toBe(2);
  expect(tooMany.errors).toContain("--shard 1/10: the data has 9 time steps, fewer than 10 parts; use at most 9");
  expect(existsSync(join(scratch, "too-many"))).toBe(false);
});
