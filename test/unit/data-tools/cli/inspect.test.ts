import { jest } from "@jest/globals";
import { mkdtemp, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { main } from "../../../../data-tools/cli/main.js";

const fixture = (name: string) => fileURLToPath(new URL(`../../../fixtures/${name}`, import.meta.url));

/** Runs the tool with console.log / console.error captured. */
async function runTool(argv: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const log = jest.spyOn(console, "log").mockImplementation((...args: unknown[]) => void out.push(args.join(" ")));
  const error = jest.spyOn(console, "error").mockImplementation((...args: unknown[]) => void err.push(args.join(" ")));
  try {
    const code = await main(argv);
    return { code, stdout: out.join("\n"), stderr: err.join("\n") };
  } finally {
    log.mockRestore();
    error.mockRestore();
  }
}

describe("typhoon-tiles inspect", () => {
  it("shows the level a CF scalar coordinate gives a variable without a vertical dimension", async () => {
    const { code, stdout } = await runTool(["inspect", fixture("ncep-monthly-200hpa.nc")]);
    expect(code).toBe(0);
    expect(stdout).toMatch(/^ {4}uwnd\(time, lat, lon\)\s+float\s+m\/s\s+eastward_wind\s+u\s+level = 200 hPa$/m);
  });

  it("prints format, dimensions, variables and roles as text", async () => {
    const { code, stdout, stderr } = await runTool(["inspect", fixture("era5-legacy.nc"), fixture("era5-cds-new.nc")]);
    expect(code).toBe(0);
    expect(stderr).toBe("");
    expect(stdout).toContain("era5-legacy.nc  (netcdf3-64bit-offset)");
    expect(stdout).toMatch(/^ {4}time = UNLIMITED \(3 now\)$/m);
    expect(stdout).toMatch(/^ {4}u\(time, level, latitude, longitude\)\s+short\s+m s\*\*-1\s+eastward_wind\s+u$/m);
    expect(stdout).toContain("era5-cds-new.nc  (netcdf4)");
    expect(stdout).toMatch(
      /^ {4}w\(valid_time, pressure_level, latitude, longitude\)\s+float\s+Pa s\*\*-1\s+lagrangian_tendency_of_air_pressure\s+omega$/m,
    );
    expect(stdout).toMatch(/^ {4}expver\(valid_time\)\s+string\s+-\s+-\s+-$/m);
    expect(stdout).toMatch(/^ {4}number\(\)\s+int64\s+1\s+realization\s+-$/m);
  });

  it("prints one JSON array with an object per file", async () => {
    const { code, stdout } = await runTool(["inspect", "--json", fixture("uwnd.nc"), fixture("ensemble.nc")]);
    expect(code).toBe(0);
    const files = JSON.parse(stdout);
    expect(files).toHaveLength(2);
    expect(files[0]).toMatchObject({
      format: "netcdf3-classic",
      dimensions: [{ name: "time", size: 2, unlimited: true }, {}, {}, {}],
    });
    expect(files[0].variables.find((v: { name: string }) => v.name === "uwnd")).toEqual({
      name: "uwnd",
      dimensions: ["time", "level", "lat", "lon"],
      shape: [2, 3, 73, 144],
      type: "short",
      units: "m/s",
      standardName: "eastward_wind",
      longName: "4xDaily U-wind",
      role: "u",
      scalarLevel: null,
    });
    expect(files[1].variables.find((v: { name: string }) => v.name === "number").role).toBe("ensemble");
  });

  it("exits 1 with one line naming a file that is not NetCDF", async () => {
    const dir = await mkdtemp(join(tmpdir(), "typhoon-inspect-"));
    try {
      const path = join(dir, "notes.txt");
      await writeFile(path, "hello world");
      const { code, stdout, stderr } = await runTool(["inspect", fixture("uwnd.nc"), path]);
      expect(code).toBe(1);
      expect(stdout).toBe("");
      expect(stderr.split("\n")).toEqual([
        `typhoon-tiles: ${path}: not a NetCDF or HDF5 file (starts with "hello wo")`,
      ]);
    } finally {
      await rm(dir, { recursive: true, force: true });
    }
  });

  it("prints help, and exits 2 without a file or with an unknown flag", async () => {
    const help = await runTool(["inspect", "--help"]);
    expect(help.code).toBe(0);
    expect(help.stdout).toMatch(/^usage: typhoon-tiles inspect FILE\.\.\. \[--json\]/);
    expect(help.stdout).toContain("--json");
    const none = await runTool(["inspect"]);
    expect(none.code).toBe(2);
    expect(none.stderr).toMatch(/inspect: name at least one NetCDF file/);
    const bad = await runTool(["inspect", "--jsn", fixture("uwnd.nc")]);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/unknown option --jsn/);
  });
});
