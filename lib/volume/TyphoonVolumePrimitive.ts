import {
  BoundingSphere,
  DeveloperError,
  Ellipsoid,
  Intersect,
  JulianDate,
  SceneMode,
  type Camera,
  type Cartesian2,
  type MapProjection,
  type OrientedBoundingBox,
} from "cesium";
import { assertCapabilities } from "../cesium/capabilities";
import { encodeHalfFloats } from "../data/halfFloat";
import { isContextLost } from "../cesium/gl";
import type { FrameState } from "../cesium/types";
import { TyphoonField } from "../field/TyphoonField";
import { checkOptionIn, resolveIn } from "../options/optionTable";
import { drawVolumeLegend, type VolumeLegendOptions } from "./legend";
import { buildOpaqueAhead, buildTransferFunction, mayHaveEmptyCells } from "./transferFunction";
import { mapRayGeometry } from "./mapGeometry";
import { MapBounds, updateBoundingSphere } from "./volumeBounds";
import {
  TRANSFER_FUNCTION_SIZE,
  type ClipBounds,
  type ColorStop,
  type EdgeOptions,
  type InterpolationMode,
  type OpacityStop,
  type ResolvedVolumeOptions,
  type SilhouetteOptions,
  type TyphoonVolumeOptions,
  type VolumeOptionValues,
} from "./volumeTypes";
import { createLayout, isEmptyBox, updateLayout } from "./volumeLayout";
import { VOLUME_DEFAULTS, VOLUME_OPTIONS, VOLUME_WHO, type VolumeOptionContext } from "./volumeOptions";
import { pickVolume, type VolumePickResult } from "./volumePick";
import { VolumeRenderer } from "./VolumeRenderer";
import type { RaymarchShaderKey } from "./volumeShaders";
import { VolumeUniforms } from "./volumeUniforms";
import { ParticleVolumeFusion } from "../fusion/ParticleVolumeFusion";

const scratchKey: RaymarchShaderKey = {
  interpolation: "hybrid",
  silhouette: false,
  logDepth: false,
  fusion: "off",
  stormMotion: false,
  emptySpace: false,
};

/**
 * A ray-cast volume of one field variable (wind speed by default), drawn on the globe as the shell segment of its
 * lat/lon/height box: front-to-back compositing, four interpolation modes including the paper's hybrid, a transfer
 * function, sections, Sobel edges and time blending between the field's steps.
 *
 * @example
 * ```ts
 * const field = await TyphoonField.fromUrl("tiles/manifest.json");
 * viewer.scene.primitives.add(new TyphoonVolumePrimitive({ field, variable: "speed" }));
 * ```
 *
 * @remarks Every option's default and units: {@link VOLUME_DEFAULTS} and docs/volume.md. Setters take effect on the next
 * frame; changing the interpolation, silhouette or log depth rebuilds the shader once.
 */
export class TyphoonVolumePrimitive {
  /** The field the textures come from. */
  readonly field: TyphoonField;
  /** The options in effect, checked against VOLUME_OPTIONS: the uniforms and pick() read this one object. */
  private readonly opts: ResolvedVolumeOptions;
  private readonly optionContext: VolumeOptionContext;
  private readonly explicitFusion: ParticleVolumeFusion | undefined;
  private fusionGroup: ParticleVolumeFusion | undefined;
  private readonly table = new Uint16Array(TRANSFER_FUNCTION_SIZE * 4);
  /** For each table texel, the first with opacity at or after it (empty-space skipping). */
  private readonly opaqueAhead = new Uint16Array(TRANSFER_FUNCTION_SIZE);
  /** The same as half floats, as the GPU reads it. */
  private readonly opaqueAheadHalves = new Uint16Array(TRANSFER_FUNCTION_SIZE);
  private tableDirty = true;
  /** False while the table texture holds an older table than `table` (uploaded on the next drawn frame). */
  private tableUploaded = false;
  /** Whether any cell of the variable can draw nothing under the table (mayHaveEmptyCells); stale when undefined. */
  private emptyCellsPossible: boolean | undefined;
  /** The opacity length when none is given: one latitude cell of the finest level, metres. */
  private readonly defaultOpacityLengthM: number;
  private readonly layout = createLayout();
  private readonly uniforms = new VolumeUniforms();
  private readonly boundingSphere = new BoundingSphere();
  private readonly renderer: VolumeRenderer;
  private readonly boundsKey = new Float64Array(6).fill(NaN);
  /** 2D and Columbus view: the box on the map drawn (continuous across the antimeridian) and culled by. */
  private readonly mapBounds = new MapBounds();
  /** The last render frame's scene mode and map projection: pick() marches the same geometry the frame drew. */
  private lastProjection: MapProjection | undefined;
  private lastModeDrawn: SceneMode = SceneMode.SCENE3D;
  private morphWarned = false;
  private layoutReady = false;
  private lastCamera: Camera | undefined;
  private readonly lastTime = new JulianDate();
  private destroyed = false;

  /** @throws DeveloperError naming the option when one is invalid, or for a variable the field does not have. */
  constructor(options: TyphoonVolumeOptions) {
    if (!(options?.field instanceof TyphoonField)) {
      throw new DeveloperError(
        `TyphoonVolumePrimitive: options.field must be a TyphoonField, got ${typeof options?.field}.`,
      );
    }
    this.field = options.field;
    this.optionContext = { variables: this.field.variables };
    // The variable is checked first (also when left out): the default value range is its [min, max].
    const d = VOLUME_DEFAULTS;
    const variable = checkOptionIn(
      VOLUME_OPTIONS,
      VOLUME_WHO,
      "variable",
      options.variable ?? d.variable,
      this.optionContext,
      d.variable,
    );
    const given = { ...options, variable };
    const resolved = resolveIn(VOLUME_OPTIONS, VOLUME_WHO, d, given, this.optionContext, ["field", "fusionGroup"]);
    const meta = this.field.variables[resolved.variable];
    this.defaultOpacityLengthM = (this.field.grid.latitude.step * Math.PI * Ellipsoid.WGS84.maximumRadius) / 180;
    this.opts = {
      ...resolved,
      valueRange: resolved.valueRange ?? [meta.min, meta.max],
      opacityLengthM: resolved.opacityLengthM ?? this.defaultOpacityLengthM,
    };
    if (options.fusionGroup !== undefined && !(options.fusionGroup instanceof ParticleVolumeFusion)) {
      throw new DeveloperError("TyphoonVolumePrimitive: options.fusionGroup must be a ParticleVolumeFusion.");
    }
    this.explicitFusion = options.fusionGroup;
    this.renderer = new VolumeRenderer(this, this.uniforms, this.boundingSphere);
  }

  /**
   * Checks one option against {@link VOLUME_OPTIONS} and keeps it: the one path of every setter. What depends on it
   * is refreshed here (the transfer-function table; the edge target freed when edges turn off).
   */
  private setOption<K extends keyof VolumeOptionValues>(name: K, value: unknown): void {
    this.checkNotDestroyed(name);
    const checked = checkOptionIn(VOLUME_OPTIONS, VOLUME_WHO, name, value, this.optionContext, this.opts[name]);
    (this.opts as VolumeOptionValues)[name] = checked;
    if (name === "colorStops" || name === "opacityStops") this.tableDirty = true;
    if (name === "opacityStops" || name === "valueRange") this.emptyCellsPossible = undefined;
    // Turning edges off frees their offscreen target now, not on the next drawn frame.
    if (name === "edges" && !this.opts.edges.enabled) this.renderer.releaseEdges();
  }

  /** The variable drawn (read-only). */
  get variable(): string {
    return this.opts.variable;
  }
  /** False: nothing is drawn and update() returns at once. */
  get show(): boolean {
    return this.opts.show;
  }
  set show(value: boolean) {
    this.setOption("show", value);
  }
  /**
   * Whether the volume fuses with the particles (paper §3.3): each ray stops at the nearest particle or opaque
   * surface and the volume blends over the particle colour. False reproduces the plain overlay, particles drawn
   * over the volume everywhere (the paper's Fig. 14 and Supplementary Fig. 8A).
   */
  get fusion(): boolean {
    return this.opts.fusion;
  }
  set fusion(value: boolean) {
    this.setOption("fusion", value);
  }
  /** λ of Eq. 12, in [0, 1]; see {@link VOLUME_OPTIONS}.fusionLambda. */
  get fusionLambda(): number {
    return this.opts.fusionLambda;
  }
  set fusionLambda(value: number) {
    this.setOption("fusionLambda", value);
  }
  /** Resampling mode; see {@link InterpolationMode}. Changing it rebuilds the shader once. */
  get interpolation(): InterpolationMode {
    return this.opts.interpolation;
  }
  set interpolation(value: InterpolationMode) {
    this.setOption("interpolation", value);
  }
  /** s of Eq. 9, an integer in [1, 64]. */
  get hybridSpacing(): number {
    return this.opts.hybridSpacing;
  }
  set hybridSpacing(value: number) {
    this.setOption("hybridSpacing", value);
  }
  /** Sample spacing along a ray, voxels, [0.01, 16]. */
  get stepVoxels(): number {
    return this.opts.stepVoxels;
  }
  set stepVoxels(value: number) {
    this.setOption("stepVoxels", value);
  }
  /** Most samples per ray, an integer in [1, 4096]. */
  get maximumSamples(): number {
    return this.opts.maximumSamples;
  }
  set maximumSamples(value: number) {
    this.setOption("maximumSamples", value);
  }
  /** Accumulated opacity that ends a ray, (0, 1] (1: never early). */
  get earlyTerminationAlpha(): number {
    return this.opts.earlyTerminationAlpha;
  }
  set earlyTerminationAlpha(value: number) {
    this.setOption("earlyTerminationAlpha", value);
  }
  /** Per-pixel jittered ray start. */
  get jitter(): boolean {
    return this.opts.jitter;
  }
  set jitter(value: boolean) {
    this.setOption("jitter", value);
  }
  /** Pass over samples in cells the transfer function draws nothing of; see {@link VOLUME_OPTIONS}. */
  get emptySpaceSkipping(): boolean {
    return this.opts.emptySpaceSkipping;
  }
  set emptySpaceSkipping(value: boolean) {
    this.setOption("emptySpaceSkipping", value);
  }
  /** Factor on data heights before scene.verticalExaggeration, [0.001, 10 000] (shared with the particles). */
  get heightExaggeration(): number {
    return this.opts.heightExaggeration;
  }
  set heightExaggeration(value: number) {
    this.setOption("heightExaggeration", value);
  }
  /** Colour ramp stops (positions in [0, 1] of valueRange). Setting one re-uploads the 2 KiB table. */
  get colorStops(): readonly ColorStop[] {
    return this.opts.colorStops;
  }
  set colorStops(value: readonly ColorStop[]) {
    this.setOption("colorStops", value);
  }
  /** Opacity stops (the opacity of `opacityLengthM` of path). Setting one re-uploads the 2 KiB table. */
  get opacityStops(): readonly OpacityStop[] {
    return this.opts.opacityStops;
  }
  set opacityStops(value: readonly OpacityStop[]) {
    this.setOption("opacityStops", value);
  }
  /**
   * The path length, metres of the drawn scene, that the opacity stops' opacity is for; undefined sets the default
   * back (one latitude cell of the field's finest level).
   */
  get opacityLengthM(): number {
    return this.opts.opacityLengthM;
  }
  set opacityLengthM(value: number | undefined) {
    if (value === undefined) {
      this.checkNotDestroyed("opacityLengthM");
      this.opts.opacityLengthM = this.defaultOpacityLengthM;
    } else this.setOption("opacityLengthM", value);
  }
  /** [min, max] mapped onto the transfer function, the variable's units. */
  get valueRange(): readonly [number, number] {
    return this.opts.valueRange;
  }
  set valueRange(value: readonly [number, number]) {
    this.setOption("valueRange", value);
  }
  /** The section drawn (degrees, data metres); {} for the whole domain. */
  get clip(): ClipBounds {
    return this.opts.clip;
  }
  set clip(value: ClipBounds) {
    this.setOption("clip", value);
  }
  /** Sobel edge enhancement; a partial object updates the fields it names. */
  get edges(): EdgeOptions {
    return this.opts.edges;
  }
  set edges(value: Partial<EdgeOptions>) {
    this.setOption("edges", value);
  }
  /** Gradient silhouettes; a partial object updates the fields it names. */
  get silhouette(): SilhouetteOptions {
    return this.opts.silhouette;
  }
  set silhouette(value: Partial<SilhouetteOptions>) {
    this.setOption("silhouette", value);
  }
  /** Accumulated opacity, in (0, 1), at which {@link pick} reports a hit. */
  get pickOpacity(): number {
    return this.opts.pickOpacity;
  }
  set pickOpacity(value: number) {
    this.setOption("pickOpacity", value);
  }

  /**
   * The transfer function as the GPU sees it: 256 RGBA texels of half floats (IEEE binary16 bits) over valueRange,
   * alpha the opacity of `opacityLengthM` of path.
   */
  get transferFunctionTable(): Uint16Array {
    if (this.tableDirty) this.rebuildTable();
    return this.table;
  }

  /** Draws the colour bar with the variable's units into `canvas`; see {@link drawVolumeLegend}. */
  drawLegend(canvas: HTMLCanvasElement, options: Partial<VolumeLegendOptions> = {}): HTMLCanvasElement {
    return drawVolumeLegend(canvas, {
      table: this.transferFunctionTable,
      valueRange: this.opts.valueRange,
      units: this.field.variables[this.opts.variable].units,
      ...options,
    });
  }

  /**
   * The point under `windowPosition` (CSS pixels from the top left) where the volume's accumulated opacity reaches
   * `pickOpacity`, from the field's CPU tiles at the last drawn time: `{ longitude, latitude, height (data metres),
   * value }`, or undefined for a miss, before the first frame, during a scene-mode morph, or where the tiles are not
   * on the CPU (TyphoonField.prepareSample). In every scene mode: in 2D and Columbus view along the map's ray. Performance: one CPU ray march, O(samples · levels).
   */
  pick(windowPosition: Cartesian2): VolumePickResult | undefined {
    this.checkNotDestroyed("pick");
    if (!this.layoutReady || this.lastCamera === undefined || this.lastModeDrawn === SceneMode.MORPHING)
      return undefined;
    const opts = this.opts;
    const geometry =
      this.lastModeDrawn === SceneMode.SCENE3D || this.lastProjection === undefined
        ? undefined
        : mapRayGeometry(this.lastProjection, this.layout);
    return pickVolume(
      this.lastCamera,
      windowPosition,
      this.field,
      opts.variable,
      this.lastTime,
      this.layout,
      // field.sample is trilinear already: every sample is read directly (no hybrid lerp), so the value reported is
      // the field's at the point reported. Segment midpoints, as the GPU without jitter.
      { ...opts, interpolation: "trilinear", table: this.transferFunctionTable, sampleOffset: 0.5 },
      opts.pickOpacity,
      geometry,
    );
  }

  /**
   * Called by Cesium each frame, in every scene mode (in 2D and Columbus view the ray march runs through a box of
   * map coordinates: docs/scene-modes.md). Pushes nothing when hidden, in pick passes, during a scene-mode morph
   * (one console warning), off screen or before data arrive; never throws for a run-time condition (a lost context is reported through
   * `field.errorEvent`).
   * @throws DeveloperError after {@link destroy}, and on the first frame of a context without WebGL2.
   */
  update(frameState: FrameState): void {
    this.checkNotDestroyed("update");
    const opts = this.opts;
    if (!opts.show || !frameState.passes.render) return;
    const mode = frameState.mode;
    this.lastModeDrawn = mode;
    this.lastProjection = frameState.mapProjection;
    // A morph moves every point between the globe and the map (no closed-form inverse for a ray march): the volume
    // is hidden for it and drawn again in the mode it ends in, and says so once.
    if (mode === SceneMode.MORPHING) {
      if (!this.morphWarned) {
        this.morphWarned = true;
        console.warn(
          `${VOLUME_WHO}: not drawn during a scene-mode morph; it is drawn again when the morph ends (docs/scene-modes.md).`,
        );
      }
      return;
    }
    assertCapabilities(frameState.context, VOLUME_WHO);
    if (isContextLost(frameState.context)) {
      this.field.reportContextLost(VOLUME_WHO);
      return;
    }
    const textures = this.field.getVolumeTextures(frameState, opts.variable, frameState.time);
    if (textures === undefined) return;
    updateLayout(
      this.layout,
      textures.bounds,
      textures.size,
      this.field.grid.heights,
      opts.clip,
      opts.heightExaggeration,
      frameState.verticalExaggeration,
      frameState.verticalExaggerationRelativeHeight,
    );
    this.layoutReady = true;
    this.lastCamera = frameState.camera;
    JulianDate.clone(frameState.time, this.lastTime);
    if (isEmptyBox(this.layout.box)) return;
    let bounds: BoundingSphere | OrientedBoundingBox = this.boundingSphere;
    if (mode === SceneMode.SCENE3D) {
      updateBoundingSphere(this.layout.box, this.boundsKey, this.boundingSphere);
    } else {
      bounds = this.mapBounds.update(this.layout.box, frameState.mapProjection);
      this.uniforms.setMap(frameState.mapProjection, this.mapBounds.drawn);
    }
    if (frameState.cullingVolume.computeVisibility(bounds) === Intersect.OUTSIDE) return;
    if (this.tableDirty) this.rebuildTable();
    if (!this.tableUploaded) {
      this.renderer.setTable(frameState.context, this.table, this.opaqueAheadHalves);
      this.tableUploaded = true;
    }
    const u = this.uniforms;
    u.volume0 = textures.atlas0;
    u.volume1 = textures.atlas1;
    u.pages0 = textures.pageTable0;
    u.pages1 = textures.pageTable1;
    u.cellRanges0 = textures.rangeTexture0;
    u.cellRanges1 = textures.rangeTexture1;
    u.timeWeight = textures.weight;
    u.setLayout(this.layout);
    u.setStormMotion(textures.motion, textures.bounds);
    u.setOptions(opts);
    // Textures the GPU cannot filter (R32F without OES_texture_float_linear) take the manual path.
    scratchKey.interpolation =
      opts.interpolation === "trilinear" && !textures.linear ? "trilinear-manual" : opts.interpolation;
    scratchKey.silhouette = opts.silhouette.enabled;
    scratchKey.stormMotion = textures.motion.active;
    if (this.emptyCellsPossible === undefined) {
      const meta = this.field.variables[opts.variable];
      this.emptyCellsPossible = mayHaveEmptyCells(this.opaqueAhead, meta.min, meta.max, opts.valueRange);
    }
    scratchKey.emptySpace = opts.emptySpaceSkipping && scratchKey.interpolation !== "hybrid" && this.emptyCellsPossible;
    scratchKey.logDepth = frameState.useLogDepth;
    const fusion = opts.fusion ? this.joinFusion(frameState) : undefined;
    scratchKey.fusion = fusion === undefined ? "off" : opts.edges.enabled ? "fused-edges" : "fused";
    u.fusionLambda = opts.fusionLambda;
    this.renderer.queue(frameState, scratchKey, opts.edges.enabled, fusion, bounds);
  }

  /** The fusion group, joined on the first fused frame (released by destroy). */
  private joinFusion(frameState: FrameState): ParticleVolumeFusion {
    if (this.fusionGroup === undefined) {
      this.fusionGroup = this.explicitFusion ?? ParticleVolumeFusion.forContext(frameState.context);
      this.fusionGroup.retain();
    }
    return this.fusionGroup;
  }

  /** True after {@link destroy}. */
  isDestroyed(): boolean {
    return this.destroyed;
  }

  /** Frees the primitive's GPU resources (programs, transfer-function texture, edge target); not the field's. */
  destroy(): undefined {
    if (this.destroyed) return undefined;
    this.destroyed = true;
    this.renderer.destroy();
    this.fusionGroup?.release();
    this.fusionGroup = undefined;
    return undefined;
  }

  private checkNotDestroyed(who: string): void {
    if (this.destroyed) throw new DeveloperError(`TyphoonVolumePrimitive.${who}: this primitive was destroyed.`);
  }

  private rebuildTable(): void {
    buildTransferFunction(this.opts.colorStops, this.opts.opacityStops, this.table);
    buildOpaqueAhead(this.table, this.opaqueAhead);
    encodeHalfFloats(this.opaqueAhead, this.opaqueAheadHalves);
    this.tableDirty = false;
    this.tableUploaded = false;
  }
}
