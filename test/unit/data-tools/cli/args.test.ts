// The command line's shared parts: flag parsing, and the flags every subcommand takes worded once.
import { jest } from "@jest/globals";
import { SHARED_FLAGS, formatHelp, parseArgs } from "../../../../data-tools/cli/args.js";
import { main } from "../../../../data-tools/cli/main.js";

/** Runs the tool with everything it prints captured (build writes to process.stdout, the others to the console). */
async function runTool(argv: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const log = jest.spyOn(console, "log").mockImplementation((...args: unknown[]) => void out.push(args.join(" ")));
  const error = jest.spyOn(console, "error").mockImplementation((...args: unknown[]) => void err.push(args.join(" ")));
  const write = jest.spyOn(process.stdout, "write").mockImplementation((text: string | Uint8Array) => {
    out.push(String(text).replace(/\n$/, ""));
    return true;
  });
  try {
    const code = await main(argv);
    return { code, stdout: out.join("\n"), stderr: err.join("\n") };
  } finally {
    log.mockRestore();
    error.mockRestore();
    write.mockRestore();
  }
}

/** The help line of one flag, e.g. "  --force                     replace --out if it exists". */
const lineOf = (help: string, flag: string) => help.split("\n").find((line) => line.startsWith(`  --${flag} `));

describe("parseArgs", () => {
  const FLAGS = {
    out: { type: "string", valueName: "DIR", description: "where" },
    count: { type: "number", description: "how many", default: 3 },
    force: SHARED_FLAGS.force,
  } as const;

  test("--name value, --name=value, booleans, defaults and positional arguments after --", () => {
    const { positional, values } = parseArgs(["a.nc", "--out", "x", "--force", "--count=5", "--", "--b"], FLAGS, "cmd");
    expect(positional).toEqual(["a.nc", "--b"]);
    expect(values).toEqual({ out: "x", force: true, count: 5 });
    expect(parseArgs([], FLAGS, "cmd").values).toEqual({ count: 3 });
  });

  test("--help is known to every command without being declared", () => {
    expect(parseArgs(["--help"], FLAGS, "cmd").values.help).toBe(true);
    expect(() => parseArgs(["--hlep"], FLAGS, "cmd")).toThrow(
      "cmd: unknown option --hlep (known: --out, --count, --force, --help)",
    );
    expect(() => parseArgs(["--help=yes"], FLAGS, "cmd")).toThrow("cmd: --help takes no value");
  });

  test("a missing value and a number that is not one are usage errors naming the flag", () => {
    expect(() => parseArgs(["--out"], FLAGS, "cmd")).toThrow("cmd: --out needs a value (DIR)");
    expect(() => parseArgs(["--count", "many"], FLAGS, "cmd")).toThrow('cmd: --count must be a number, got "many"');
  });

  test("formatHelp lists the flags with their values and defaults, --help last", () => {
    expect(formatHelp("cmd [options]", FLAGS).split("\n")).toEqual([
      "usage: cmd [options]",
      "",
      "options:",
      "  --out DIR                   where",
      "  --count NUMBER              how many (default 3)",
      "  --force                     replace --out if it exists",
      "  --help                      print this help",
    ]);
  });
});

describe("the shared flags read the same in every subcommand", () => {
  test.each(["build", "inspect", "synth"])(
    "%s --help exits 0 and words --help as every other command",
    async (name) => {
      const { code, stdout, stderr } = await runTool([name, "--help"]);
      expect([code, stderr]).toEqual([0, ""]);
      expect(stdout).toMatch(new RegExp(`^usage: typhoon-tiles ${name} `));
      expect(lineOf(stdout, "help")).toBe(`  --help`.padEnd(30) + SHARED_FLAGS.help.description);
    },
  );

  test("build and synth, which write --out, word --force alike; inspect has none", async () => {
    const forceLine = `  --force`.padEnd(30) + SHARED_FLAGS.force.description;
    expect(lineOf((await runTool(["build", "--help"])).stdout, "force")).toBe(forceLine);
    expect(lineOf((await runTool(["synth", "--help"])).stdout, "force")).toBe(forceLine);
    expect(lineOf((await runTool(["inspect", "--help"])).stdout, "force")).toBeUndefined();
    const bad = await runTool(["inspect", "--force"]);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toBe("typhoon-tiles: inspect: unknown option --force (known: --json, --help)");
  });

  test("the tool's own help lists the commands and --help and --version in the same words", async () => {
    const bare = await runTool([]);
    expect(bare.code).toBe(2);
    expect(lineOf(bare.stdout, "help")).toBe(`  --help`.padEnd(30) + SHARED_FLAGS.help.description);
    expect(lineOf(bare.stdout, "version")).toBe(`  --version`.padEnd(30) + "print the version");
    for (const spelling of ["--help", "-h", "help"]) expect((await runTool([spelling])).stdout).toBe(bare.stdout);
    expect((await runTool(["--help"])).code).toBe(0);
    expect((await runTool(["-v"])).stdout).toMatch(/^\d+\.\d+\.\d+/);
  });
});
