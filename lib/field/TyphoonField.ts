import decodeWorkerSource from "worker-source:../data/decodeWorker";
import { TileDecoder } from "../data/tileDecoder";
import { DeveloperError, Event, SceneMode, type Cartesian3 } from "cesium";
import { assertCapabilities } from "../cesium/capabilities";
import { ContextLimits } from "../cesium/renderer";
import type { Context } from "../cesium/types";
import type { FetchLike } from "../data/loader";
import type { Grid, Manifest } from "../data/manifestTypes";
import { bracketTimeInto, timesToMs, type TimeBracket } from "../data/timeline";
import type { FieldVariable, TyphoonFieldError, TyphoonFieldOptions, VolumeBounds, VolumeTextures } from "./fieldTypes";
import { fetchManifest } from "./fieldManifest";
import { FIELD_DEFAULTS, resolveFieldOptions, type ResolvedFieldOptions } from "./fieldOptions";
import { prepareSampleTiles, sampleTiles, type SampledTimes } from "./fieldSampling";
import { toTimeMs, type FieldTime } from "./fieldTime";
import { loadLevelVolume } from "./fieldLoads";
import { TextureStore } from "./TextureStore";
import { BrickPyramid, maximumAtlasBricks } from "./BrickPyramid";
import { createBrickMarks, selectBricks, selectLevelBricks, type BrickMarks, type BrickView } from "./brickSelection";
import { TileStore, type TileFailure } from "./TileStore";
import { metresPerPixelOf, viewRectangleDegreesOf, type FieldView } from "./viewMetrics";
import { chooseTextureFormat, type TextureFormat } from "./volumeTexture";
import { createStormMotion, stormMotionInto, type TimeBlending } from "./stormMotion";

/** The pair of brick pyramids a variable shows now, kept until a newer pair covers the view. */
interface ShownPair {
  entry0: BrickPyramid | undefined;
  entry1: BrickPyramid | undefined;
  result: VolumeTextures | undefined;
  /** The frame that last asked for this variable (frameNumber, or a count of calls without one). */
  askedFrame: number;
  /** Whether that frame was shown what its view wanted (its level and both bracketing steps, every tile in view). */
  current: boolean;
}

const scratchBracket: TimeBracket = { index0: 0, index1: 0, weight: 0 };
const scratchBrickView = {
  cameraPosition: undefined as Cartesian3 | undefined,
  pixelsAngle: 0,
  metresPerPixel: 1,
  rectangle: undefined as Float64Array | undefined,
  heightRangeM: [0, 0] as [number, number],
};
const scratchView = new Float64Array(4);

/** The bricks a frame wants (brickSelection.ts), chosen once per frame and format for every variable. */
interface ViewSelection {
  stamp: number;
  bytesPerSample: number;
  /** False when not even level 0's bricks in view fit the budget. */
  fits: boolean;
  count: number;
  /** The finest level wanted: the level the page tables map from. */
  drawnLevel: number;
}

/**
 * A typhoon tile set in the browser: its manifest, its decoded tiles on the
 * CPU and its 3D textures on the GPU, shared by the volume and particle
 * primitives so each tile is fetched and uploaded once.
 *
 * @example
 * const field = await TyphoonField.fromUrl("tiles/manifest.json");
 * await field.prepareSample("u", viewer.clock.currentTime);
 * const uMps = field.sample("u", 120.5, 21.0, 1500, viewer.clock.currentTime);
 */
export class TyphoonField {
  /** The finest level's grid. */
  readonly grid: Grid;
  /** ISO-8601 UTC times of the steps. */
  readonly times: readonly string[];
  /** The steps' times, ms since 1970 UTC. */
  readonly timesMs: Float64Array;
  /** Variables by name. */
  readonly variables: Readonly<Record<string, FieldVariable>>;
  /**
   * Raised once per tile that failed every retry (kind "tile"; rendering goes on with the last good data) and once
   * when a primitive finds the WebGL context lost (kind "context-lost"; nothing is drawn after it).
   */
  readonly errorEvent = new Event<(error: TyphoonFieldError) => void>();
  private contextLostReported = false;
  private levelTooLargeReported = false;
  /** The validated manifest. */
  readonly manifest: Manifest;
  private blending: TimeBlending;

  /** The options in effect, resolved against FIELD_OPTIONS before the manifest was fetched. */
  private readonly options: ResolvedFieldOptions;
  private readonly sampledTimes: SampledTimes;
  private readonly tiles: TileStore;
  private readonly textures: TextureStore;
  private readonly variableIndex = new Map<string, number>();
  private readonly formats: (TextureFormat | undefined)[];
  private readonly shown: ShownPair[];
  private readonly marks: BrickMarks;
  private readonly inView: BrickMarks;
  private readonly selection: ViewSelection = { stamp: -1, bytesPerSample: 0, fits: false, count: 0, drawnLevel: 0 };
  private readonly bounds: VolumeBounds[];
  private readonly levelSizes: [number, number, number][];
  private destroyed = false;
  /** The newest frame any variable was asked for in (see {@link tilesLoaded}). */
  private newestFrame = -1;
  /** Calls of getVolumeTextures without a frameNumber, which count as frames of their own. */
  private calls = 0;

  private constructor(manifest: Manifest, manifestUrl: string, fetch: FetchLike, options: ResolvedFieldOptions) {
    this.manifest = manifest;
    this.grid = manifest.grid;
    this.times = manifest.times;
    this.timesMs = timesToMs(manifest.times);
    this.options = options;
    this.blending = options.timeBlending;
    this.sampledTimes = {
      timesMs: this.timesMs,
      timeMode: options.timeMode,
      levelCount: manifest.tiles.levels.length,
      track: manifest.track,
      blending: () => this.blending,
      stormMotionRadiusKm: options.stormMotionRadiusKm,
    };
    const variables: Record<string, FieldVariable> = {};
    for (const [name, v] of Object.entries(manifest.variables)) {
      variables[name] = {
        units: v.units,
        role: v.role,
        longName: v.longName,
        min: v.min,
        max: v.max,
        bits: v.bits,
        maxError: v.maxError,
      };
    }
    this.variables = variables;
    this.tiles = new TileStore(manifest, manifestUrl, {
      fetch,
      decoder: new TileDecoder({
        workerSource: decodeWorkerSource,
        workerCount: options.decodeWorkers,
        workerMinimumBytes: options.decodeWorkerMinimumBytes,
      }),
      cpuMemoryBudgetBytes: this.options.cpuMemoryBudgetBytes,
      timeoutMs: this.options.tileTimeoutMs,
      retryDelayMs: this.options.tileRetryDelayMs,
      onFailure: (failure) => this.raiseError(failure),
    });
    this.textures = new TextureStore(this.tiles, this.options.gpuMemoryBudgetBytes);
    this.tiles.variableNames.forEach((name, i) => this.variableIndex.set(name, i));
    this.formats = this.tiles.variableNames.map(() => undefined);
    this.shown = this.tiles.variableNames.map(() => ({
      entry0: undefined,
      entry1: undefined,
      result: undefined,
      askedFrame: -1,
      current: false,
    }));
    this.marks = createBrickMarks(this.textures.brickGrids);
    this.inView = createBrickMarks(this.textures.brickGrids);
    const heights = manifest.grid.heights;
    this.levelSizes = manifest.tiles.levels.map((level) => [
      level.longitude.count,
      level.latitude.count,
      heights.length,
    ]);
    this.bounds = manifest.tiles.levels.map((level) => ({
      west: level.longitude.start - level.longitude.step / 2,
      south: level.latitude.start - level.latitude.step / 2,
      east: level.longitude.start + (level.longitude.count - 0.5) * level.longitude.step,
      north: level.latitude.start + (level.latitude.count - 0.5) * level.latitude.step,
      minimumHeightM: heights[0],
      maximumHeightM: heights[heights.length - 1],
    }));
  }

  /**
   * Fetches and validates a tile set's manifest. Tiles load later, on demand.
   *
   * @param url - The manifest's URL, absolute or relative to the page.
   * @param options - See {@link TyphoonFieldOptions} for each default.
   * @throws RuntimeError naming the URL when the manifest cannot be fetched or breaks the tile-format contract
   *   (malformed JSON, a wrong format or version, an absurd size, tile URLs outside the manifest's folder).
   * @throws DeveloperError for a bad `url` or option.
   */
  static async fromUrl(url: string, options: TyphoonFieldOptions = {}): Promise<TyphoonField> {
    // The global fetch must keep `window` as its receiver: stored unbound on an object, browsers throw "Illegal invocation".
    const fetch =
      options.fetch ??
      (typeof globalThis.fetch === "function" ? (globalThis.fetch.bind(globalThis) as FetchLike) : undefined);
    if (typeof fetch !== "function") {
      throw new DeveloperError(
        `TyphoonField.fromUrl: options.fetch must be a function (there is no global fetch), got ${typeof fetch}.`,
      );
    }
    const resolved = resolveFieldOptions(options);
    const { manifest, manifestUrl } = await fetchManifest(url, fetch, resolved.allowCrossOriginTiles);
    return new TyphoonField(manifest, manifestUrl, fetch, resolved);
  }

  /**
   * How two time steps are blended now (see {@link TyphoonFieldOptions.timeBlending}); both primitives and
   * {@link sample} follow a change from the next frame. "motion" on a tile set without a track blends linearly.
   * @throws DeveloperError for a value other than "motion" or "linear".
   */
  get timeBlending(): TimeBlending {
    return this.blending;
  }

  set timeBlending(value: TimeBlending) {
    if (value !== "motion" && value !== "linear") {
      throw new DeveloperError(
        `TyphoonField.timeBlending must be one of "motion", "linear", got ${JSON.stringify(value)}.`,
      );
    }
    this.blending = value;
  }

  /**
   * One variable's whole level at one time step, assembled from its tiles.
   *
   * @param level - Pyramid level; default the finest (the grid).
   * @returns longitude.count · latitude.count · nz values, index = i + nx·(j + ny·k); NaN where missing.
   * @throws RuntimeError naming the tile when one fails every retry; DeveloperError for a bad argument.
   * Performance: O(level size); allocates the volume (the tiles stay in the CPU cache).
   */
  async loadVolume(variable: string, timeIndex: number, level?: number): Promise<Float32Array> {
    const v = this.indexOf(variable, "loadVolume");
    this.checkTimeIndex(timeIndex, "loadVolume");
    const l = this.checkLevel(level, "loadVolume");
    return loadLevelVolume(this.tiles, v, timeIndex, l);
  }

  /**
   * Loads what {@link sample} needs for `variable` at `time`: the tiles of both bracketing steps at `level`
   * (default the finest), all of them or only those around `longitude`/`latitude` (degrees) when given.
   *
   * @throws RuntimeError naming the tile when one fails every retry.
   */
  async prepareSample(
    variable: string,
    time: FieldTime,
    options: { level?: number; longitude?: number; latitude?: number } = {},
  ): Promise<void> {
    const v = this.indexOf(variable, "prepareSample");
    const l = this.checkLevel(options.level, "prepareSample");
    const timeMs = toTimeMs(time, "prepareSample: time");
    await prepareSampleTiles(this.tiles, this.sampledTimes, v, timeMs, l, options.longitude, options.latitude);
  }

  /**
   * A variable's value at a point and time, from tiles already on the CPU (see {@link prepareSample}),
   * trilinear in space (the finest level that has the data), blended in time as the primitives blend it
   * ({@link timeBlending}).
   *
   * @param longitude - Degrees. @param latitude - Degrees. @param heightM - Metres above the ellipsoid.
   * @returns The value in the variable's units, or undefined outside the data, next to missing cells, or not loaded.
   * Performance: O(levels · log nz), no allocation.
   */
  sample(variable: string, longitude: number, latitude: number, heightM: number, time: FieldTime): number | undefined {
    const v = this.indexOf(variable, "sample");
    const timeMs = toTimeMs(time, "sample: time");
    return sampleTiles(this.tiles, this.sampledTimes, v, longitude, latitude, heightM, timeMs);
  }

  /**
   * The textures to draw `variable` at `time` in this view: both bracketing steps as bricks, each at the level its
   * own screen-space error asks for within the GPU budget (docs/field.md). Starts loading the bricks the view needs
   * and prefetches the next time step's tiles.
   *
   * @param frameState - Cesium's frame state, or any `{ context, camera? }`; without a camera the finest level
   *   that fits the budget and all its bricks are used.
   * @returns undefined until a first pair covers the view (every wanted brick drawn, by itself or an ancestor), or
   *   when `timeMode` "hide" hides `time`, or when even level 0's bricks in view do not fit the GPU budget (reported
   *   once on {@link errorEvent}, kind "gpu-limit"); then the newest pair that covered the view, kept while a newer
   *   one streams in. The object is reused per variable: read it before the next call. Performance: no allocation
   *   once the atlases exist; gathers and uploads arriving bricks.
   */
  getVolumeTextures(
    frameState: FieldView & { readonly context: Context; readonly frameNumber?: number },
    variable: string,
    time: FieldTime,
  ): VolumeTextures | undefined {
    this.checkNotDestroyed("getVolumeTextures");
    const v = this.indexOf(variable, "getVolumeTextures");
    const context = frameState.context;
    assertCapabilities(context, "TyphoonField.getVolumeTextures");
    const timeMs = toTimeMs(time, "getVolumeTextures: time");
    const shown = this.shown[v];
    shown.askedFrame = frameState.frameNumber ?? ++this.calls;
    this.newestFrame = Math.max(this.newestFrame, shown.askedFrame);
    shown.current = false;
    if (!bracketTimeInto(this.timesMs, timeMs, this.options.timeMode, scratchBracket)) {
      shown.current = true; // a time that timeMode "hide" hides needs nothing loaded
      return undefined;
    }
    const format = (this.formats[v] ??= chooseTextureFormat(
      context,
      this.manifest.variables[variable],
      this.options.preferFloatTextures,
    ));
    const stamp = shown.askedFrame;
    const selection = this.selectView(frameState, format, stamp);
    if (!selection.fits) {
      this.reportLevelTooLarge();
      return undefined;
    }
    const { index0, index1 } = scratchBracket;
    const { count, drawnLevel } = selection;
    const state0 = this.textures.update(context, format, v, index0, this.marks, count, drawnLevel, stamp);
    const entry0 = state0.pyramid;
    let complete = state0.complete;
    let covered = state0.covered;
    let entry1 = entry0;
    if (index1 !== index0) {
      const state1 = this.textures.update(context, format, v, index1, this.marks, count, drawnLevel, stamp);
      entry1 = state1.pyramid;
      complete &&= state1.complete;
      covered &&= state1.covered;
    }
    // The pair still shown while a newer one loads follows the view too, so that both its steps map one level.
    const result0 = shown.result;
    if (result0 !== undefined) {
      const { timeIndex0: t0, timeIndex1: t1 } = result0;
      if (t0 !== index0 && t0 !== index1)
        this.textures.update(context, format, v, t0, this.marks, count, drawnLevel, stamp);
      if (t1 !== t0 && t1 !== index0 && t1 !== index1) {
        this.textures.update(context, format, v, t1, this.marks, count, drawnLevel, stamp);
      }
    }
    if (index1 + 1 < this.times.length) this.textures.prefetch(v, index1 + 1, this.marks);
    if (covered && (entry0 !== shown.entry0 || entry1 !== shown.entry1)) {
      this.show(v, shown, entry0, entry1, index0, index1, format);
    }
    const result = shown.result;
    shown.current = result !== undefined && complete && result.timeIndex0 === index0 && result.timeIndex1 === index1;
    if (result === undefined) return undefined;
    this.refresh(result, shown.entry0!, shown.entry1!);
    const t0 = this.timesMs[result.timeIndex0];
    const t1 = this.timesMs[result.timeIndex1];
    result.weight = t1 === t0 ? 0 : Math.min(1, Math.max(0, (timeMs - t0) / (t1 - t0)));
    const radiusKm = this.options.stormMotionRadiusKm;
    stormMotionInto(
      this.manifest.track,
      this.timesMs,
      result.timeIndex0,
      result.timeIndex1,
      this.blending,
      radiusKm,
      result.motion,
    );
    return result;
  }

  /**
   * True when every variable asked for in the newest frame was given what that frame's view wanted: the level its
   * screen-space error chose (within the budget), both bracketing time steps, every tile in view on the GPU. False
   * while any of it is still loading, and before the first frame. Like Cesium's `Globe.tilesLoaded`: a page that
   * captures a picture (a regression test, a snapshot) renders until both are true.
   */
  get tilesLoaded(): boolean {
    let asked = false;
    for (const shown of this.shown) {
      if (shown.askedFrame !== this.newestFrame) continue;
      if (!shown.current) return false;
      asked = true;
    }
    return asked;
  }

  /** Bytes held now: `gpu` in 3D textures, `cpu` in decoded tiles (bounded by the two memory budgets, see docs/field.md). */
  get residentBytes(): { gpu: number; cpu: number } {
    return { gpu: this.textures.bytes, cpu: this.tiles.cacheBytes };
  }

  /**
   * Bricks (docs/field.md): `resident` on the GPU now, over every variable and time step; `wanted` by the newest
   * frame for each variable and step (its bricks at their levels and their ancestors). For benchmarks and diagnostics.
   */
  get bricks(): { resident: number; wanted: number } {
    return { resident: this.textures.residentBricks, wanted: this.selection.fits ? this.selection.count : 0 };
  }

  /** Web Workers decoding tiles off the main thread (0 where the page cannot start them, or with `decodeWorkers: 0`). */
  get decodeWorkerCount(): number {
    return this.tiles.decodeWorkerCount;
  }

  /** True after {@link destroy}. */
  isDestroyed(): boolean {
    return this.destroyed;
  }

  /** Destroys every texture, drops every cached tile and stops every load. Returns undefined. */
  destroy(): undefined {
    if (this.destroyed) return undefined;
    this.destroyed = true;
    this.textures.destroy();
    this.tiles.destroy();
    return undefined;
  }

  /**
   * The bricks this frame wants, into `this.marks`: each at the level its own screen-space error asks for (a
   * perspective camera in 3D), or one level for the whole view (2D and Columbus view: their metres per pixel; no
   * camera: the finest level), made coarser until they fit one atlas and, `pyramidsPerVariable` times for each variable
   * in use, the budget.
   * Chosen once per frame (`stamp`) and bytes per sample, for every variable.
   */
  private selectView(view: FieldView, format: TextureFormat, stamp: number): ViewSelection {
    const selection = this.selection;
    if (selection.stamp === stamp && selection.bytesPerSample === format.bytesPerSample) return selection;
    selection.stamp = stamp;
    selection.bytesPerSample = format.bytesPerSample;
    selection.fits = false;
    const grids = this.textures.brickGrids;
    const heights = this.grid.heights;
    if (heights.length > ContextLimits.maximum3DTextureSize) return selection;
    const rectangle = viewRectangleDegreesOf(view, scratchView) ? scratchView : undefined;
    const brickView = this.brickViewOf(view, rectangle);
    const pyramids = this.pyramidsInUse(stamp);
    if (brickView !== undefined) {
      let sse = this.options.maximumScreenSpaceError;
      for (let attempt = 0; attempt < 16; attempt++, sse *= 2) {
        const chosen = selectBricks(grids, brickView, sse, this.marks, this.inView);
        if (this.fits(chosen.count, format, pyramids)) return this.chosen(chosen.count, chosen.finestLevel);
        if (chosen.finestLevel === 0) break;
      }
    }
    // One level for the whole view: the finest that fits (no camera), or level 0 as the last resort.
    for (let level = brickView === undefined ? grids.length - 1 : 0; level >= 0; level--) {
      const count = selectLevelBricks(grids, level, rectangle, this.marks);
      if (this.fits(count, format, pyramids)) return this.chosen(count, level);
    }
    return selection;
  }

  /** Whether `count` bricks fit one atlas, and `pyramids` pyramids of them the budget. */
  private fits(count: number, format: TextureFormat, pyramids: number): boolean {
    const grids = this.textures.brickGrids;
    const bytes = BrickPyramid.bytesFor(count, grids, this.grid.heights.length, format.bytesPerSample);
    return count <= maximumAtlasBricks() && bytes * pyramids <= this.options.gpuMemoryBudgetBytes;
  }

  /** Pyramids the budget holds: pyramidsPerVariable for each variable asked for in this frame or the one before. */
  private pyramidsInUse(stamp: number): number {
    let variables = 0;
    for (const shown of this.shown) if (shown.askedFrame >= stamp - 1) variables++;
    return FIELD_DEFAULTS.pyramidsPerVariable * Math.max(1, variables);
  }

  private chosen(count: number, drawnLevel: number): ViewSelection {
    this.selection.fits = true;
    this.selection.count = count;
    this.selection.drawnLevel = drawnLevel;
    return this.selection;
  }

  /** What brickSelection needs of the view (seeing `rectangle`, degrees); undefined without a camera. */
  private brickViewOf(view: FieldView, rectangle: Float64Array | undefined): BrickView | undefined {
    const camera = view.camera;
    const heights = this.grid.heights;
    const metresPerPixel = metresPerPixelOf(view, heights[heights.length - 1]);
    if (camera === undefined || metresPerPixel === undefined) return undefined;
    const frustum = camera.frustum as { fovy?: number };
    const perspective3D = frustum.fovy !== undefined && (view.mode === undefined || view.mode === SceneMode.SCENE3D);
    const b = scratchBrickView;
    b.cameraPosition = perspective3D ? camera.positionWC : undefined;
    b.pixelsAngle = perspective3D
      ? (2 * Math.tan(frustum.fovy! / 2)) / Math.max(1, view.context.drawingBufferHeight)
      : 0;
    b.metresPerPixel = metresPerPixel;
    b.rectangle = rectangle;
    b.heightRangeM[0] = heights[0];
    b.heightRangeM[1] = heights[heights.length - 1];
    return b;
  }

  /** Reports once that no level fits (the primitives then draw nothing rather than throw out of their update()). */
  private reportLevelTooLarge(): void {
    if (this.levelTooLargeReported) return;
    this.levelTooLargeReported = true;
    this.reportGpuLimit(
      "TyphoonField",
      `TyphoonField: even level 0's bricks in view do not fit gpuMemoryBudgetBytes (${this.options.gpuMemoryBudgetBytes}) ` +
        `(${FIELD_DEFAULTS.pyramidsPerVariable} time steps of each variable drawn) or the maximum 3D texture size ` +
        `(${ContextLimits.maximum3DTextureSize}); ` +
        "nothing of it is drawn. Raise gpuMemoryBudgetBytes or build coarser tiles.",
    );
  }

  private show(
    v: number,
    shown: ShownPair,
    entry0: BrickPyramid,
    entry1: BrickPyramid,
    index0: number,
    index1: number,
    format: TextureFormat,
  ): void {
    if (shown.result !== undefined) {
      this.textures.setPinned(v, shown.result.timeIndex0, false);
      this.textures.setPinned(v, shown.result.timeIndex1, false);
    }
    this.textures.setPinned(v, index0, true);
    this.textures.setPinned(v, index1, true);
    shown.entry0 = entry0;
    shown.entry1 = entry1;
    const result = shown.result ?? ({} as VolumeTextures);
    result.timeIndex0 = index0;
    result.timeIndex1 = index1;
    result.linear = format.linear;
    result.motion ??= createStormMotion();
    shown.result = result;
  }

  /** Points `result` at its pyramids' current textures (an atlas is replaced when it grows) and drawn level. */
  private refresh(result: VolumeTextures, entry0: BrickPyramid, entry1: BrickPyramid): void {
    const level = entry0.drawnLevel;
    result.atlas0 = entry0.atlas;
    result.atlas1 = entry1.atlas;
    result.pageTable0 = entry0.pageTable;
    result.pageTable1 = entry1.pageTable;
    result.pageLevels0 = entry0.pageLevels;
    result.pageLevels1 = entry1.pageLevels;
    result.rangeTexture0 = entry0.rangeAtlas;
    result.rangeTexture1 = entry1.rangeAtlas;
    result.level = level;
    result.size = this.levelSizes[level];
    result.bounds = this.bounds[level];
  }

  private raiseError(failure: TileFailure): void {
    this.report({ ...failure, kind: "tile", message: `Tile ${failure.url} failed to load: ${failure.message}` });
  }

  /**
   * Called by a primitive that finds the WebGL context lost: raises one "context-lost" error on {@link errorEvent}
   * (later calls do nothing). The primitives stop drawing; the field's textures went with the context.
   */
  reportContextLost(primitive: string): void {
    if (this.contextLostReported) return;
    this.contextLostReported = true;
    this.report({
      kind: "context-lost",
      primitive,
      message:
        `${primitive}: the WebGL context was lost (GPU reset or reclaimed by the browser); the typhoon layers stopped ` +
        "drawing. Reload the page, or create a new Viewer and new primitives, to draw them again.",
    });
  }

  /**
   * Called by a primitive whose options need more than this GPU allows: raises a "gpu-limit" error on
   * {@link errorEvent} with `message` (the primitive reports each problem once and draws nothing meanwhile).
   */
  reportGpuLimit(primitive: string, message: string): void {
    this.report({ kind: "gpu-limit", primitive, message });
  }

  private report(error: TyphoonFieldError): void {
    try {
      this.errorEvent.raiseEvent(error);
    } catch (listenerError) {
      // A throwing listener must not turn a reported failure into an unhandled rejection or an exception in update().
      console.error(listenerError);
    }
  }

  private indexOf(variable: string, who: string): number {
    this.checkNotDestroyed(who);
    const index = this.variableIndex.get(variable);
    if (index === undefined) {
      throw new DeveloperError(
        `TyphoonField.${who}: variable must be one of ${this.tiles.variableNames.map((n) => `"${n}"`).join(", ")}, got ${JSON.stringify(variable)}.`,
      );
    }
    return index;
  }

  private checkTimeIndex(timeIndex: number, who: string): void {
    if (!Number.isInteger(timeIndex) || timeIndex < 0 || timeIndex >= this.times.length) {
      throw new DeveloperError(
        `TyphoonField.${who}: timeIndex must be an integer in [0, ${this.times.length - 1}], got ${timeIndex}.`,
      );
    }
  }

  private checkLevel(level: number | undefined, who: string): number {
    const last = this.manifest.tiles.levels.length - 1;
    if (level === undefined) return last;
    if (!Number.isInteger(level) || level < 0 || level > last) {
      throw new DeveloperError(`TyphoonField.${who}: level must be an integer in [0, ${last}], got ${level}.`);
    }
    return level;
  }

  private checkNotDestroyed(who: string): void {
    if (this.destroyed) throw new DeveloperError(`TyphoonField.${who}: this field was destroyed.`);
  }
}
