import { LruCache } from "../data/cache";
import type { Context } from "../cesium/types";
import type { TileStore } from "./TileStore";
import { brickGridOf, forEachBrickTile, type BrickGrid, type BrickSource } from "./brickLayout";
import { BrickPyramid } from "./BrickPyramid";
import type { BrickMarks } from "./brickSelection";
import type { TextureFormat } from "./volumeTexture";

/**
 * The tiles of one (variable, time, level) as a BrickPyramid reads them: pointed at a level before each use, so
 * that one object serves every call and a frame allocates nothing.
 */
class TileSource implements BrickSource {
  columns = 0;
  rows = 0;
  depth = 0;
  tileColumns = 0;
  tilesX = 0;
  variable = 0;
  timeIndex = 0;
  level = 0;

  constructor(private readonly tiles: TileStore) {}

  point(variable: number, timeIndex: number, level: number): this {
    const manifest = this.tiles.manifest;
    const meta = manifest.tiles.levels[level];
    this.columns = meta.longitude.count;
    this.rows = meta.latitude.count;
    this.depth = manifest.grid.heights.length;
    this.tileColumns = manifest.tiles.maxColumns;
    this.tilesX = meta.tilesX;
    this.variable = variable;
    this.timeIndex = timeIndex;
    this.level = level;
    return this;
  }

  readonly tileAt = (x: number, y: number): Float32Array | undefined =>
    this.tiles.request(this.variable, this.timeIndex, this.level, y * this.tilesX + x);
}

/**
 * Brick pyramids on the GPU (BrickPyramid: the bricks in view at the levels they need, and a page table), one per
 * (variable, time step), kept in an LRU under the GPU-memory budget; eviction destroys them. Those on screen are
 * pinned so eviction spares them.
 */
export class TextureStore {
  private readonly cache: LruCache<number, BrickPyramid>;
  private readonly source: TileSource;
  private readonly sourceOf = (level: number): BrickSource =>
    this.source.point(this.source.variable, this.source.timeIndex, level);
  /** Each level's brick grid. */
  readonly brickGrids: readonly BrickGrid[];
  private readonly result = { pyramid: undefined as unknown as BrickPyramid, complete: false, covered: false };

  constructor(
    private readonly tiles: TileStore,
    budgetBytes: number,
  ) {
    this.cache = new LruCache(budgetBytes, (_key, value) => value.destroy());
    this.source = new TileSource(tiles);
    this.brickGrids = tiles.manifest.tiles.levels.map(brickGridOf);
  }

  /** GPU bytes held now. */
  get bytes(): number {
    return this.cache.bytes;
  }

  /** Bricks on the GPU now, over every variable and time step. */
  get residentBricks(): number {
    let count = 0;
    this.cache.forEach((pyramid) => (count += pyramid.residentCount));
    return count;
  }

  private key(variable: number, timeIndex: number): number {
    return variable * this.tiles.manifest.times.length + timeIndex;
  }

  /**
   * Makes sure the bricks marked in `marks` (`count` of them) of one variable at one time step are on the GPU, and
   * points its page table of `drawnLevel` at them: uploads those whose tiles are decoded and requests the others.
   * `stamp` is the frame asking (growing frame by frame).
   *
   * @returns The pyramid, and whether every marked brick is on the GPU (`complete`) and every wanted one drawn
   *   (`covered`, by an ancestor where it is not); the object is reused by the next call. Performance: see
   *   BrickPyramid.update.
   */
  update(
    context: Context,
    format: TextureFormat,
    variable: number,
    timeIndex: number,
    marks: BrickMarks,
    count: number,
    drawnLevel: number,
    stamp: number,
  ): { pyramid: BrickPyramid; complete: boolean; covered: boolean } {
    const key = this.key(variable, timeIndex);
    let pyramid = this.cache.get(key);
    if (pyramid === undefined) {
      const label = `${this.tiles.variableNames[variable]} at time ${timeIndex}`;
      const depth = this.tiles.manifest.grid.heights.length;
      pyramid = new BrickPyramid(context, format, this.brickGrids, depth, label);
      this.cache.set(key, pyramid, pyramid.bytes);
    }
    this.source.point(variable, timeIndex, 0);
    const state = pyramid.update(marks, count, drawnLevel, stamp, this.sourceOf);
    this.cache.setBytes(key, pyramid.bytes);
    this.result.pyramid = pyramid;
    this.result.complete = state.complete;
    this.result.covered = state.covered;
    return this.result;
  }

  /** Starts loading the tiles the bricks marked in `marks` read (the next time step, before it is shown). */
  prefetch(variable: number, timeIndex: number, marks: BrickMarks): void {
    for (let level = 0; level < marks.length; level++) {
      const source = this.source.point(variable, timeIndex, level);
      const grid = this.brickGrids[level];
      const levelMarks = marks[level];
      for (let b = 0; b < levelMarks.length; b++) {
        if (levelMarks[b] === 0) continue;
        const bx = b % grid.tilesX;
        forEachBrickTile(source, bx, (b - bx) / grid.tilesX, (x, y) => source.tileAt(x, y) !== undefined);
      }
    }
  }

  /** Keeps (true) or releases (false) a pyramid from eviction. */
  setPinned(variable: number, timeIndex: number, pinned: boolean): void {
    this.cache.setPinned(this.key(variable, timeIndex), pinned);
  }

  /** Destroys every texture. */
  destroy(): void {
    this.cache.clear();
  }
}
