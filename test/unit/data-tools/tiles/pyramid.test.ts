import { downsample, extractTile, pyramidLevels, tileRanges } from "../../../../data-tools/tiles/pyramid.js";

function grid(nx: number, ny: number) {
  return { longitude: { start: 0, step: 0.25, count: nx }, latitude: { start: -90, step: 0.25, count: ny } };
}

describe("pyramidLevels", () => {
  test("the Hato domain (121 × 101) is one level: the grid itself in one tile", () => {
    expect(pyramidLevels(grid(121, 101))).toEqual([
      {
        longitude: { start: 0, step: 0.25, count: 121 },
        latitude: { start: -90, step: 0.25, count: 101 },
        tilesX: 1,
        tilesY: 1,
        factor: 1,
      },
    ]);
  });

  test("a global 0.25° grid (1440 × 721) is 4 levels; level 0 is 180 × 91 columns at 2° in one tile", () => {
    const levels = pyramidLevels(grid(1440, 721));
    expect(
      levels.map((level) => [level.longitude.count, level.latitude.count, level.tilesX, level.tilesY, level.factor]),
    ).toEqual([
      [180, 91, 1, 1, 8],
      [360, 181, 2, 1, 4],
      [720, 361, 3, 2, 2],
      [1440, 721, 6, 3, 1],
    ]);
    // A level-0 cell is the centre of an 8 × 8 block: 0 + 7 × 0.25 / 2.
    expect(levels[0].longitude).toEqual({ start: 0.875, step: 2, count: 180 });
    expect(levels[0].latitude).toEqual({ start: -89.125, step: 2, count: 91 });
  });

  test("600 × 300 is 3 levels, the finest cut into 3 × 2 tiles", () => {
    const levels = pyramidLevels(grid(600, 300));
    expect(levels.map((level) => [level.longitude.count, level.latitude.count, level.tilesX, level.tilesY])).toEqual([
      [150, 75, 1, 1],
      [300, 150, 2, 1],
      [600, 300, 3, 2],
    ]);
  });

  test("exactly 256 columns stays one level; 257 needs two", () => {
    expect(pyramidLevels(grid(256, 10))).toHaveLength(1);
    expect(pyramidLevels(grid(10, 257))).toHaveLength(2);
  });
});

describe("downsample", () => {
  test("block means by hand: NaN cells are skipped, partial edge blocks average what they have", () => {
    // 5 × 3 cells, one level, factor 2 → 3 × 2 cells.
    const values = new Float32Array([1, 2, 3, NaN, 5, 4, 7, NaN, NaN, 6, 10, 20, 30, 40, NaN]);
    const result = downsample(values, 5, 3, 1, 2);
    expect(result.nx).toBe(3);
    expect(result.ny).toBe(2);
    expect(Array.from(result.values)).toEqual([(1 + 2 + 4 + 7) / 4, 3, (5 + 6) / 2, (10 + 20) / 2, (30 + 40) / 2, NaN]);
  });

  test("vertical levels are never mixed", () => {
    const values = new Float32Array([1, 1, 1, 1, 100, 100, 100, NaN]);
    expect(Array.from(downsample(values, 2, 2, 2, 2).values)).toEqual([1, 100]);
  });

  test("factor 1 returns the values as they are", () => {
    const values = new Float32Array([1, 2, 3]);
    expect(downsample(values, 3, 1, 1, 1)).toEqual({ values, nx: 3, ny: 1 });
  });
});

describe("tileRanges", () => {
  test.each([
    [600, 300],
    [256, 256],
    [257, 513],
    [1, 1],
  ])("the tiles of a %i × %i level cover every column exactly once", (columns, rows) => {
    const level = { longitude: { start: 0, step: 1, count: columns }, latitude: { start: 0, step: 1, count: rows } };
    const covered = new Uint8Array(columns * rows);
    for (const range of tileRanges(level)) {
      expect(range.width).toBeLessThanOrEqual(256);
      expect(range.height).toBeLessThanOrEqual(256);
      expect(range.x0).toBe(256 * range.x);
      expect(range.y0).toBe(256 * range.y);
      for (let j = 0; j < range.height; j++)
        for (let i = 0; i < range.width; i++) covered[range.x0 + i + columns * (range.y0 + j)]++;
    }
    expect(covered.every((count) => count === 1)).toBe(true);
  });

  test("tile ranges come row by row from the south-west", () => {
    const level = { longitude: { start: 0, step: 1, count: 300 }, latitude: { start: 0, step: 1, count: 260 } };
    expect(tileRanges(level)).toEqual([
      { x: 0, y: 0, x0: 0, y0: 0, width: 256, height: 256 },
      { x: 1, y: 0, x0: 256, y0: 0, width: 44, height: 256 },
      { x: 0, y: 1, x0: 0, y0: 256, width: 256, height: 4 },
      { x: 1, y: 1, x0: 256, y0: 256, width: 44, height: 4 },
    ]);
  });
});

test("extractTile lays out each vertical level as a slice: index i + w × (j + h × k)", () => {
  const nx = 4;
  const ny = 3;
  const nz = 2;
  const values = new Float32Array(nx * ny * nz).map((_, index) => index);
  const tile = extractTile(values, nx, ny, nz, 1, 1, 2, 2);
  const expected: number[] = [];
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < 2; j++) for (let i = 0; i < 2; i++) expected.push(1 + i + nx * (1 + j + ny * k));
  expect(Array.from(tile)).toEqual(expected);
  expect(expected).toEqual([5, 6, 9, 10, 17, 18, 21, 22]);
});
