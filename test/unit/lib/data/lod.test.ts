import { tilesInRectangle } from "../../../../lib/data/lod";
import type { LevelMeta } from "../../../../lib/data/manifestTypes";

describe("tilesInRectangle", () => {
  // 600 × 300 columns of 0.5° from 170.25: three by two tiles of 256 columns, crossing the antimeridian (170 … 470).
  const level: LevelMeta = {
    longitude: { start: 170.25, step: 0.5, count: 600 },
    latitude: { start: -59.75, step: 0.5, count: 300 },
    tilesX: 3,
    tilesY: 2,
    factor: 1,
  };
  const xs = (tiles: { x: number; y: number }[]) => [...new Set(tiles.map((t) => t.x))];

  test("finds the tiles of a rectangle inside the domain", () => {
    // Columns 0 … 255 span 170 … 298; rows 0 … 255 span -60 … 68.
    expect(tilesInRectangle(level, 256, 175, 0, 180, 10)).toEqual([{ x: 0, y: 0 }]);
    expect(tilesInRectangle(level, 256, 290, 60, 310, 80)).toEqual([
      { x: 0, y: 0 },
      { x: 1, y: 0 },
      { x: 0, y: 1 },
      { x: 1, y: 1 },
    ]);
  });

  test("understands a rectangle given in -180 … 180 across the antimeridian", () => {
    // West 175, east -170 = 190 in the domain's frame: still tile column 0 only.
    expect(xs(tilesInRectangle(level, 256, 175, 0, -170, 10))).toEqual([0]);
    // -60 … -50 is 300 … 310: column 1.
    expect(xs(tilesInRectangle(level, 256, -60, 0, -50, 10))).toEqual([1]);
  });

  test("finds nothing outside the domain and everything for a whole-globe rectangle", () => {
    expect(tilesInRectangle(level, 256, 120, 0, 160, 10)).toEqual([]);
    expect(tilesInRectangle(level, 256, 175, -80, 180, -70)).toEqual([]);
    expect(tilesInRectangle(level, 256, -180, -90, 180, 90)).toHaveLength(6);
  });

  test("on a global grid, a rectangle across the grid's seam touches both ends", () => {
    const global: LevelMeta = {
      longitude: { start: 0.125, step: 0.25, count: 1440 },
      latitude: { start: -89.875, step: 0.25, count: 720 },
      tilesX: 6,
      tilesY: 3,
      factor: 1,
    };
    expect(xs(tilesInRectangle(global, 256, 350, 0, 10, 5)).sort()).toEqual([0, 5]);
  });
});
