import { readPlannedSlab, type SlabPlan } from "../../../../data-tools/dataset/slab.js";
import { fakeFile } from "./fake-netcdf.js";

// A stored value that names its own indices: t·10⁶ + level·10⁴ + lat·10² + lon.
const code = (t: number, k: number, y: number, x: number) => t * 1e6 + k * 1e4 + y * 1e2 + x;

function planOf(dimensions: string[], columns: number[], rows: number[], levels: number[]): SlabPlan {
  const sizes: Record<string, number> = { time: 2, level: 4, lat: 6, lon: 10 };
  const file = fakeFile("slab.nc", sizes, [
    {
      name: "u",
      dimensions,
      attributes: {},
      values: (index: number[]) => {
        const at = (name: string) => index[dimensions.indexOf(name)];
        return code(at("time"), at("level"), at("lat"), at("lon"));
      },
    },
  ]);
  const axis = (name: string) => dimensions.indexOf(name);
  return {
    file,
    variable: file.variables.find((v) => v.name === "u")!,
    layout: { time: axis("time"), vertical: axis("level"), latitude: axis("lat"), longitude: axis("lon"), extra: [] },
    columns: Int32Array.from(columns),
    rows: Int32Array.from(rows),
    levels,
    extraIndex: {},
  } as unknown as SlabPlan;
}

describe("readPlannedSlab", () => {
  // Columns that wrap and run backwards, rows stored north to south, two of four levels.
  const columns = [7, 8, 9, 0, 1, 4, 3, 2];
  const rows = [5, 4, 3, 2];
  const levels = [1, 3];

  it.each([
    ["time, level, lat, lon (longitude last: rows copied whole)", ["time", "level", "lat", "lon"]],
    ["lon, lat, time, level (ERA5's order from some tools)", ["lon", "lat", "time", "level"]],
  ])("puts every value where the output order wants it: %s", async (_, dimensions) => {
    const slab = await readPlannedSlab(planOf(dimensions, columns, rows, levels), 1);
    const expected: number[] = [];
    for (const k of levels) for (const y of rows) for (const x of columns) expected.push(code(1, k, y, x));
    expect(Array.from(slab)).toEqual(expected);
  });
});
