import {
  BRICK_COLUMNS,
  BRICK_PITCH,
  brickGridOf,
  forEachBrickTile,
  gatherBrick,
  type BrickSource,
} from "../../../../lib/field/brickLayout";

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
