import { LruCache } from "../data/cache";
import { TileLoader, type FetchLike, type TileLoadFailure } from "../data/loader";
import { MANIFEST_LIMITS, type Manifest, type VariableMeta } from "../data/manifestTypes";
import { sampleTrilinear, type VolumeGeometry } from "../data/sampler";
import type { TileDecoder } from "../data/tileDecoder";
import { tilePlacementInto, type TilePlacement } from "../data/tileGrid";
import { tileUrl, type TileAddress } from "../data/tileUrl";

/** A tile that failed every attempt, as the field reports it. */
export interface TileFailure extends TileAddress {
  readonly url: string;
  readonly attempts: number;
  readonly message: string;
}

/** Options of {@link TileStore}. */
export interface TileStoreOptions {
  readonly fetch: FetchLike;
  /** Decodes the tiles (in workers where it can); the store destroys it with itself. */
  readonly decoder: TileDecoder;
  /** Bytes of decoded tiles kept on the CPU. */
  readonly cpuMemoryBudgetBytes: number;
  /** Per try, ms. */
  readonly timeoutMs: number;
  /** Before the first retry, ms. */
  readonly retryDelayMs: number;
  readonly onFailure: (failure: TileFailure) => void;
}

/**
 * Decoded tiles on the CPU: fetched once (concurrent requests share one
 * fetch), kept in an LRU under a byte budget, and read by the texture
 * uploads and by CPU sampling. Keys are numbers so per-frame lookups allocate nothing.
 */
export class TileStore {
  readonly variableNames: readonly string[];
  private readonly variableMetas: readonly VariableMeta[];
  private readonly cache: LruCache<number, Float32Array>;
  private readonly loader: TileLoader;
  private readonly decoder: TileDecoder;
  private readonly pending = new Set<number>();
  private readonly addressOfUrl = new Map<string, TileAddress>();
  private readonly failures = new Map<number, TileFailure>();
  private readonly placement: TilePlacement = { column0: 0, row0: 0, width: 0, height: 0, depth: 0 };
  // State of the cell lookup below, set by sampleLevel, so the lookup closure is made once.
  private lookupVariable = 0;
  private lookupTime = 0;
  private lookupLevel = 0;
  private readonly lookup = (i: number, j: number, k: number): number => this.cellValue(i, j, k);
  private readonly levelGeometries: readonly VolumeGeometry[];

  constructor(
    readonly manifest: Manifest,
    readonly manifestUrl: string,
    options: TileStoreOptions,
  ) {
    this.variableNames = Object.keys(manifest.variables);
    this.variableMetas = this.variableNames.map((name) => manifest.variables[name]);
    this.levelGeometries = manifest.tiles.levels.map((level) => ({
      longitude: level.longitude,
      latitude: level.latitude,
      heights: manifest.grid.heights,
    }));
    this.cache = new LruCache(options.cpuMemoryBudgetBytes);
    this.decoder = options.decoder;
    this.loader = new TileLoader({
      fetch: options.fetch,
      timeoutMs: options.timeoutMs,
      retryDelayMs: options.retryDelayMs,
      onFailure: (failure) => this.reportFailure(failure, options),
    });
  }

  /** Bytes of decoded tiles held in the cache now. */
  get cacheBytes(): number {
    return this.cache.bytes;
  }

  /** Web Workers decoding this store's tiles (0: every tile on the calling thread). */
  get decodeWorkerCount(): number {
    return this.decoder.workerCount;
  }

  /** Number key of a whole level volume (variable, time, level). */
  levelKey(variable: number, timeIndex: number, level: number): number {
    return (variable * this.manifest.times.length + timeIndex) * this.manifest.tiles.levels.length + level;
  }

  /** Number key of one tile; `tileIndex` = y · tilesX + x. */
  tileKey(variable: number, timeIndex: number, level: number, tileIndex: number): number {
    return this.levelKey(variable, timeIndex, level) * MANIFEST_LIMITS.maximumTileCount + tileIndex;
  }

  /** The cached tile, or undefined (then starts loading it unless a load is in flight). Performance: no allocation when cached or pending. */
  request(variable: number, timeIndex: number, level: number, tileIndex: number): Float32Array | undefined {
    const key = this.tileKey(variable, timeIndex, level, tileIndex);
    const tile = this.cache.get(key);
    if (tile === undefined && !this.pending.has(key)) void this.ensure(variable, timeIndex, level, tileIndex);
    return tile;
  }

  /** The tile, loading it if needed; undefined when it failed (see {@link lastFailure}). Never rejects. */
  async ensure(
    variable: number,
    timeIndex: number,
    level: number,
    tileIndex: number,
  ): Promise<Float32Array | undefined> {
    const key = this.tileKey(variable, timeIndex, level, tileIndex);
    const cached = this.cache.get(key);
    if (cached !== undefined) return cached;
    const tilesX = this.manifest.tiles.levels[level].tilesX;
    const address: TileAddress = {
      variable: this.variableNames[variable],
      timeIndex,
      level,
      x: tileIndex % tilesX,
      y: Math.floor(tileIndex / tilesX),
    };
    const url = tileUrl(this.manifest.tiles.url, this.manifestUrl, address);
    const size = tilePlacementInto(this.manifest, level, address.x, address.y, { ...this.placement });
    const meta = this.variableMetas[variable];
    this.pending.add(key);
    this.addressOfUrl.set(url, address);
    try {
      const tile = await this.loader.load(url, (bytes) => this.decoder.decode(bytes, meta, timeIndex, size, url));
      if (tile !== undefined) {
        this.failures.delete(key);
        this.cache.set(key, tile, tile.byteLength);
      }
      return tile;
    } finally {
      this.pending.delete(key);
      this.addressOfUrl.delete(url);
    }
  }

  /** The last final failure of a tile, if its latest load failed. */
  lastFailure(variable: number, timeIndex: number, level: number, tileIndex: number): TileFailure | undefined {
    return this.failures.get(this.tileKey(variable, timeIndex, level, tileIndex));
  }

  /**
   * Trilinear value of one level at one time from cached tiles only.
   *
   * @returns undefined outside the grid, next to missing data, or where a needed tile is not cached.
   * Performance: O(log nz), no allocation.
   */
  sampleLevel(
    variable: number,
    timeIndex: number,
    level: number,
    longitude: number,
    latitude: number,
    heightM: number,
  ): number | undefined {
    this.lookupVariable = variable;
    this.lookupTime = timeIndex;
    this.lookupLevel = level;
    return sampleTrilinear(this.levelGeometries[level], this.lookup, longitude, latitude, heightM);
  }

  /** Frees every cached tile and stops every load. */
  destroy(): void {
    this.loader.destroy();
    this.decoder.destroy();
    this.cache.clear();
    this.failures.clear();
  }

  private cellValue(i: number, j: number, k: number): number {
    const size = this.manifest.tiles.maxColumns;
    const level = this.manifest.tiles.levels[this.lookupLevel];
    const x = Math.floor(i / size);
    const y = Math.floor(j / size);
    const key = this.tileKey(this.lookupVariable, this.lookupTime, this.lookupLevel, y * level.tilesX + x);
    const tile = this.cache.get(key);
    if (tile === undefined) return NaN;
    const placement = tilePlacementInto(this.manifest, this.lookupLevel, x, y, this.placement);
    return tile[i - placement.column0 + placement.width * (j - placement.row0 + placement.height * k)];
  }

  private reportFailure(failure: TileLoadFailure, options: TileStoreOptions): void {
    const address = this.addressOfUrl.get(failure.url);
    if (address === undefined) return;
    const variable = this.variableNames.indexOf(address.variable);
    const tileIndex = address.y * this.manifest.tiles.levels[address.level].tilesX + address.x;
    const report: TileFailure = {
      ...address,
      url: failure.url,
      attempts: failure.attempts,
      message: `${failure.error.message} (after ${failure.attempts} attempts)`,
    };
    this.failures.set(this.tileKey(variable, address.timeIndex, address.level, tileIndex), report);
    options.onFailure(report);
  }
}
