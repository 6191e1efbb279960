import { BoundingSphere, DeveloperError, Intersect, JulianDate, SceneMode, type Camera, type Cartesian2 } from "cesium";
import { assertSupportedCesium } from "../cesium/capabilities";
import { isContextLost } from "../cesium/gl";
import type { FrameState } from "../cesium/types";
import { assertWebGL2 } from "../cesium/capabilities";
import { TyphoonField } from "../field/TyphoonField";
import type { MarchSettings } from "./cpuRayCaster";
import { drawVolumeLegend, type VolumeLegendOptions } from "./legend";
import { buildTransferFunction } from "./transferFunction";
import { updateBoundingSphere } from "./volumeBounds";
import {
  TRANSFER_FUNCTION_SIZE,
  VOLUME_DEFAULTS,
  type ClipBounds,
  type ColorStop,
  type EdgeOptions,
  type InterpolationMode,
  type OpacityStop,
  type SilhouetteOptions,
  type TyphoonVolumeOptions,
} from "./volumeDefaults";
import { createLayout, isEmptyBox, updateLayout } from "./volumeLayout";
import * as check from "./volumeOptions";
import { pickVolume, type VolumePickResult } from "./volumePick";
import { VolumeRenderer } from "./VolumeRenderer";
import type { RaymarchShaderKey } from "./volumeShaders";
import { VolumeUniforms, type MarchUniformInput } from "./volumeUniforms";
import { ParticleVolumeFusion } from "../fusion/ParticleVolumeFusion";

const scratchSize: [number, number, number] = [1, 1, 1];
const scratchKey: RaymarchShaderKey = { interpolation: "hybrid", silhouette: false, logDepth: false, fusion: "off" };
const scratchMarch: MarchUniformInput = {
  stepVoxels: 0,
  earlyTerminationAlpha: 1,
  hybridSpacing: 1,
  jitter: false,
  maximumSamples: 1,
  valueRange: [0, 1],
  silhouetteStrength: 0,
  silhouetteExponent: 1,
  edgeThreshold: 0,
  edgeStrength: 0,
  edgeColor: [1, 1, 1],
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
  /** The variable drawn. */
  readonly variable: string;
  /** False: nothing is drawn and update() returns at once. */
  show: boolean;
  private interpolationMode: InterpolationMode;
  private spacing: number;
  private step: number;
  private samples: number;
  private termination: number;
  private jitterOn: boolean;
  private exaggeration: number;
  private colors: readonly ColorStop[];
  private opacities: readonly OpacityStop[];
  private range: [number, number];
  private clipBounds: ClipBounds;
  private edgeOptions: EdgeOptions;
  private edgeRgb: number[];
  private silhouetteOptions: SilhouetteOptions;
  private pickThreshold: number;
  private fused: boolean;
  private lambda: number;
  private readonly explicitFusion: ParticleVolumeFusion | undefined;
  private fusionGroup: ParticleVolumeFusion | undefined;
  private readonly table = new Uint8Array(TRANSFER_FUNCTION_SIZE * 4);
  private tableDirty = true;
  private readonly layout = createLayout();
  private readonly uniforms = new VolumeUniforms();
  private readonly boundingSphere = new BoundingSphere();
  private readonly renderer: VolumeRenderer;
  private readonly boundsKey = new Float64Array(6).fill(NaN);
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
    this.renderer = new VolumeRenderer(this, this.uniforms, this.boundingSphere);
    const variable = options.variable ?? VOLUME_DEFAULTS.variable;
    const meta = this.field.variables[variable];
    if (typeof variable !== "string" || meta === undefined) {
      const names = Object.keys(this.field.variables).map((n) => `"${n}"`);
      throw new DeveloperError(
        `TyphoonVolumePrimitive: variable must be one of the field's ${names.join(", ")}, got ${JSON.stringify(variable)}.`,
      );
    }
    this.variable = variable;
    const d = VOLUME_DEFAULTS;
    this.show = check.checkBoolean("show", options.show ?? d.show);
    this.interpolationMode = check.checkInterpolation(options.interpolation ?? d.interpolation);
    this.spacing = check.checkInteger("hybridSpacing", options.hybridSpacing ?? d.hybridSpacing, 1, 64);
    this.step = check.checkNumber("stepVoxels", options.stepVoxels ?? d.stepVoxels, 0.01, 16);
    this.samples = check.checkInteger("maximumSamples", options.maximumSamples ?? d.maximumSamples, 1, 4096);
    this.termination = check.checkTermination(options.earlyTerminationAlpha ?? d.earlyTerminationAlpha);
    this.jitterOn = check.checkBoolean("jitter", options.jitter ?? d.jitter);
    this.exaggeration = check.checkNumber(
      "heightExaggeration",
      options.heightExaggeration ?? d.heightExaggeration,
      0.001,
      1e4,
    );
    this.colors = options.colorStops ?? d.colorStops;
    check.checkColorStops(this.colors);
    this.opacities = options.opacityStops ?? d.opacityStops;
    check.checkOpacityStops(this.opacities);
    this.range = check.checkValueRange(options.valueRange ?? [meta.min, meta.max]);
    this.clipBounds = check.checkClip(options.clip ?? d.clip);
    this.edgeOptions = { ...d.edges };
    this.edgeRgb = [1, 1, 1];
    this.edges = options.edges ?? {};
    this.silhouetteOptions = { ...d.silhouette };
    this.silhouette = options.silhouette ?? {};
    this.pickThreshold = check.checkNumber("pickOpacity", options.pickOpacity ?? d.pickOpacity, 0, 1, true);
    this.fused = check.checkBoolean("fusion", options.fusion ?? d.fusion);
    this.lambda = check.checkNumber("fusionLambda", options.fusionLambda ?? d.fusionLambda, 0, 1);
    if (options.fusionGroup !== undefined && !(options.fusionGroup instanceof ParticleVolumeFusion)) {
      throw new DeveloperError("TyphoonVolumePrimitive: options.fusionGroup must be a ParticleVolumeFusion.");
    }
    this.explicitFusion = options.fusionGroup;
  }

  /**
   * Whether the volume fuses with the particles (paper §3.3): each ray stops at the nearest particle or opaque
   * surface and the volume blends over the particle colour. False reproduces the plain overlay, particles drawn
   * over the volume everywhere (the paper's Fig. 14 and Supplementary Fig. 8A).
   */
  get fusion(): boolean {
    return this.fused;
  }

  set fusion(value: boolean) {
    this.fused = check.checkBoolean("fusion", value);
  }

  /** λ of Eq. 12, in [0, 1]; see {@link VOLUME_DEFAULTS}.fusionLambda. */
  get fusionLambda(): number {
    return this.lambda;
  }

  set fusionLambda(value: number) {
    this.lambda = check.checkNumber("fusionLambda", value, 0, 1);
  }

  /** Resampling mode; see {@link InterpolationMode}. */
  get interpolation(): InterpolationMode {
    return this.interpolationMode;
  }
  set interpolation(value: InterpolationMode) {
    this.interpolationMode = check.checkInterpolation(value);
  }
  /** s of Eq. 9, an integer ≥ 1. */
  get hybridSpacing(): number {
    return this.spacing;
  }
  set hybridSpacing(value: number) {
    this.spacing = check.checkInteger("hybridSpacing", value, 1, 64);
  }
  /** Sample spacing along a ray, voxels. */
  get stepVoxels(): number {
    return this.step;
  }
  set stepVoxels(value: number) {
    this.step = check.checkNumber("stepVoxels", value, 0.01, 16);
  }
  /** Most samples per ray. */
  get maximumSamples(): number {
    return this.samples;
  }
  set maximumSamples(value: number) {
    this.samples = check.checkInteger("maximumSamples", value, 1, 4096);
  }
  /** Accumulated opacity that ends a ray (1: never early). */
  get earlyTerminationAlpha(): number {
    return this.termination;
  }
  set earlyTerminationAlpha(value: number) {
    this.termination = check.checkTermination(value);
  }
  /** Per-pixel jittered ray start. */
  get jitter(): boolean {
    return this.jitterOn;
  }
  set jitter(value: boolean) {
    this.jitterOn = check.checkBoolean("jitter", value);
  }
  /** Factor on data heights before scene.verticalExaggeration. */
  get heightExaggeration(): number {
    return this.exaggeration;
  }
  set heightExaggeration(value: number) {
    this.exaggeration = check.checkNumber("heightExaggeration", value, 0.001, 1e4);
  }
  /** Colour ramp stops (positions in [0, 1] of valueRange). Setting one re-uploads the 1 KiB table. */
  get colorStops(): readonly ColorStop[] {
    return this.colors;
  }
  set colorStops(value: readonly ColorStop[]) {
    check.checkColorStops(value);
    this.colors = value;
    this.tableDirty = true;
  }
  /** Opacity stops (per voxel of path). */
  get opacityStops(): readonly OpacityStop[] {
    return this.opacities;
  }
  set opacityStops(value: readonly OpacityStop[]) {
    check.checkOpacityStops(value);
    this.opacities = value;
    this.tableDirty = true;
  }
  /** [min, max] mapped onto the transfer function, the variable's units. */
  get valueRange(): readonly [number, number] {
    return this.range;
  }
  set valueRange(value: readonly [number, number]) {
    this.range = check.checkValueRange(value);
  }
  /** The section drawn (degrees, data metres); {} for the whole domain. */
  get clip(): ClipBounds {
    return this.clipBounds;
  }
  set clip(value: ClipBounds) {
    this.clipBounds = check.checkClip(value);
  }
  /** Sobel edge enhancement; a partial object updates the fields it names. */
  get edges(): EdgeOptions {
    return this.edgeOptions;
  }
  set edges(value: Partial<EdgeOptions>) {
    const next = { ...this.edgeOptions, ...value };
    check.checkBoolean("edges.enabled", next.enabled);
    check.checkNumber("edges.threshold", next.threshold, 0, 8);
    check.checkNumber("edges.strength", next.strength, 0, 1);
    this.edgeRgb = check.checkColor("edges.color", next.color);
    this.edgeOptions = next;
    // Turning edges off frees their offscreen target now, not on the next drawn frame.
    if (!next.enabled) this.renderer.releaseEdges();
  }
  /** Gradient silhouettes; a partial object updates the fields it names. */
  get silhouette(): SilhouetteOptions {
    return this.silhouetteOptions;
  }
  set silhouette(value: Partial<SilhouetteOptions>) {
    const next = { ...this.silhouetteOptions, ...value };
    check.checkBoolean("silhouette.enabled", next.enabled);
    check.checkNumber("silhouette.strength", next.strength, 0, 1);
    check.checkNumber("silhouette.exponent", next.exponent, 0.1, 64);
    this.silhouetteOptions = next;
  }

  /** The transfer function as the GPU sees it: 256 RGBA8 texels over valueRange (alpha per voxel). */
  get transferFunctionTable(): Uint8Array {
    if (this.tableDirty) this.rebuildTable();
    return this.table;
  }

  /** Draws the colour bar with the variable's units into `canvas`; see {@link drawVolumeLegend}. */
  drawLegend(canvas: HTMLCanvasElement, options: Partial<VolumeLegendOptions> = {}): HTMLCanvasElement {
    return drawVolumeLegend(canvas, {
      table: this.transferFunctionTable,
      valueRange: this.range,
      units: this.field.variables[this.variable].units,
      ...options,
    });
  }

  /**
   * The point under `windowPosition` (CSS pixels from the top left) where the volume's accumulated opacity reaches
   * `pickOpacity`, from the field's CPU tiles at the last drawn time: `{ longitude, latitude, height (data metres),
   * value }`, or undefined for a miss, before the first frame, or where the tiles are not on the CPU
   * (TyphoonField.prepareSample). Performance: one CPU ray march, O(samples · levels).
   */
  pick(windowPosition: Cartesian2): VolumePickResult | undefined {
    if (this.destroyed || !this.layoutReady || this.lastCamera === undefined) return undefined;
    return pickVolume(
      this.lastCamera,
      windowPosition,
      this.field,
      this.variable,
      this.lastTime,
      this.layout,
      // field.sample is trilinear already: every sample is read directly (no hybrid lerp), so the value reported is
      // the field's at the point reported.
      { ...this.marchSettings(), interpolation: "trilinear" },
      this.pickThreshold,
    );
  }

  /** Called by Cesium each frame. Pushes nothing when hidden, in pick passes, off screen or before data arrive. */
  update(frameState: FrameState): void {
    if (!this.show || !frameState.passes.render || frameState.mode !== SceneMode.SCENE3D) return;
    assertWebGL2(frameState.context, "TyphoonVolumePrimitive");
    assertSupportedCesium("TyphoonVolumePrimitive");
    if (isContextLost(frameState.context)) {
      this.field.reportContextLost("TyphoonVolumePrimitive");
      return;
    }
    const textures = this.field.getVolumeTextures(frameState, this.variable, frameState.time);
    if (textures === undefined) return;
    const { texture0 } = textures;
    scratchSize[0] = texture0.width;
    scratchSize[1] = texture0.height;
    scratchSize[2] = texture0.depth;
    updateLayout(
      this.layout,
      textures.bounds,
      scratchSize,
      this.field.grid.heights,
      this.clipBounds,
      this.exaggeration,
      frameState.verticalExaggeration,
      frameState.verticalExaggerationRelativeHeight,
    );
    this.layoutReady = true;
    this.lastCamera = frameState.camera;
    JulianDate.clone(frameState.time, this.lastTime);
    if (isEmptyBox(this.layout.box)) return;
    updateBoundingSphere(this.layout.box, this.boundsKey, this.boundingSphere);
    if (frameState.cullingVolume.computeVisibility(this.boundingSphere) === Intersect.OUTSIDE) return;
    if (this.tableDirty) this.rebuildTable();
    this.renderer.setTable(frameState.context, this.table);
    const u = this.uniforms;
    u.volume0 = textures.texture0;
    u.volume1 = textures.texture1;
    u.timeWeight = textures.weight;
    u.setLayout(this.layout);
    const march = scratchMarch;
    march.stepVoxels = this.step;
    march.earlyTerminationAlpha = this.termination;
    march.hybridSpacing = this.spacing;
    march.jitter = this.jitterOn;
    march.maximumSamples = this.samples;
    march.valueRange = this.range;
    march.silhouetteStrength = this.silhouetteOptions.strength;
    march.silhouetteExponent = this.silhouetteOptions.exponent;
    march.edgeThreshold = this.edgeOptions.threshold;
    march.edgeStrength = this.edgeOptions.strength;
    march.edgeColor = this.edgeRgb;
    u.setMarch(march);
    // Textures the GPU cannot filter (R32F without OES_texture_float_linear) take the manual path.
    scratchKey.interpolation =
      this.interpolationMode === "trilinear" && !textures.linear ? "trilinear-manual" : this.interpolationMode;
    scratchKey.silhouette = this.silhouetteOptions.enabled;
    scratchKey.logDepth = frameState.useLogDepth;
    const fusion = this.fused ? this.joinFusion(frameState) : undefined;
    scratchKey.fusion = fusion === undefined ? "off" : this.edgeOptions.enabled ? "fused-edges" : "fused";
    u.fusionLambda = this.lambda;
    this.renderer.queue(frameState, scratchKey, this.edgeOptions.enabled, fusion, this.boundingSphere);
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

  private marchSettings(): MarchSettings {
    return {
      interpolation: this.interpolationMode,
      hybridSpacing: this.spacing,
      stepVoxels: this.step,
      maximumSamples: this.samples,
      earlyTerminationAlpha: this.termination,
      valueRange: this.range,
      table: this.transferFunctionTable,
      sampleOffset: 0.5,
    };
  }

  private rebuildTable(): void {
    buildTransferFunction(this.colors, this.opacities, this.table);
    this.tableDirty = false;
  }
}
