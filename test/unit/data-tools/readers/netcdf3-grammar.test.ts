// The NetCDF3 grammar is written once and used by both sides: a header the sample's writer encodes is the header
// the reader parses, in both formats the writer knows.
import {
  TYPE_NAMES,
  TYPE_SIZE_BYTES,
  padTo4,
  typeCode,
  typeName,
} from "../../../../data-tools/readers/netcdf3-grammar.js";
import { parseHeader3 } from "../../../../data-tools/readers/netcdf3-header.js";
import type { NcSchema } from "../../../../data-tools/synth/netcdf-schema.js";
import { encodeHeader } from "../../../../data-tools/synth/netcdf3-header.js";

const SCHEMA: NcSchema = {
  dimensions: [
    { name: "time", size: null },
    { name: "level", size: 3 },
    { name: "longitude", size: 5 },
  ],
  attributes: [
    { name: "Conventions", type: "char", value: "CF-1.6" },
    { name: "version", type: "short", value: [1, 2, 3] },
  ],
  variables: [
    { name: "level", type: "int", dimensions: ["level"], attributes: [{ name: "units", type: "char", value: "hPa" }] },
    { name: "longitude", type: "float", dimensions: ["longitude"] },
    {
      name: "u",
      type: "short",
      dimensions: ["time", "level", "longitude"],
      attributes: [{ name: "scale_factor", type: "double", value: 0.01 }],
    },
    { name: "flag", type: "byte", dimensions: ["time"] },
  ],
};

test.each([
  ["classic", 1],
  ["64bit-offset", 2],
] as const)("a %s header the writer encodes parses back to the same schema and offsets", (format, version) => {
  const { bytes, layout, numrecsOffset } = encodeHeader(SCHEMA, format);
  const header = parseHeader3(new Uint8Array(bytes));
  expect(header.version).toBe(version);
  expect(numrecsOffset).toBe(4);
  expect(header.recordCount).toBe(0);
  expect(header.dimensions).toEqual([
    { name: "time", size: 0 },
    { name: "level", size: 3 },
    { name: "longitude", size: 5 },
  ]);
  expect(header.globalAttributes).toEqual({ Conventions: "CF-1.6", version: [1, 2, 3] });
  expect(header.variables.map(({ name, type, dimensionIds }) => ({ name, type, dimensionIds }))).toEqual([
    { name: "level", type: "int", dimensionIds: [1] },
    { name: "longitude", type: "float", dimensionIds: [2] },
    { name: "u", type: "short", dimensionIds: [0, 1, 2] },
    { name: "flag", type: "byte", dimensionIds: [0] },
  ]);
  expect(header.variables[0].attributes).toEqual({ units: "hPa" });
  expect(header.variables[2].attributes).toEqual({ scale_factor: 0.01 });
  expect(header.variables.map((variable) => variable.beginByte)).toEqual(layout.map((entry) => entry.beginBytes));
  // The first variable's data starts right after the header, on a 4-byte boundary.
  expect(layout[0].beginBytes).toBe(bytes.length);
  expect(bytes.length % 4).toBe(0);
});

test("type codes and sizes: the 11 types of CDF-5, the first six the classic ones", () => {
  expect(TYPE_NAMES.slice(0, 6)).toEqual(["byte", "char", "short", "int", "float", "double"]);
  TYPE_NAMES.forEach((name, index) => {
    expect(typeCode(name)).toBe(index + 1);
    expect(typeName(index + 1)).toBe(name);
  });
  expect(TYPE_NAMES.map((name) => TYPE_SIZE_BYTES[name])).toEqual([1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8]);
  expect(() => typeName(12)).toThrow("unknown nc_type 12");
  expect(() => typeName(0)).toThrow("unknown nc_type 0");
});

test("padding rounds up to 4 bytes, also past 2 GiB where a 32-bit mask would wrap", () => {
  expect([0, 1, 2, 3, 4, 5, 8].map(padTo4)).toEqual([0, 4, 4, 4, 4, 8, 8]);
  expect(padTo4(2 ** 31 + 1)).toBe(2 ** 31 + 4);
  expect(padTo4(5 * 2 ** 32 + 6)).toBe(5 * 2 ** 32 + 8);
});
