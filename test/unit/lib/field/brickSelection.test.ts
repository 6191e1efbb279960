import { Cartesian3 } from "cesium";
import { METRES_PER_DEGREE } from "../../../../lib/data/lod";
import { brickGridOf, type BrickGrid } from "../../../../lib/field/brickLayout";
import {
  ANCESTOR,
  brickScreenSpaceError,
  createBrickMarks,
  selectBricks,
  selectLevelBricks,
  WANTED,
  type BrickView,
} from "../../../../lib/field/brickSelection";

// A global 0.25° pyramid of four levels (1440 × 721 at the finest), as the tile tool cuts it.
function globalGrids(): BrickGrid[] {
  const grids: BrickGrid[] = [];
  for (let level = 0; level < 4; level++) {
    const factor = 2 ** (3 - level);
    grids.push(
      brickGridOf({
        longitude: { start: -180 + ((factor - 1) * 0.25) / 2, step: 0.25 * factor, count: Math.ceil(1440 / factor) },
        latitude: { start: -90 + ((factor - 1) * 0.25) / 2, step: 0.25 * factor, count: Math.ceil(721 / factor) },
      }),
    );
  }
  return grids;
}

const grids = globalGrids();
// 2 tan(30°) / 600 px: a 60° frustum 600 px high.
const PIXELS_ANGLE = (2 * Math.tan(Math.PI / 6)) / 600;

function obliqueView(): BrickView {
  return {
    cameraPosition: Cartesian3.fromDegrees(114, 12, 1_200_000),
    pixelsAngle: PIXELS_ANGLE,
    metresPerPixel: 1,
    rectangle: Float64Array.of(90, -5, 140, 45),
    heightRangeM: [0, 16_000],
  };
}

/** The brick of `level` holding brick (bx, by) of the finer `from`. */
const ancestorOf = (bx: number, by: number, from: number, level: number) => [
  bx >> (from - level),
  by >> (from - level),
];

describe("brickScreenSpaceError", () => {
  test("is the brick's cell size over the metres per pixel at its nearest point", () => {
    const view = obliqueView();
    // Level 3 brick (18, 6) holds 112.25–128.25° E, 6.25–22.25° N: the camera (114° E, 12° N) is above it, so its
    // nearest point is straight below at the top of the data, 1,184 km away; its cell is 0.25° at 6.25° N.
    const grid = grids[3];
    expect([grid.tilesX, grid.tilesY]).toEqual([23, 12]);
    const cellM = 0.25 * METRES_PER_DEGREE;
    const nearest = Cartesian3.fromDegrees(114, 12, 16_000);
    const distance = Cartesian3.distance(nearest, view.cameraPosition!);
    expect(brickScreenSpaceError(grid, 18, 6, view)).toBeCloseTo(cellM / (distance * PIXELS_ANGLE), 6);
    // Without a camera position every brick has the view's metres per pixel.
    const flat = { ...view, cameraPosition: undefined, metresPerPixel: 500 };
    expect(brickScreenSpaceError(grid, 0, 6, flat)).toBeCloseTo(cellM / 500, 9);
  });
});

describe("selectBricks", () => {
  const view = obliqueView();
  const marks = createBrickMarks(grids);
  const inView = createBrickMarks(grids);
  const { count, finestLevel } = selectBricks(grids, view, 16, marks, inView);

  test("wants each brick at the coarsest level whose own screen-space error is within the maximum", () => {
    let wanted = 0;
    let checked = 0;
    for (let level = 0; level < grids.length; level++) {
      const grid = grids[level];
      for (let b = 0; b < marks[level].length; b++) {
        const bx = b % grid.tilesX;
        const by = Math.floor(b / grid.tilesX);
        const error = brickScreenSpaceError(grid, bx, by, view);
        if (marks[level][b] === WANTED) {
          wanted++;
          // Fine enough, or the finest level there is.
          if (level < grids.length - 1) expect(error).toBeLessThanOrEqual(16);
          // Its parent was not fine enough: that is why the brick is drawn instead.
          if (level > 0) {
            const [px, py] = ancestorOf(bx, by, level, level - 1);
            expect(marks[level - 1][py * grids[level - 1].tilesX + px]).toBe(ANCESTOR);
            expect(brickScreenSpaceError(grids[level - 1], px, py, view)).toBeGreaterThan(16);
          }
          checked++;
        } else if (marks[level][b] === ANCESTOR) {
          expect(error).toBeGreaterThan(16);
        }
      }
    }
    expect(checked).toBeGreaterThan(4);
    expect(count).toBe(marks.reduce((sum, m) => sum + m.filter((x) => x !== 0).length, 0));
    expect(wanted).toBeLessThan(count);
  });

  test("near bricks are fine and far ones coarse: one view draws several levels", () => {
    const levelsWanted = new Set<number>();
    marks.forEach((m, level) => m.forEach((mark) => mark === WANTED && levelsWanted.add(level)));
    expect(levelsWanted.size).toBeGreaterThanOrEqual(2);
    expect(finestLevel).toBe(Math.max(...levelsWanted));
    // The brick under the camera is drawn at the finest level wanted.
    // It is brick (18, 6) of the finest level: 114.125° E is column 1177, 12° N row 408.
    const under = 18 + grids[3].tilesX * 6;
    expect(marks[3][under]).toBe(WANTED);
  });

  test("every point of the view is drawn by exactly one wanted brick, and every wanted brick has its ancestors marked", () => {
    // Walk the finest grid's bricks in the view: along each one's chain of ancestors exactly one is wanted, and the
    // ones above it are ancestors.
    const finest = grids[3];
    let inside = 0;
    for (let b = 0; b < inView[3].length; b++) {
      if (inView[3][b] === 0) continue;
      inside++;
      const bx = b % finest.tilesX;
      const by = Math.floor(b / finest.tilesX);
      const chain = [0, 1, 2, 3].map((level) => {
        const [x, y] = ancestorOf(bx, by, 3, level);
        return marks[level][y * grids[level].tilesX + x];
      });
      const first = chain.indexOf(WANTED);
      expect(first).toBeGreaterThanOrEqual(0);
      expect(chain.slice(0, first).every((mark) => mark === ANCESTOR)).toBe(true);
      expect(chain.slice(first + 1).every((mark) => mark === 0)).toBe(true);
    }
    expect(inside).toBeGreaterThan(4);
  });

  test("a larger maximum error wants fewer bricks, a coarser view", () => {
    const coarse = selectBricks(grids, view, 64, createBrickMarks(grids), createBrickMarks(grids));
    expect(coarse.count).toBeLessThan(count);
    expect(coarse.finestLevel).toBeLessThanOrEqual(finestLevel);
  });
});

describe("selectLevelBricks", () => {
  test("wants one level's bricks in view and marks their ancestors", () => {
    const marks = createBrickMarks(grids);
    const count = selectLevelBricks(grids, 2, Float64Array.of(100, 0, 130, 30), marks);
    const wanted = marks[2].filter((m) => m === WANTED).length;
    const ancestors = marks.slice(0, 2).reduce((sum, m) => sum + m.filter((x) => x === ANCESTOR).length, 0);
    expect(wanted).toBeGreaterThan(0);
    expect(count).toBe(wanted + ancestors);
    expect(marks[3].every((m) => m === 0)).toBe(true);
    expect(marks[0].filter((m) => m === ANCESTOR).length).toBeGreaterThan(0);
    // Without a rectangle: the whole level.
    expect(selectLevelBricks(grids, 0, undefined, marks)).toBe(grids[0].tilesX * grids[0].tilesY);
  });
});
