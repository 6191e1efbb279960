import {
  BRICK_COLUMNS,
  BRICK_PITCH,
  brickGridOf,
  forEachBrickTile,
  gatherBrick,
  type BrickSource,
} from "../../../../lib/field/brickLayout";
import {
  BRICK_CELLS,
  brickCellRangesInto,
  brickCellsDeep,
  CELL_TEXELS,
  levelCellRanges,
} from "../../../../lib/field/cellRanges";

// A level of 150 × 70 texels over 3 heights, cut into tiles of 100 columns (not a multiple of the bricks' 64, so that
// bricks straddle tiles): 2 × 1 tiles, 3 × 2 bricks.
const COLUMNS = 150;
const ROWS = 70;
const DEPTH = 3;
const TILE = 100;
const valueAt = (x: number, y: number, k: number) => x + 1000 * y + 1e6 * k;

function tileOf(tx: number, ty: number): Float32Array {
  const width = Math.min(TILE, COLUMNS - tx * TILE);
  const height = Math.min(TILE, ROWS - ty * TILE);
  const tile = new Float32Array(width * height * DEPTH);
  for (let k = 0; k < DEPTH; k++)
    for (let j = 0; j < height; j++)
      for (let i = 0; i < width; i++) tile[i + width * (j + height * k)] = valueAt(tx * TILE + i, ty * TILE + j, k);
  return tile;
}

function sourceOf(loaded: (x: number, y: number) => boolean = () => true): BrickSource & { asked: string[] } {
  const asked: string[] = [];
  return {
    columns: COLUMNS,
    rows: ROWS,
    depth: DEPTH,
    tileColumns: TILE,
    tilesX: 2,
    asked,
    tileAt(x, y) {
      asked.push(`${x},${y}`);
      return loaded(x, y) ? tileOf(x, y) : undefined;
    },
  };
}

const clamp = (i: number, n: number) => Math.min(Math.max(i, 0), n - 1);

describe("gatherBrick", () => {
  test("copies each brick with the one-texel border of its neighbours, the edge texel repeated at the level's edges", () => {
    const out = new Float32Array(BRICK_PITCH * BRICK_PITCH * DEPTH);
    const grid = brickGridOf({
      longitude: { start: 0, step: 1, count: COLUMNS },
      latitude: { start: 0, step: 1, count: ROWS },
    });
    expect([grid.tilesX, grid.tilesY]).toEqual([3, 2]);
    let compared = 0;
    for (let by = 0; by < grid.tilesY; by++) {
      for (let bx = 0; bx < grid.tilesX; bx++) {
        expect(gatherBrick(sourceOf(), bx, by, out)).toBe(true);
        for (let k = 0; k < DEPTH; k++)
          for (let j = 0; j < BRICK_PITCH; j++)
            for (let i = 0; i < BRICK_PITCH; i++) {
              const x = clamp(bx * BRICK_COLUMNS - 1 + i, COLUMNS);
              const y = clamp(by * BRICK_COLUMNS - 1 + j, ROWS);
              expect(out[i + BRICK_PITCH * (j + BRICK_PITCH * k)]).toBe(valueAt(x, y, k));
              compared++;
            }
      }
    }
    expect(compared).toBe(6 * BRICK_PITCH * BRICK_PITCH * DEPTH);
  });

  test("reads the tiles its border reaches: the brick at a tile edge asks for both tiles", () => {
    const first = sourceOf();
    forEachBrickTile(first, 0, 0, (x, y) => first.tileAt(x, y) !== undefined);
    expect(first.asked).toEqual(["0,0"]);
    // Brick 1 holds columns 64–127 and reads 63–128: both tiles (0–99, 100–149).
    const second = sourceOf();
    forEachBrickTile(second, 1, 0, (x, y) => second.tileAt(x, y) !== undefined);
    expect(second.asked).toEqual(["0,0", "1,0"]);
  });

  test("is false, having asked for every tile it reads, while one of them is not decoded", () => {
    const source = sourceOf((x) => x === 0);
    expect(gatherBrick(source, 1, 0, new Float32Array(BRICK_PITCH * BRICK_PITCH * DEPTH))).toBe(false);
    expect(source.asked).toEqual(["0,0", "1,0"]);
  });
});

describe("brickCellRangesInto", () => {
  test("gives each brick's cells the ranges the whole level's cells have (the GPU's and the CPU twin's skipping agree)", () => {
    // The level of valueAt, a sharp front and missing texels added.
    const level = new Float32Array(COLUMNS * ROWS * DEPTH);
    for (let k = 0; k < DEPTH; k++)
      for (let j = 0; j < ROWS; j++)
        for (let i = 0; i < COLUMNS; i++)
          level[i + COLUMNS * (j + ROWS * k)] = (i * 7 + j * 13 + k * 5) % 17 === 0 ? NaN : (i >= 64 ? 40 : 0) + j;
    const source: BrickSource = {
      columns: COLUMNS,
      rows: ROWS,
      depth: DEPTH,
      tileColumns: COLUMNS,
      tilesX: 1,
      tileAt: () => level,
    };
    const slack = 2 ** -11;
    const whole = levelCellRanges(level, [COLUMNS, ROWS, DEPTH], slack);
    const cellsX = Math.ceil(COLUMNS / CELL_TEXELS[0]);
    const cellsY = Math.ceil(ROWS / CELL_TEXELS[1]);
    const deep = brickCellsDeep(DEPTH);
    const brick = new Float32Array(BRICK_PITCH * BRICK_PITCH * DEPTH);
    const ranges = new Float32Array(2 * BRICK_CELLS[0] * BRICK_CELLS[1] * deep);
    let compared = 0;
    for (let by = 0; by < 2; by++) {
      for (let bx = 0; bx < 3; bx++) {
        expect(gatherBrick(source, bx, by, brick)).toBe(true);
        brickCellRangesInto(brick, DEPTH, slack, ranges);
        for (let z = 0; z < deep; z++)
          for (let y = 0; y < BRICK_CELLS[1]; y++)
            for (let x = 0; x < BRICK_CELLS[0]; x++) {
              const cx = bx * BRICK_CELLS[0] + x;
              const cy = by * BRICK_CELLS[1] + y;
              if (cx >= cellsX || cy >= cellsY) continue; // past the level's edge: never read
              const b = 2 * (x + BRICK_CELLS[0] * (y + BRICK_CELLS[1] * z));
              const w = 2 * (cx + cellsX * (cy + cellsY * z));
              expect([ranges[b], ranges[b + 1]]).toEqual([whole[w], whole[w + 1]]);
              compared++;
            }
      }
    }
    expect(compared).toBe(cellsX * cellsY * deep);
  });
});
