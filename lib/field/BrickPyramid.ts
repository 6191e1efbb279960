import { ContextLimits } from "../cesium/renderer";
import type { Context, Texture, Texture3D } from "../cesium/types";
import { BRICK_COLUMNS, BRICK_PITCH, gatherBrick, type BrickGrid, type BrickSource } from "./brickLayout";
import { ANCESTOR, WANTED, type BrickMarks } from "./brickSelection";
import { BRICK_CELLS, brickCellRangesInto, brickCellsDeep } from "./cellRanges";
import {
  createBrickAtlas,
  createCellRangeTexture,
  createPageTable,
  uploadBrick,
  uploadBrickRanges,
  uploadPageTable,
  type TextureFormat,
} from "./volumeTexture";

// The GPU's copy rounds each value; R16F by up to 2⁻¹¹ of it. A cell's range is widened by that much.
const HALF_FLOAT_SLACK = 2 ** -11;

/** Values of one brick with its border, and its cell ranges, reused for every gather. */
let scratchBrick = new Float32Array(0);
let scratchRanges = new Float32Array(0);

/**
 * Bricks an atlas of `count` slots holds along x and y: in as few rows as the GPU's 3D texture size allows, the rows
 * as even as they can be, so that at most a row's worth of slots less one goes unused.
 */
function slotGrid(count: number): [number, number] {
  const perSide = Math.floor(ContextLimits.maximum3DTextureSize / BRICK_PITCH);
  const rows = Math.max(1, Math.ceil(count / perSide));
  return [Math.max(1, Math.ceil(count / rows)), rows];
}

/** The most bricks one atlas can hold on this GPU. */
export function maximumAtlasBricks(): number {
  const perSide = Math.floor(ContextLimits.maximum3DTextureSize / BRICK_PITCH);
  return perSide * perSide;
}

const updateResult = { complete: false, covered: false };

/** Slots an atlas is made with for `count` bricks: a quarter more, for the view's next steps without a reallocation. */
function capacityFor(count: number): number {
  return Math.min(Math.max(1, Math.ceil(count * 1.25)), maximumAtlasBricks());
}

/**
 * Frames in a row a view must need much less than the atlas holds before it is made smaller (every brick is then
 * gathered again, from tiles that may have left the CPU cache: a parent may draw for a few frames).
 */
export const BRICK_ATLAS_SHRINK_FRAMES = 30;

/** GPU bytes of an atlas of `count` slots over `depth` heights: the values and their cell ranges (8 bytes a cell). */
function atlasBytes(count: number, depth: number, bytesPerSample: number): number {
  const [slotsX, slotsY] = slotGrid(count);
  const slots = slotsX * slotsY;
  const cellsPerBrick = BRICK_CELLS[0] * BRICK_CELLS[1] * brickCellsDeep(depth);
  return slots * (BRICK_PITCH * BRICK_PITCH * depth * bytesPerSample + 8 * cellsPerBrick);
}

/**
 * One variable at one time step on the GPU as bricks of every level (lib/field/brickLayout.ts): an atlas holding
 * the bricks the view needs (brickSelection.ts: each at the level its own screen-space error asks for, and their
 * ancestors), each brick's cell ranges for empty-space skipping in a parallel atlas, and a page table over the drawn
 * level's bricks saying, for each, which brick draws it: itself, or while it loads the nearest ancestor on the GPU.
 *
 * The atlas grows to hold what a frame needs (with a quarter more) and shrinks when the view has needed under half of
 * it for 30 frames; a brick needed anew takes the slot of the brick needed least recently, never one needed in the
 * same frame.
 *
 * Page table texel of drawn-level brick (px, py), RGBA32F: (x, y, s, 1) such that a drawn-level texel position t
 * reads the atlas at t · s + (x, y), s = 2^−(drawn − level) for a brick of a coarser level; w 0 where no brick
 * covers it (read as missing). The shader side is glsl/common/bricks.chunk.glsl.
 */
export class BrickPyramid {
  atlas: Texture3D;
  /** Each slot's 8 × 8 × ⌈heights / 4⌉ cell ranges, RG32F (min, max), for empty-space skipping. */
  rangeAtlas: Texture3D;
  readonly pageTable: Texture;
  /** The page table's levels on the CPU: the level drawing each drawn-level brick, −1 for none. */
  readonly pageLevels: Int8Array;
  /** The drawn level of the page table. */
  drawnLevel = -1;
  private readonly entries: Float32Array;
  /** Index of brick (level, b) = offsets[level] + b. */
  private readonly offsets: number[] = [];
  private readonly slotOfBrick: Int32Array;
  private brickOfSlot = new Int32Array(0);
  private slotNeeded = new Float64Array(0);
  private readonly depth: number;
  /** Updates in a row that needed under half the atlas. */
  private smallFrames = 0;

  constructor(
    private readonly context: Context,
    private readonly format: TextureFormat,
    private readonly grids: readonly BrickGrid[],
    depth: number,
    private readonly label: string,
  ) {
    this.depth = depth;
    let total = 0;
    for (const grid of grids) {
      this.offsets.push(total);
      total += grid.tilesX * grid.tilesY;
    }
    this.slotOfBrick = new Int32Array(total).fill(-1);
    const finest = grids[grids.length - 1];
    this.entries = new Float32Array(4 * finest.tilesX * finest.tilesY);
    this.pageLevels = new Int8Array(finest.tilesX * finest.tilesY).fill(-1);
    this.pageTable = createPageTable(context, finest.tilesX, finest.tilesY, this.entries);
    [this.atlas, this.rangeAtlas] = this.createAtlases(1);
  }

  /** GPU bytes a pyramid holds while `count` bricks are needed: the atlases and the page table. */
  static bytesFor(count: number, grids: readonly BrickGrid[], depth: number, bytesPerSample: number): number {
    const finest = grids[grids.length - 1];
    const capacity = capacityFor(count);
    return atlasBytes(capacity, depth, bytesPerSample) + 16 * finest.tilesX * finest.tilesY;
  }

  /** GPU bytes held now. */
  get bytes(): number {
    return atlasBytes(this.brickOfSlot.length, this.depth, this.format.bytesPerSample) + this.entries.byteLength;
  }

  /** Bricks the atlas has room for now. */
  get capacity(): number {
    return this.brickOfSlot.length;
  }

  /** Bricks on the GPU now. */
  get residentCount(): number {
    let count = 0;
    for (const brick of this.brickOfSlot) if (brick >= 0) count++;
    return count;
  }

  /**
   * Puts every brick marked in `marks` on the GPU whose tiles are decoded (coarse levels first, so that fallbacks
   * come first), `stamp` being the frame that needs them (a number that grows frame by frame), and points the page
   * table of `drawnLevel` at them.
   *
   * @param sourceOf - The tiles of a level.
   * @returns `complete`: every marked brick is on the GPU; `covered`: every wanted brick is drawn, by itself or an
   *   ancestor (an object reused by the next call). Performance: gathers and uploads each brick once while it stays; O(capacity) per upload to find a
   *   slot; O(drawn-level bricks × levels) to rebuild the page table; a change of capacity recreates the atlases.
   */
  update(
    marks: BrickMarks,
    count: number,
    drawnLevel: number,
    stamp: number,
    sourceOf: (level: number) => BrickSource,
  ): { complete: boolean; covered: boolean } {
    const capacity = this.capacity;
    // Grown at once when too small; shrunk when the view has needed under half of it for a while (a brief spike,
    // such as a frame without a view rectangle, does not keep its memory).
    this.smallFrames = capacityFor(count) * 2 <= capacity ? this.smallFrames + 1 : 0;
    if (count > capacity || this.smallFrames > BRICK_ATLAS_SHRINK_FRAMES) {
      this.resize(capacityFor(count));
      this.smallFrames = 0;
    }
    let complete = true;
    for (let level = 0; level < this.grids.length; level++) {
      const levelMarks = marks[level];
      const grid = this.grids[level];
      let source: BrickSource | undefined;
      for (let b = 0; b < levelMarks.length; b++) {
        if (levelMarks[b] === 0) continue;
        const slot = this.slotOfBrick[this.offsets[level] + b];
        if (slot >= 0) {
          this.slotNeeded[slot] = stamp;
          continue;
        }
        source ??= sourceOf(level);
        if (!this.load(level, b, grid, source, stamp)) complete = false;
      }
    }
    this.rebuildPages(marks, drawnLevel);
    updateResult.complete = complete;
    updateResult.covered = this.covers(marks, drawnLevel);
    return updateResult;
  }

  /** Destroys the atlases and the page table. */
  destroy(): void {
    this.atlas.destroy();
    this.rangeAtlas.destroy();
    this.pageTable.destroy();
  }

  private createAtlases(capacity: number): [Texture3D, Texture3D] {
    const [slotsX, slotsY] = slotGrid(capacity);
    this.brickOfSlot = new Int32Array(slotsX * slotsY).fill(-1);
    this.slotNeeded = new Float64Array(slotsX * slotsY).fill(-Infinity);
    const atlas = createBrickAtlas(this.context, this.format, slotsX, slotsY, this.depth, this.label);
    const cells: [number, number, number] = [
      slotsX * BRICK_CELLS[0],
      slotsY * BRICK_CELLS[1],
      brickCellsDeep(this.depth),
    ];
    return [atlas, createCellRangeTexture(this.context, cells)];
  }

  /** New atlases of `capacity` slots; every brick leaves the GPU (update gathers again those still needed). */
  private resize(capacity: number): void {
    this.atlas.destroy();
    this.rangeAtlas.destroy();
    [this.atlas, this.rangeAtlas] = this.createAtlases(Math.min(capacity, maximumAtlasBricks()));
    this.slotOfBrick.fill(-1);
  }

  /**
   * Gathers brick b of `level` and uploads it with its cell ranges into a free slot, else the slot needed least
   * recently before `stamp`; false when a tile it reads is not decoded, or every slot holds a brick needed at `stamp`.
   */
  private load(level: number, b: number, grid: BrickGrid, source: BrickSource, stamp: number): boolean {
    let slot = 0;
    for (let s = 1; s < this.slotNeeded.length; s++) if (this.slotNeeded[s] < this.slotNeeded[slot]) slot = s;
    if (this.slotNeeded[slot] >= stamp) return false; // more needed than the atlas holds (the field's choice avoids it)
    const length = BRICK_PITCH * BRICK_PITCH * this.depth;
    if (scratchBrick.length < length) scratchBrick = new Float32Array(length);
    const brick = scratchBrick.subarray(0, length);
    const bx = b % grid.tilesX;
    const by = (b - bx) / grid.tilesX;
    if (!gatherBrick(source, bx, by, brick)) return false;
    const rangeLength = 2 * BRICK_CELLS[0] * BRICK_CELLS[1] * brickCellsDeep(this.depth);
    if (scratchRanges.length < rangeLength) scratchRanges = new Float32Array(rangeLength);
    const ranges = scratchRanges.subarray(0, rangeLength);
    brickCellRangesInto(brick, this.depth, this.format.bytesPerSample === 2 ? HALF_FLOAT_SLACK : 0, ranges);
    const previous = this.brickOfSlot[slot];
    if (previous >= 0) this.slotOfBrick[previous] = -1;
    const [slotsX] = slotGrid(this.capacity);
    const slotX = slot % slotsX;
    const slotY = (slot - slotX) / slotsX;
    uploadBrick(this.atlas, this.format, brick, slotX, slotY);
    uploadBrickRanges(this.rangeAtlas, ranges, slotX, slotY);
    const index = this.offsets[level] + b;
    this.brickOfSlot[slot] = index;
    this.slotOfBrick[index] = slot;
    this.slotNeeded[slot] = stamp;
    return true;
  }

  /**
   * Points each drawn-level brick at the finest marked brick on the GPU among itself and its ancestors; uploads the
   * page table when an entry changed.
   */
  private rebuildPages(marks: BrickMarks, drawnLevel: number): void {
    this.drawnLevel = drawnLevel;
    const entries = this.entries;
    let changed = false;
    const [slotsX] = slotGrid(this.capacity);
    const drawn = drawnLevel >= 0 ? this.grids[drawnLevel] : undefined;
    for (let page = 0; page < this.pageLevels.length; page++) {
      let x = 0;
      let y = 0;
      let scale = 0;
      let found = -1;
      if (drawn !== undefined && page < drawn.tilesX * drawn.tilesY) {
        const px = page % drawn.tilesX;
        const py = (page - px) / drawn.tilesX;
        for (let level = drawnLevel; level >= 0; level--) {
          const shift = drawnLevel - level;
          const bx = px >> shift;
          const by = py >> shift;
          const b = by * this.grids[level].tilesX + bx;
          if (marks[level][b] === 0) continue;
          const slot = this.slotOfBrick[this.offsets[level] + b];
          if (slot < 0) continue;
          const slotX = slot % slotsX;
          x = slotX * BRICK_PITCH + 1 - bx * BRICK_COLUMNS;
          y = ((slot - slotX) / slotsX) * BRICK_PITCH + 1 - by * BRICK_COLUMNS;
          scale = 2 ** -shift;
          found = level;
          break;
        }
      }
      const i = 4 * page;
      const present = found >= 0 ? 1 : 0;
      changed ||= entries[i] !== x || entries[i + 1] !== y || entries[i + 2] !== scale || entries[i + 3] !== present;
      entries[i] = x;
      entries[i + 1] = y;
      entries[i + 2] = scale;
      entries[i + 3] = present;
      this.pageLevels[page] = found;
    }
    if (changed) uploadPageTable(this.pageTable, entries);
  }

  /** Whether every wanted brick is drawn: by itself or by an ancestor on the GPU. */
  private covers(marks: BrickMarks, drawnLevel: number): boolean {
    if (drawnLevel < 0) return true;
    for (let level = 0; level <= drawnLevel; level++) {
      const levelMarks = marks[level];
      const grid = this.grids[level];
      for (let b = 0; b < levelMarks.length; b++) {
        if (levelMarks[b] !== WANTED) continue;
        const bx = b % grid.tilesX;
        const by = (b - bx) / grid.tilesX;
        if (!this.drawnFromGpu(level, bx, by, marks)) return false;
      }
    }
    return true;
  }

  private drawnFromGpu(level: number, bx: number, by: number, marks: BrickMarks): boolean {
    for (let l = level; l >= 0; l--) {
      const shift = level - l;
      const b = (by >> shift) * this.grids[l].tilesX + (bx >> shift);
      if ((marks[l][b] === WANTED || marks[l][b] === ANCESTOR) && this.slotOfBrick[this.offsets[l] + b] >= 0) {
        return true;
      }
    }
    return false;
  }
}
