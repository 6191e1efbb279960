import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { NetCDFReader } from "netcdfjs";
import type { NcSchema } from "../../../../data-tools/synth/netcdf-schema.js";
import { writeNetcdf3 } from "../../../../data-tools/synth/netcdf3-writer.js";

let folder: string;
beforeEach(() => {
  folder = mkdtempSync(join(tmpdir(), "netcdf3-writer-"));
});
afterEach(() => rmSync(folder, { recursive: true, force: true }));

const schema: NcSchema = {
  dimensions: [
    { name: "time", size: null },
    { name: "x", size: 3 },
    { name: "y", size: 2 },
  ],
  attributes: [
    { name: "title", type: "char", value: "writer test" },
    { name: "offsets", type: "short", value: [-7, 300, 5] },
    { name: "scale", type: "double", value: 0.125 },
  ],
  variables: [
    {
      name: "x",
      type: "float",
      dimensions: ["x"],
      attributes: [{ name: "units", type: "char", value: "degrees_east" }],
    },
    { name: "grid", type: "double", dimensions: ["y", "x"] },
    { name: "time", type: "int", dimensions: ["time"] },
    // 3 shorts = 6 bytes: each record slab is padded to 8.
    {
      name: "odd",
      type: "short",
      dimensions: ["time", "x"],
      attributes: [{ name: "flag", type: "byte", value: [-1] }],
    },
    { name: "signed", type: "byte", dimensions: ["time", "x"] },
    { name: "field", type: "float", dimensions: ["time", "y", "x"] },
  ],
};

const records = [
  { time: [10], odd: [1, -2, 32767], signed: [-1, -128, 127], field: [0.5, 1.5, 2.5, 3.5, 4.5, 5.5] },
  { time: [13], odd: [-32768, 0, 7], signed: [0, 1, -2], field: [-1, -2, -3, -4, -5, -6] },
];

/** netcdfjs reads bytes as unsigned and returns each record slab with its padding. */
const signedByte = (value: number) => (value << 24) >> 24;

describe.each(["classic", "64bit-offset"] as const)("NetCDF3 writer, %s", (format) => {
  test("netcdfjs reads back dimensions, attributes and exact values", async () => {
    const path = join(folder, "out.nc");
    const result = await writeNetcdf3(
      path,
      schema,
      { fixed: { x: new Float32Array([100.25, 100.5, 100.75]), grid: [1, 2, 3, 4, 5, 6.000001] }, records },
      { format },
    );
    expect(result.recordCount).toBe(2);
    const reader = new NetCDFReader(readFileSync(path));
    expect(reader.version).toBe(format === "classic" ? "classic format" : "64-bit offset format");
    expect(reader.dimensions.map((dimension) => dimension.name)).toEqual(["time", "x", "y"]);
    expect(reader.recordDimension.length).toBe(2);
    expect(reader.getAttribute("title")).toBe("writer test");
    expect(reader.getAttribute("offsets")).toEqual([-7, 300, 5]);
    expect(reader.getAttribute("scale")).toBe(0.125);
    const x = reader.variables.find((variable) => variable.name === "x");
    expect(x?.attributes).toEqual([{ name: "units", type: "char", value: "degrees_east" }]);
    expect(reader.getDataVariable("x")).toEqual([100.25, 100.5, 100.75]);
    expect(reader.getDataVariable("grid")).toEqual([1, 2, 3, 4, 5, 6.000001]);
    expect(reader.getDataVariable("time")).toEqual([10, 13]);
    const odd = reader.getDataVariable("odd") as number[][];
    expect(odd.map((slab) => slab.slice(0, 3))).toEqual([records[0].odd, records[1].odd]);
    const signed = reader.getDataVariable("signed") as number[][];
    expect(signed.map((slab) => slab.slice(0, 3).map(signedByte))).toEqual([records[0].signed, records[1].signed]);
    expect(reader.getDataVariable("field")).toEqual([records[0].field, records[1].field]);
  });
});

describe("NetCDF3 writer", () => {
  test("one record variable: records are not padded (as netCDF-C lays them out)", async () => {
    const path = join(folder, "single.nc");
    const single: NcSchema = {
      dimensions: [
        { name: "t", size: null },
        { name: "n", size: 3 },
      ],
      variables: [{ name: "s", type: "short", dimensions: ["t", "n"] }],
    };
    await writeNetcdf3(path, single, { fixed: {}, records: [{ s: [1, 2, 3] }, { s: [-4, 5, 6] }] });
    const bytes = readFileSync(path);
    const reader = new NetCDFReader(bytes);
    const begin = reader.variables[0].offset;
    expect(bytes.length).toBe(begin + 2 * 6);
    const values = Array.from({ length: 6 }, (_, index) => bytes.readInt16BE(begin + 2 * index));
    expect(values).toEqual([1, 2, 3, -4, 5, 6]);
    expect(bytes.readInt32BE(4)).toBe(2);
  });

  test("a failure mid-write leaves no target file and no temporary file", async () => {
    const path = join(folder, "broken.nc");
    function* failing() {
      yield records[0];
      throw new Error("disk on fire");
    }
    await expect(
      writeNetcdf3(path, schema, { fixed: { x: [1, 2, 3], grid: [1, 2, 3, 4, 5, 6] }, records: failing() }),
    ).rejects.toThrow("disk on fire");
    expect(readdirSync(folder)).toEqual([]);
  });

  test("a failure leaves an existing target as it was", async () => {
    const path = join(folder, "kept.nc");
    writeFileSync(path, "previous");
    await expect(
      writeNetcdf3(path, schema, {
        fixed: { x: [1, 2, 3], grid: [1, 2, 3, 4, 5, 6] },
        records: [{ ...records[0], odd: [1, 2] }],
      }),
    ).rejects.toThrow("odd: expected 3 values, got 2");
    expect(readFileSync(path, "utf8")).toBe("previous");
    expect(readdirSync(folder)).toEqual(["kept.nc"]);
  });

  test("refuses integers that do not fit their type instead of wrapping them", async () => {
    const path = join(folder, "range.nc");
    await expect(
      writeNetcdf3(path, schema, {
        fixed: { x: [1, 2, 3], grid: [1, 2, 3, 4, 5, 6] },
        records: [{ ...records[0], signed: [1, 200, 3] }],
      }),
    ).rejects.toThrow("signed: value 200 at index 1 is not a byte");
    expect(existsSync(path)).toBe(false);
  });

  test("rejects a schema whose UNLIMITED dimension is not first", async () => {
    const bad: NcSchema = {
      dimensions: [
        { name: "t", size: null },
        { name: "n", size: 2 },
      ],
      variables: [{ name: "v", type: "float", dimensions: ["n", "t"] }],
    };
    await expect(writeNetcdf3(join(folder, "bad.nc"), bad, { fixed: {}, records: [] })).rejects.toThrow(
      "the UNLIMITED dimension t must come first",
    );
  });
});
