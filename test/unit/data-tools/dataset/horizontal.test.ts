import { DataError } from "../../../../data-tools/errors.js";
import { contiguousRuns, selectLatitude, selectLongitude } from "../../../../data-tools/dataset/horizontal.js";
import { range } from "./fake-netcdf.js";

const ACROSS_180 = { west: 170, south: 0, east: -170, north: 30 };

describe("longitude", () => {
  test("0..360 global grid: 170,0,-170,30 reads 170 … 190 from one contiguous range", () => {
    const selection = selectLongitude(range(0, 2.5, 144), ACROSS_180, "g.nc", "lon");
    expect(selection.global).toBe(true);
    expect(selection.axis).toEqual({ start: 170, step: 2.5, count: 9 });
    expect(Array.from(selection.indices)).toEqual(range(68, 1, 9));
    expect(contiguousRuns(selection.indices)).toHaveLength(1);
  });

  test("−180..180 global grid: the seam inside the bbox is read as two column ranges and joined", () => {
    const selection = selectLongitude(range(-180, 2.5, 144), ACROSS_180, "g.nc", "lon");
    expect(selection.axis).toEqual({ start: 170, step: 2.5, count: 9 });
    expect(Array.from(selection.indices)).toEqual([140, 141, 142, 143, 0, 1, 2, 3, 4]);
    expect(contiguousRuns(selection.indices)).toEqual([
      { outStart: 0, length: 4, storageMin: 140, direction: 1 },
      { outStart: 4, length: 5, storageMin: 0, direction: 1 },
    ]);
    expect(selection.conversion).toMatch(/joined across the storage seam/);
  });

  test("a −10..10 bbox on a 0..360 grid is written as −10 … 10", () => {
    const selection = selectLongitude(range(0, 1, 360), { west: -10, south: 0, east: 10, north: 5 }, "g.nc", "lon");
    expect(selection.axis).toEqual({ start: -10, step: 1, count: 21 });
    expect(selection.indices[0]).toBe(350);
    expect(selection.indices[10]).toBe(0);
    expect(selection.conversion).toMatch(/written as -10 … 10/);
  });

  test("a regional grid past 180 (170 … 190) keeps its representation for a −170 east edge", () => {
    const selection = selectLongitude(range(170, 1, 21), { west: 175, south: 0, east: -175, north: 30 }, "h.nc", "lon");
    expect(selection.axis).toEqual({ start: 175, step: 1, count: 11 });
    expect(Array.from(selection.indices)).toEqual(range(5, 1, 11));
  });

  test("a regional −180..180 grid is written in a 0..360 bbox's representation", () => {
    const selection = selectLongitude(
      range(-100, 0.5, 41),
      { west: 262, south: 0, east: 265, north: 1 },
      "r.nc",
      "lon",
    );
    expect(selection.axis).toEqual({ start: 262, step: 0.5, count: 7 });
    // 262° is −98°, storage index 4.
    expect(Array.from(selection.indices)).toEqual(range(4, 1, 7));
  });

  test("a crop across the antimeridian stored −180..180 (165 … 179.75, −180 … −165) is one contiguous grid", () => {
    // As xarray writes ((lon + 180) % 360) − 180 on a 0.25° crop from 165° E to 195° E.
    const stored = range(165, 0.25, 121).map((lon) => (lon >= 180 ? lon - 360 : lon));
    expect(stored.slice(59, 62)).toEqual([179.75, -180, -179.75]);
    const selection = selectLongitude(stored, undefined, "crop.nc", "longitude");
    expect(selection.axis).toEqual({ start: 165, step: 0.25, count: 121 });
    expect(Array.from(selection.indices)).toEqual(range(0, 1, 121));
    expect(selection.conversion).toMatch(/unwrapped across the antimeridian \(a jump of ∓360° at index 60\)/);
    // With a bbox in either representation.
    const cut = selectLongitude(stored, { west: 178, south: 0, east: -178, north: 30 }, "crop.nc", "longitude");
    expect(cut.axis).toEqual({ start: 178, step: 0.25, count: 17 });
    expect(cut.indices[0]).toBe(52);
    // Stored east to west, the jump is +360.
    const reversed = selectLongitude([...stored].reverse(), undefined, "crop.nc", "longitude");
    expect(reversed.axis).toEqual({ start: 165, step: 0.25, count: 121 });
    expect(reversed.indices[0]).toBe(120);
  });

  test("a really non-monotonic longitude is still refused: two jumps, or a jump that skips columns", () => {
    const twoJumps = [170, 175, -180, -175, 170, 175];
    expect(() => selectLongitude(twoJumps, undefined, "bad.nc", "lon")).toThrow(/is not monotonic/);
    const gap = [170, 175, -175, -170];
    expect(() => selectLongitude(gap, undefined, "bad.nc", "lon")).toThrow(
      /is not monotonic \(at index 2: 175 then -175\)/,
    );
  });

  test("a grid stored 0 … 360 inclusive is global with the duplicate column left out", () => {
    const selection = selectLongitude(range(0, 90, 5), undefined, "g.nc", "lon");
    expect(selection.global).toBe(true);
    expect(selection.axis.count).toBe(4);
  });

  test("a bbox outside the data is refused with the data's extent", () => {
    expect(() =>
      selectLongitude(range(100, 1, 31), { west: 0, south: 0, east: 20, north: 10 }, "r.nc", "longitude"),
    ).toThrow("r.nc: --bbox 0,0,20,10 is outside the data (its longitude covers 100 … 130)");
  });
});

describe("latitude", () => {
  test("north→south storage is flipped to south→north and cropped", () => {
    const selection = selectLatitude(
      range(25, -0.5, 21),
      { west: 0, south: 16, east: 1, north: 20 },
      "a.nc",
      "latitude",
    );
    expect(selection.axis).toEqual({ start: 16, step: 0.5, count: 9 });
    // Storage index of 16° is 18 (25 − 18 × 0.5), of 20° is 10.
    expect(Array.from(selection.indices)).toEqual(range(18, -1, 9));
    expect(selection.conversion).toBe("latitude: flipped to south→north");
  });

  test("a bbox north of the data is refused", () => {
    expect(() => selectLatitude(range(10, 1, 11), { west: 0, south: 40, east: 1, north: 50 }, "a.nc", "lat")).toThrow(
      /a\.nc: --bbox 0,40,1,50 is outside the data \(its latitude covers 10 … 20\)/,
    );
  });
});

describe("coordinate checks", () => {
  test.each([
    [[10, 11, 13, 14], /coordinate "lat" is not regularly spaced \(step 2 at index 2, 1 before\)/],
    [[10, 11, 11, 12], /coordinate "lat" has a duplicated value 11 at index 2/],
    [[10, 11, 12, 11], /coordinate "lat" is not monotonic \(at index 3: 12 then 11\)/],
    [[10, NaN, 12], /coordinate "lat" has a missing value at index 1/],
  ])("%j is refused", (values, message) => {
    expect(() => selectLatitude(values, undefined, "bad.nc", "lat")).toThrow(DataError);
    expect(() => selectLatitude(values, undefined, "bad.nc", "lat")).toThrow(message);
  });

  test("float32 rounding in a 0.1° axis is still regular", () => {
    const values = Float32Array.from(range(100, 0.1, 301));
    expect(selectLongitude(values, undefined, "f.nc", "lon").axis.count).toBe(301);
  });
});
