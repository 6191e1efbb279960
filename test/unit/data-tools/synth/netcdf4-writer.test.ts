import { mkdtempSync, readdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import h5wasm from "h5wasm/node";
import type { NcSchema } from "../../../../data-tools/synth/netcdf-schema.js";
import { writeNetcdf4 } from "../../../../data-tools/synth/netcdf4-writer.js";

let folder: string;
beforeEach(() => {
  folder = mkdtempSync(join(tmpdir(), "netcdf4-writer-"));
});
afterEach(() => rmSync(folder, { recursive: true, force: true }));

const schema: NcSchema = {
  dimensions: [
    { name: "time", size: null },
    { name: "x", size: 3 },
  ],
  attributes: [
    { name: "title", type: "char", value: "hdf5 ✓" },
    { name: "codes", type: "byte", value: [-1, 2] },
  ],
  variables: [
    { name: "time", type: "int", dimensions: ["time"] },
    { name: "x", type: "double", dimensions: ["x"] },
    { name: "s", type: "short", dimensions: ["time", "x"], attributes: [{ name: "scale", type: "float", value: 0.5 }] },
  ],
};

describe("netCDF-4 writer", () => {
  test("writes extendible record variables, attributes and netCDF-4 dimension ids", async () => {
    const path = join(folder, "out.nc");
    const records = [
      { time: [1], s: [1, -2, 3] },
      { time: [4], s: [-32768, 0, 32767] },
    ];
    expect(await writeNetcdf4(path, schema, { fixed: { x: [0.5, 1, 1.5] }, records })).toEqual({ recordCount: 2 });
    await h5wasm.ready;
    const file = new h5wasm.File(path, "r");
    try {
      expect(file.get_attribute("title", false)).toBe("hdf5 ✓");
      expect(Array.from(file.get_attribute("codes", false) as Int8Array)).toEqual([-1, 2]);
      const s = file.get("s") as InstanceType<typeof h5wasm.Dataset>;
      // h5wasm reports H5S_UNLIMITED (2⁶⁴ − 1) as a number.
      expect(s.metadata.maxshape?.[0]).toBeGreaterThan(2 ** 63);
      expect(s.metadata.maxshape?.[1]).toBe(3);
      expect(Array.from(s.value as Int16Array)).toEqual([1, -2, 3, -32768, 0, 32767]);
      expect(s.get_attached_scales(0)).toEqual(["/time"]);
      const time = file.get("time") as InstanceType<typeof h5wasm.Dataset>;
      expect(time.get_attribute("_Netcdf4Dimid", false)).toBe(0);
      expect(Array.from(time.value as Int32Array)).toEqual([1, 4]);
      expect((file.get("x") as InstanceType<typeof h5wasm.Dataset>).get_attribute("_Netcdf4Dimid", false)).toBe(1);
    } finally {
      file.close();
    }
  });

  test("a failure mid-write leaves no file behind", async () => {
    function* failing() {
      yield { time: [1], s: [1, 2, 3] };
      throw new Error("out of data");
    }
    await expect(
      writeNetcdf4(join(folder, "broken.nc"), schema, { fixed: { x: [1, 2, 3] }, records: failing() }),
    ).rejects.toThrow("out of data");
    expect(readdirSync(folder)).toEqual([]);
  });

  test("needs a coordinate variable for every dimension", async () => {
    const noCoordinate: NcSchema = {
      dimensions: [{ name: "n", size: 2 }],
      variables: [{ name: "v", type: "float", dimensions: ["n"] }],
    };
    await expect(
      writeNetcdf4(join(folder, "bad.nc"), noCoordinate, { fixed: { v: [1, 2] }, records: [] }),
    ).rejects.toThrow("dimension n needs a coordinate variable of that name");
    expect(readdirSync(folder)).toEqual([]);
  });
});
