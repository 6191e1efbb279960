import * as Cesium from "cesium";
import { HEIGHT_TABLE_SIZE } from "../../../../lib/volume/volumeTypes";
import {
  createLayout,
  fillHeightTable,
  isEmptyBox,
  textureCoordinates,
  updateLayout,
} from "../../../../lib/volume/volumeLayout";

const D = Math.PI / 180;
// Cesium's own terrain exaggeration (exported at run time, missing from Cesium.d.ts).
const { VerticalExaggeration } = Cesium as unknown as {
  VerticalExaggeration: { getHeight(heightM: number, exaggeration: number, relativeHeightM: number): number };
};
// The sample typhoon's heights (m) of 1000, 850, 700, 500, 300 and 200 hPa: irregular spacing.
const heights = [110.9, 1457.3, 3012.2, 5574.4, 9164.0, 11784.0];
const bounds = { west: 104.5, south: 9.5, east: 130.5, north: 30.5, minimumHeightM: 110.9, maximumHeightM: 11784.0 };
const size: [number, number, number] = [26, 21, 6];
const uvw = new Float64Array(3);

describe("height table", () => {
  test("is exact at the table nodes that fall on levels and monotonic between", () => {
    const table = new Float32Array(HEIGHT_TABLE_SIZE);
    fillHeightTable(heights, table);
    expect(table[0]).toBe(0);
    expect(table[HEIGHT_TABLE_SIZE - 1]).toBe(heights.length - 1);
    for (let i = 1; i < table.length; i++) expect(table[i]).toBeGreaterThan(table[i - 1]);
  });

  test("maps each level's height to its texel centre within 0.02 texels", () => {
    const layout = createLayout();
    updateLayout(layout, bounds, size, heights, {}, 1, 1, 0);
    heights.forEach((h, k) => {
      textureCoordinates(layout, 117 * D, 20 * D, h, uvw);
      expect(Math.abs(uvw[2] * size[2] - (k + 0.5))).toBeLessThan(0.02);
    });
  });
});

describe("layout", () => {
  test("cell centres land on texel centres in x and y", () => {
    const layout = createLayout();
    updateLayout(layout, bounds, size, heights, {}, 30, 1, 0);
    textureCoordinates(layout, 105 * D, 10 * D, 30 * heights[0], uvw);
    expect(uvw[0] * size[0]).toBeCloseTo(0.5, 9);
    expect(uvw[1] * size[1]).toBeCloseTo(0.5, 9);
    expect(uvw[2] * size[2]).toBeCloseTo(0.5, 4);
  });

  test("drawn heights follow heightExaggeration and then Cesium's vertical exaggeration", () => {
    const layout = createLayout();
    updateLayout(layout, bounds, size, heights, {}, 30, 2, 1000);
    const drawn = VerticalExaggeration.getHeight(30 * 11784.0, 2, 1000);
    expect(layout.box.maximumHeightM).toBeCloseTo(drawn, 6);
    // And back: the top of the box reads the top level.
    textureCoordinates(layout, 117 * D, 20 * D, drawn, uvw);
    expect(uvw[2] * size[2]).toBeCloseTo(5.5, 4);
  });

  test("clip narrows the box in longitude, latitude and height, and a clip outside the data empties it", () => {
    const layout = createLayout();
    updateLayout(layout, bounds, size, heights, { west: 110, north: 25, maximumHeightM: 5000 }, 10, 1, 0);
    expect(layout.box.west / D).toBeCloseTo(110, 9);
    expect(layout.box.east / D).toBeCloseTo(130.5, 9);
    expect(layout.box.north / D).toBeCloseTo(25, 9);
    expect(layout.box.maximumHeightM).toBeCloseTo(50_000, 6);
    expect(isEmptyBox(layout.box)).toBe(false);
    updateLayout(layout, bounds, size, heights, { west: 140, east: 150 }, 10, 1, 0);
    expect(isEmptyBox(layout.box)).toBe(true);
  });

  test("a domain across the antimeridian takes clips given either side of 180°", () => {
    const across = { ...bounds, west: 164.5, east: 195.5 };
    const layout = createLayout();
    updateLayout(layout, across, [31, 21, 6], heights, { west: 170, east: -172 }, 1, 1, 0);
    expect(layout.box.west / D).toBeCloseTo(170, 9);
    expect(layout.box.east / D).toBeCloseTo(188, 9);
    updateLayout(layout, across, [31, 21, 6], heights, { west: 170, east: 188 }, 1, 1, 0);
    expect(layout.box.east / D).toBeCloseTo(188, 9);
    // −179° (181°) is the centre of cell 16, 16.5 cells east of the west edge (164.5°).
    textureCoordinates(layout, -179 * D, 20 * D, 5000, uvw);
    expect(uvw[0] * 31).toBeCloseTo(16.5, 9);
  });
});
