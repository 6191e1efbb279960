import { DeveloperError, RuntimeError, SceneMode } from "cesium";
import { assertCapabilities } from "../cesium/capabilities";
import { createOncePerFrameCommand } from "../cesium/commands";
import { ContextLimits } from "../cesium/renderer";
import { isContextLost, readFloatTexture } from "../cesium/gl";
import type { Context, FrameState } from "../cesium/types";
import { drawnHeightMap } from "../geometry/drawnHeight";
import { ParticleVolumeFusion } from "../fusion/ParticleVolumeFusion";
import { toTimeMs } from "../field/fieldTime";
import type { VolumeBounds } from "../field/fieldTypes";
import { metresPerPixelOf } from "../field/viewMetrics";
import type { TyphoonField } from "../field/TyphoonField";
import { stormMotionUniformsInto } from "../shaders/stormMotionUniforms";
import { boundsInto, frameWindInto, spawnRectangleInto, windVariablesOf, type FrameWind } from "./fieldWind";
import { resolveOptions, type ResolvedParticleOptions, type WindParticleOptions } from "./particleOptions";
import { DensityPass } from "./DensityPass";
import { ParticleDraw } from "./ParticleDraw";
import {
  COLOR_BUFFER_FLOAT_REQUIRED_MESSAGE,
  ParticleTextures,
  particleTextureSize,
  trailTextureProblem,
} from "./ParticleTextures";
import { placementProblem } from "./RibbonPlacement";
import { SimulationClock, type FrameStep } from "./simulationClock";
import { SimulationPasses, type UpdateShaderKey } from "./SimulationPasses";
import { fastestDrawnSpeedMps, fastestWindsOf, mapStretch, trailPointStride, type FastestWinds } from "./trailDetail";

const WHO = "WindParticlePrimitive";

/** Birth stamps are float32 in the shaders: the step counter wraps below 2^24 to stay exact. */
const STEP_WRAP = 2 ** 24 - 2;

/** What {@link WindParticlePrimitive.readParticles} returns: the current state textures, 4 floats per particle. */
export interface ParticleSnapshot {
  readonly count: number;
  /** Longitude °, latitude °, height m, 1. */
  readonly position: Float32Array;
  /** u, v, w m/s, horizontal speed m/s. */
  readonly velocity: Float32Array;
  /** Age s, lifetime s, birth step, alive 1 / unplaced 0. */
  readonly state: Float32Array;
  /** Steps simulated so far. */
  readonly step: number;
}

/**
 * GPU wind particles for CesiumJS (the paper's section 3.2): particles tracked through a {@link TyphoonField} by
 * float32 ping-pong textures updated in GPU passes, drawn as arrow heads with trails of stored positions (a ribbon,
 * one triangle strip per particle) or as heads alone, coloured by speed.
 *
 * @example
 * const field = await TyphoonField.fromUrl("tiles/manifest.json");
 * const particles = viewer.scene.primitives.add(new WindParticlePrimitive({ field, particleCount: 8192, integrator: "rk4" }));
 * particles.setOptions({ widthPx: 2, trailLength: 24 });
 *
 * Performance: per frame one update pass (one texel per particle, see docs/particles.md for the texture fetches
 * of each integrator), a trail copy every `trailIntervalS`, for ribbons a placement pass after each step (one
 * texel per particle and trail point: positions converted once, not by every vertex), and one instanced draw:
 * count strips of 3 + 2 × trailLength vertices (2 × 4 per stored point with `smoothTrails`; fewer where the trails are
 * short on screen, `trailDetailPx`), or count point sprites with `trailStyle: "head"`. No allocation per frame.
 */
export class WindParticlePrimitive {
  /** The field the particles move through. */
  readonly field: TyphoonField;
  private opts: ResolvedParticleOptions;
  private readonly names: ReturnType<typeof windVariablesOf>;
  private textures: ParticleTextures | undefined;
  private readonly passes: SimulationPasses;
  private readonly draw: ParticleDraw;
  private readonly density: DensityPass;
  private readonly clock = new SimulationClock();
  private readonly frameCommand = createOncePerFrameCommand(this);
  private readonly shaderKey: { -readonly [K in keyof UpdateShaderKey]: UpdateShaderKey[K] } = {
    heightCount: 0,
    integrator: "rk2",
    verticalMotion: false,
    evenDensity: false,
    stormMotion: false,
  };
  private readonly wind: FrameWind = { u: undefined, v: undefined, w: undefined, weightPerS: 0 };
  private context: Context | undefined;
  private stepCounter = 0;
  private needsReset = true;
  private rampDirty = true;
  private trailElapsedS = 0;
  private headSlot = 0;
  /** Simulated seconds between the last two stored trail points (0 before the first). */
  private pointSpacingS = 0;
  /** Every how many stored points the ribbon draws one (trailDetailPx). */
  private pointStride = 1;
  /** The GPU-limit problem last reported (undefined while the options fit). */
  private reportedProblem: string | undefined;
  /** The options {@link overGpuLimit} last checked (setOptions replaces the object). */
  private limitCheckedFor: ResolvedParticleOptions | undefined;
  /** The field's fastest winds (for the ribbon's level of detail), read once. */
  private readonly fastestWinds: FastestWinds;
  /** True while the particles move or wait for the field's first textures: frames are wanted. */
  private wantsFrames = false;
  private readonly requestNextFrame = (): boolean => this.wantsFrames && this.opts.requestRenderWhileAnimating;
  private readonly explicitFusion: ParticleVolumeFusion | undefined;
  private fusion: ParticleVolumeFusion | undefined;
  private destroyed = false;

  /**
   * @param options - `field` is required; every other option defaults to {@link PARTICLE_DEFAULTS}.
   * @throws DeveloperError for a field without u and v, or an invalid option (naming it, what was expected, what came).
   * WebGL2 and float render targets are checked on the first frame (a RuntimeError saying which is missing).
   */
  constructor(options: WindParticleOptions) {
    if (options === undefined || options === null || typeof options.field?.getVolumeTextures !== "function") {
      throw new DeveloperError("WindParticlePrimitive: options.field must be a TyphoonField.");
    }
    this.field = options.field;
    this.names = windVariablesOf(options.field);
    this.fastestWinds = fastestWindsOf(options.field.variables, this.names);
    this.opts = resolveOptions(options, options.field.grid.heights.length);
    if (options.fusionGroup !== undefined && !(options.fusionGroup instanceof ParticleVolumeFusion)) {
      throw new DeveloperError("WindParticlePrimitive: options.fusionGroup must be a ParticleVolumeFusion.");
    }
    this.explicitFusion = options.fusionGroup;
    this.passes = new SimulationPasses(this);
    this.draw = new ParticleDraw(this);
    this.density = new DensityPass(this, this.passes.params.spawnRectDeg);
  }

  /** Whether the particles are simulated and drawn. While false nothing advances. Default true. */
  get show(): boolean {
    return this.opts.show;
  }

  set show(value: boolean) {
    this.setOptions({ show: value });
  }

  /** The options in effect (a frozen copy). */
  get options(): Readonly<ResolvedParticleOptions> {
    return Object.freeze({ ...this.opts });
  }

  /** Steps simulated so far (0 until the field's first textures arrive). */
  get stepCount(): number {
    return this.stepCounter;
  }

  /**
   * Every how many stored trail points the ribbon drew one in the last frame (1: every point; more where the
   * trails are short on screen, `trailDetailPx`).
   */
  get drawnPointStride(): number {
    return this.pointStride;
  }

  /**
   * Changes options at run time. Each is checked as in the constructor. Only what depends on a changed option
   * is rebuilt: `particleCount` and `trailLength` reallocate the particle textures (freeing the old ones at once) and
   * respawn; `seed` and `levels` respawn; `integrator`, `verticalMotion`, `trailStyle` and `smoothTrails` recompile one shader
   * on the next frame; `colorRamp` re-uploads 1 KiB; the rest are uniforms.
   */
  setOptions(options: Partial<Omit<WindParticleOptions, "field" | "fusionGroup">>): void {
    this.checkNotDestroyed("setOptions");
    const next = resolveOptions(options, this.field.grid.heights.length, this.opts);
    const changed = (name: keyof ResolvedParticleOptions): boolean => next[name] !== this.opts[name];
    if (changed("particleCount") || changed("trailLength")) this.freeTextures();
    if (changed("seed") || changed("levels")) this.needsReset = true;
    if (changed("colorRamp")) this.rampDirty = true;
    if (changed("show") && next.show) this.clock.restart();
    this.opts = next;
  }

  /**
   * Called by Cesium each frame. Advances the simulation once per frame, in render passes only (not in pick
   * passes), and not at all while `show` is false; then queues the draw, in every scene mode (3D, 2D, Columbus view
   * and the morphs between them: docs/scene-modes.md). Never throws for a run-time condition (a lost context goes to
   * `field.errorEvent`).
   * @throws DeveloperError after {@link destroy} and on the first frame of a context without WebGL2; RuntimeError
   * there without float render targets (EXT_color_buffer_float).
   */
  update(frameState: FrameState): void {
    this.checkNotDestroyed("update");
    const fs = frameState;
    if (!this.opts.show || !fs.passes.render) return;
    const context = fs.context;
    if (isContextLost(context)) {
      this.field.reportContextLost(WHO);
      return;
    }
    if (this.context !== context) this.checkContext(context);
    if (this.overGpuLimit()) return;
    const withW = this.opts.verticalMotion && this.names.w !== undefined;
    const timeMs = toTimeMs(fs.time, "frameState.time");
    const step = this.clock.advance(fs.frameNumber, timeMs, this.opts.wallClockMs(), this.opts);
    // A step that follows the clock samples the field from the step's start: the bracketing pair and weight of
    // [start, end] (at the end of the time range the field would already report the last step alone).
    const startMs = step !== undefined && step.followsClock ? timeMs - step.dtS * 1000 : timeMs;
    const draws = this.frameCommand.draws;
    draws.length = 0;
    if (!frameWindInto(this.field, fs, this.names, withW, startMs, this.wind)) {
      // Nothing to step through yet: the first frame with data starts from rest instead of jumping. In
      // requestRenderMode nothing else would render again when the field's tiles arrive, so ask for frames.
      this.clock.restart();
      this.wantsFrames = true;
      // While u and v change time steps a frame or more apart (each keeps its last pair until its next one is
      // in), the particles stay on screen where they are (submitFrame asks for the next frame too).
      if (this.textures !== undefined && this.wind.u !== undefined) this.submitFrame(fs, this.textures);
      else fs.afterRender.push(this.requestNextFrame);
      return;
    }
    const textures = this.ensureResources(context, withW);
    if (step !== undefined) this.queueStep(fs, textures, step);
    this.submitFrame(fs, textures);
  }

  /** Queues the draw (and the ribbon's placement where due), then submits the frame's passes if it has any. */
  private submitFrame(fs: FrameState, textures: ParticleTextures): void {
    this.queueDraw(fs, textures);
    const draws = this.frameCommand.draws;
    if (draws.length > 0) fs.commandList.push(this.frameCommand);
    if (this.wantsFrames && this.opts.requestRenderWhileAnimating) fs.afterRender.push(this.requestNextFrame);
  }

  /**
   * True when the options need textures past this GPU's maximum size: then nothing is drawn or stepped, and the
   * problem goes once to the field's errorEvent (kind "gpu-limit") instead of an exception out of update().
   */
  private overGpuLimit(): boolean {
    if (this.limitCheckedFor === this.opts) return this.reportedProblem !== undefined;
    this.limitCheckedFor = this.opts;
    const { particleCount, trailLength, trailStyle } = this.opts;
    const limit = ContextLimits.maximumTextureSize;
    const { width, height } = particleTextureSize(particleCount);
    const problem =
      trailTextureProblem(particleCount, trailLength, limit) ??
      (trailStyle === "ribbon" ? placementProblem(width, height, trailLength, limit) : undefined);
    if (problem !== undefined && problem !== this.reportedProblem) this.field.reportGpuLimit(WHO, problem);
    this.reportedProblem = problem;
    return problem !== undefined;
  }

  /** Once per context: the capabilities, then the context's fusion group (a new context frees the old one's GPU side). */
  private checkContext(context: Context): void {
    assertCapabilities(context, WHO);
    if (!context.colorBufferFloat) throw new RuntimeError(COLOR_BUFFER_FLOAT_REQUIRED_MESSAGE);
    if (this.context !== undefined) this.releaseGpu();
    this.context = context;
    // Another GPU, other limits.
    this.limitCheckedFor = undefined;
    this.fusion = this.explicitFusion ?? ParticleVolumeFusion.forContext(context);
    this.fusion.retain();
  }

  private ensureResources(context: Context, withW: boolean): ParticleTextures {
    if (this.textures === undefined) {
      this.textures = new ParticleTextures(context, this.opts.particleCount, this.opts.trailLength);
      this.needsReset = true;
    }
    const key = this.shaderKey;
    key.heightCount = this.field.grid.heights.length;
    key.integrator = this.opts.integrator;
    key.verticalMotion = withW;
    key.evenDensity = this.opts.densityRelaxationS > 0;
    key.stormMotion = this.wind.u!.motion.active;
    this.passes.ensure(context, this.textures, key);
    if (this.rampDirty) {
      this.draw.setColorRamp(context, this.opts.colorRamp);
      this.rampDirty = false;
    }
    return this.textures;
  }

  /** Fills the step's uniforms and queues the update pass (and the trail pass when a point is due) into the frame's draws. */
  private queueStep(fs: FrameState, textures: ParticleTextures, step: FrameStep): void {
    if (step.reset) this.needsReset = true;
    this.wantsFrames = step.dtS > 0 || this.opts.speedFactor > 0;
    if (step.dtS <= 0 && !this.needsReset) return;
    this.fillStepParameters(fs, step);
    const draws = this.frameCommand.draws;
    if (this.shaderKey.evenDensity) {
      draws.push(...this.density.queue(fs.context, textures, this.opts.particleCount));
      this.passes.params.density = this.density.texture;
    }
    this.trailElapsedS += step.dtS;
    const interval = this.opts.trailIntervalS;
    if (this.needsReset || this.trailElapsedS >= interval) {
      this.pointSpacingS = Math.max(interval, step.dtS);
      this.trailElapsedS = this.needsReset || this.trailElapsedS >= 2 * interval ? 0 : this.trailElapsedS - interval;
      this.headSlot = (this.headSlot + 1) % textures.trailLength;
      draws.push(this.passes.queueTrail(textures, this.headSlot));
    }
    draws.push(this.passes.queueStep(textures));
    this.needsReset = false;
  }

  private fillStepParameters(fs: FrameState, step: FrameStep): void {
    const p = this.passes.params;
    const wind = this.wind;
    const u = wind.u!;
    const opts = this.opts;
    this.stepCounter = (this.stepCounter % STEP_WRAP) + 1;
    p.step = this.stepCounter;
    p.dtS = step.dtS;
    p.weightPerS = step.followsClock ? wind.weightPerS : 0;
    p.weight0 = u.weight;
    p.seed = opts.seed;
    p.reset = this.needsReset ? 1 : 0;
    p.lifetimeRangeS.x = opts.lifetimeRangeS[0];
    p.lifetimeRangeS.y = opts.lifetimeRangeS[1];
    p.dropChance = 1 - Math.exp((-opts.dropRatePerHour * step.dtS) / 3600);
    DensityPass.sharesInto(opts.particleCount, p.densityShares);
    p.densityRatePerS = opts.densityRelaxationS > 0 ? 1 / opts.densityRelaxationS : 0;
    boundsInto(u.bounds, p.boundsDeg);
    spawnRectangleInto(fs, u.bounds, p.spawnRectDeg);
    p.periodic = u.bounds.east - u.bounds.west >= 359.999 ? 1 : 0;
    const heights = this.field.grid.heights;
    p.heightsM = heights as number[];
    for (let i = 0; i < opts.levels.length; i++) p.spawnHeightsM[i] = heights[opts.levels[i]];
    p.spawnHeightCount = opts.levels.length;
    p.u0 = u.atlas0;
    p.u1 = u.atlas1;
    p.uPages0 = u.pageTable0;
    p.uPages1 = u.pageTable1;
    p.v0 = wind.v!.atlas0;
    p.v1 = wind.v!.atlas1;
    p.vPages0 = wind.v!.pageTable0;
    p.vPages1 = wind.v!.pageTable1;
    p.w0 = wind.w?.atlas0;
    p.w1 = wind.w?.atlas1;
    p.wPages0 = wind.w?.pageTable0;
    p.wPages1 = wind.w?.pageTable1;
    p.levelSize.x = u.size[0];
    p.levelSize.y = u.size[1];
    stormMotionUniformsInto(u.motion, p.stormMotion);
  }

  /**
   * The one place that queues the particles' draw: into the fusion group's shared framebuffer, after the ribbon's
   * placement pass where that must run (in the frame's draws, after the step's).
   */
  private queueDraw(fs: FrameState, textures: ParticleTextures): void {
    const d = this.draw.params;
    d.widthPx = this.opts.widthPx;
    d.headLengthPx = this.opts.headLengthPx;
    d.opacity = this.opts.opacity;
    drawnHeightMap(
      this.opts.heightExaggeration,
      fs.verticalExaggeration,
      fs.verticalExaggerationRelativeHeight,
      d.heightMap,
    );
    d.headSlot = this.headSlot;
    const { opts } = this;
    const bounds = this.wind.u!.bounds;
    this.pointStride = this.strideFor(fs, bounds, textures.trailLength);
    const placement = this.draw.prepare(
      fs,
      textures,
      opts.particleCount,
      opts.trailStyle,
      opts.smoothTrails,
      this.pointStride,
      bounds,
    );
    if (placement !== undefined) this.frameCommand.draws.push(placement);
    this.fusion!.submitParticles(fs, this.draw.command, this.draw.boundingVolume);
  }

  /**
   * The ribbon's stride for this view (lib/particles/trailDetail.ts): the drawn length of one stored segment at the
   * fastest wind, with the pixel size at the highest drawn height (the nearest particles to a camera above them)
   * and, on the map, its largest stretch over the domain.
   */
  private strideFor(fs: FrameState, bounds: VolumeBounds, trailLength: number): number {
    const map = this.draw.params.heightMap;
    const metresPerPixel = metresPerPixelOf(fs, bounds.maximumHeightM * map.x + map.y);
    if (metresPerPixel === undefined) return 1;
    const withW = this.opts.verticalMotion && this.names.w !== undefined;
    const speed = fastestDrawnSpeedMps(this.fastestWinds, withW ? map.x : undefined);
    const stretch = mapStretch(fs.mode !== SceneMode.SCENE3D, Math.max(Math.abs(bounds.south), Math.abs(bounds.north)));
    const segmentPx = (speed * this.pointSpacingS * stretch) / metresPerPixel;
    return trailPointStride(this.pointStride, segmentPx, this.opts.trailDetailPx, trailLength);
  }

  /**
   * Puts the first `positions.length / 3` particles at explicit (longitude °, latitude °, data height m) places,
   * alive, half-way through a lifetime of `lifetimeS`, and parks the rest unplaced. For deterministic figures and
   * probe tests: with `speedFactor: 0` they stay there. Call after the first frame that drew the particles.
   * @throws DeveloperError before that frame, or for more positions than `count`.
   */
  placeParticles(positions: ArrayLike<number>, lifetimeS = 86400): void {
    this.checkNotDestroyed("placeParticles");
    const textures = this.textures;
    if (textures === undefined) {
      throw new DeveloperError("WindParticlePrimitive.placeParticles: call it after the first frame drew particles.");
    }
    const placed = positions.length / 3;
    if (!Number.isInteger(placed) || placed > this.opts.particleCount) {
      throw new DeveloperError(
        `WindParticlePrimitive.placeParticles: positions must hold (lon, lat, height) triples, at most particleCount = ${this.opts.particleCount}; got ${positions.length} numbers.`,
      );
    }
    const texels = textures.width * textures.height;
    const position = new Float32Array(texels * 4);
    const velocity = new Float32Array(texels * 4);
    const state = new Float32Array(texels * 4);
    for (let i = 0; i < placed; i++) {
      position.set([positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], 1], 4 * i);
      // Heading east at 1 m/s: the head points somewhere and the ramp colours it by its speed.
      velocity.set([1, 0, 0, 1], 4 * i);
      // Birth −2 matches no stored trail point (those hold births ≥ 1, or −1), so a placed particle has no trail.
      state.set([lifetimeS / 2, lifetimeS, -2, 1], 4 * i);
    }
    textures.upload(position, velocity, state);
  }

  /**
   * Reads the particles' current state back from the GPU (for tests and debugging).
   * @returns undefined before the first frame that had the field's textures.
   * Performance: stalls the GPU and allocates 3 × 16 bytes per particle.
   */
  readParticles(): ParticleSnapshot | undefined {
    this.checkNotDestroyed("readParticles");
    const textures = this.textures;
    if (textures === undefined || this.context === undefined || this.stepCounter === 0) return undefined;
    const texels = textures.width * textures.height * 4;
    const read = (texture: typeof textures.stateRead.position) =>
      readFloatTexture(this.context!, texture, new Float32Array(texels)).subarray(0, this.opts.particleCount * 4);
    return {
      count: this.opts.particleCount,
      position: read(textures.stateRead.position),
      velocity: read(textures.stateRead.velocity),
      state: read(textures.stateRead.state),
      step: this.stepCounter,
    };
  }

  private freeTextures(): void {
    this.passes.forgetTextures();
    this.density.forgetTextures();
    this.draw.forgetTextures();
    this.textures?.destroy();
    this.textures = undefined;
    this.needsReset = true;
  }

  private releaseGpu(): void {
    this.freeTextures();
    this.passes.destroy();
    this.draw.destroy();
    this.density.destroy();
    this.fusion?.release();
    this.fusion = undefined;
    this.rampDirty = true;
  }

  /** True after {@link destroy}. */
  isDestroyed(): boolean {
    return this.destroyed;
  }

  /** Frees every texture, framebuffer, shader program, vertex array and render state. Returns undefined. */
  destroy(): undefined {
    if (this.destroyed) return undefined;
    this.releaseGpu();
    this.frameCommand.draws.length = 0;
    this.destroyed = true;
    return undefined;
  }

  private checkNotDestroyed(who: string): void {
    if (this.destroyed) throw new DeveloperError(`${WHO}.${who}: this primitive was destroyed.`);
  }
}
