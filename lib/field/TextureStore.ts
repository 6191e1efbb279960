import { LruCache } from "../data/cache";
import { tilePlacementInto, type TilePlacement } from "../data/tileGrid";
import type { Context, Texture3D } from "../cesium/types";
import type { TileStore } from "./TileStore";
import { addTileToRanges, cellGridSize, createCellRanges } from "./cellRanges";
import {
  createCellRangeTexture,
  createLevelTexture,
  uploadCellRanges,
  uploadTile,
  type TextureFormat,
} from "./volumeTexture";

/** One whole-level 3D texture, which of its tiles are on the GPU, and its cells' value ranges (cellRanges.ts). */
export interface LevelTexture {
  readonly texture: Texture3D;
  /** 1 for each tile (y · tilesX + x) uploaded. */
  readonly uploaded: Uint8Array;
  /** (min, max) of each cell over the tiles uploaded, on the CPU. */
  readonly ranges: Float32Array;
  /** The same ranges on the GPU (RG32F, one texel a cell), for empty-space skipping. */
  readonly rangeTexture: Texture3D;
}

// The GPU's copy rounds each value; R16F by up to 2⁻¹¹ of it. A cell's range is widened by that much.
const HALF_FLOAT_SLACK = 2 ** -11;

/**
 * Level textures on the GPU, one per (variable, time, level), each tile copied
 * in once as it arrives, kept in an LRU under the GPU-memory budget; eviction
 * destroys the texture. Textures on screen are pinned so eviction spares them.
 */
export class TextureStore {
  private readonly cache: LruCache<number, LevelTexture>;
  private readonly placement: TilePlacement = { column0: 0, row0: 0, width: 0, height: 0, depth: 0 };
  private readonly cells: [number, number, number] = [0, 0, 0];
  private readonly size: [number, number, number] = [0, 0, 0];

  constructor(
    private readonly tiles: TileStore,
    budgetBytes: number,
  ) {
    this.cache = new LruCache(budgetBytes, (_key, value) => {
      value.texture.destroy();
      value.rangeTexture.destroy();
    });
  }

  /** GPU bytes held now. */
  get bytes(): number {
    return this.cache.bytes;
  }

  /**
   * Makes sure the level texture exists and holds every tile marked in
   * `needed`: uploads those already decoded and requests the others.
   *
   * @returns The texture when all needed tiles are on the GPU, else undefined.
   * Performance: creating a texture uploads a whole level once; then each tile is uploaded once; no allocation otherwise.
   */
  update(
    context: Context,
    format: TextureFormat,
    variable: number,
    timeIndex: number,
    level: number,
    needed: Uint8Array,
  ): LevelTexture | undefined {
    const key = this.tiles.levelKey(variable, timeIndex, level);
    const manifest = this.tiles.manifest;
    const meta = manifest.tiles.levels[level];
    let entry = this.cache.get(key);
    if (entry === undefined) {
      const depth = manifest.grid.heights.length;
      const label = `${this.tiles.variableNames[variable]} at time ${timeIndex}, level ${level}`;
      const texture = createLevelTexture(context, format, meta.longitude.count, meta.latitude.count, depth, label);
      const ranges = createCellRanges([texture.width, texture.height, texture.depth]);
      const cells = cellGridSize([texture.width, texture.height, texture.depth], this.cells);
      const rangeTexture = createCellRangeTexture(context, cells, ranges);
      entry = { texture, uploaded: new Uint8Array(meta.tilesX * meta.tilesY), ranges, rangeTexture };
      const texels = meta.longitude.count * meta.latitude.count * depth;
      this.cache.set(key, entry, texels * format.bytesPerSample + ranges.byteLength);
    }
    let complete = true;
    let rangesChanged = false;
    for (let i = 0; i < entry.uploaded.length; i++) {
      if (needed[i] === 0 || entry.uploaded[i] === 1) continue;
      const tile = this.tiles.request(variable, timeIndex, level, i);
      if (tile === undefined) {
        complete = false;
        continue;
      }
      tilePlacementInto(manifest, level, i % meta.tilesX, Math.floor(i / meta.tilesX), this.placement);
      uploadTile(entry.texture, format, tile, this.placement);
      const size = this.size;
      size[0] = entry.texture.width;
      size[1] = entry.texture.height;
      size[2] = entry.texture.depth;
      addTileToRanges(entry.ranges, size, tile, this.placement, format.bytesPerSample === 2 ? HALF_FLOAT_SLACK : 0);
      entry.uploaded[i] = 1;
      rangesChanged = true;
    }
    if (rangesChanged) uploadCellRanges(entry.rangeTexture, entry.ranges);
    return complete ? entry : undefined;
  }

  /** Keeps (true) or releases (false) a level texture from eviction. */
  setPinned(variable: number, timeIndex: number, level: number, pinned: boolean): void {
    this.cache.setPinned(this.tiles.levelKey(variable, timeIndex, level), pinned);
  }

  /** Destroys every texture. */
  destroy(): void {
    this.cache.clear();
  }
}
