import { BoundingRectangle, Cartesian2, Cartesian4 } from "cesium";
import { DrawCommand, releaseRenderState, renderStateFromCache, ShaderProgram, ShaderSource } from "../cesium/renderer";
import type {
  Context,
  DrawCommand as DrawCommandType,
  RenderState as RenderStateType,
  Texture,
  Texture3D,
} from "../cesium/types";
import densityCellChunk from "../../glsl/particles/densityCell.chunk.glsl";
import eulerChunk from "../../glsl/particles/euler.chunk.glsl";
import randomChunk from "../../glsl/particles/random.chunk.glsl";
import rk2Chunk from "../../glsl/particles/rk2.chunk.glsl";
import rk4Chunk from "../../glsl/particles/rk4.chunk.glsl";
import trailFrag from "../../glsl/particles/trail.frag.glsl";
import updateFrag from "../../glsl/particles/update.frag.glsl";
import windChunk from "../../glsl/particles/wind.chunk.glsl";
import bricksChunk from "../../glsl/common/bricks.chunk.glsl";
import stormMotionChunk from "../../glsl/common/stormMotion.chunk.glsl";
import { BRICK_COLUMNS } from "../field/brickLayout";
import { type StormMotionUniforms } from "../shaders/stormMotionUniforms";
import { floatDefine } from "../shaders/floatDefine";
import { FULLSCREEN_ATTRIBUTES, FULLSCREEN_VERTEX_SHADER } from "../shaders/fullscreen";
import { ProgramCache } from "../shaders/shaderKey";
import { EARTH_RADIUS_M, MINIMUM_COS_LATITUDE } from "./integrators";
import type { ParticleIntegrator } from "./particleOptions";
import { PARTICLE_LIMITS } from "./particleOptions";
import type { ParticleTextures, StateSet } from "./ParticleTextures";
import { lifeFadeDefine } from "./colorRamp";
import { DENSITY_CELLS } from "./DensityPass";

const INTEGRATOR_CHUNKS: Record<ParticleIntegrator, string> = { euler: eulerChunk, rk2: rk2Chunk, rk4: rk4Chunk };

/** Places tried per respawn before a particle waits (unplaced) for the next step. */
const SPAWN_ATTEMPTS = 4;

/** What changes the update shader's text; a change rebuilds it. */
export interface UpdateShaderKey {
  readonly heightCount: number;
  readonly integrator: ParticleIntegrator;
  readonly verticalMotion: boolean;
  /** Shed particles where they crowd (`densityRelaxationS` > 0): the update pass reads the density pass's counts. */
  readonly evenDensity: boolean;
  /** The pair blends along the storm's track: each step read at a shifted point (STORM_MOTION). */
  readonly stormMotion: boolean;
}

/** The update pass's program for `key`: the chunks in dependency order, the pass last. */
function createUpdateProgram(context: Context, key: UpdateShaderKey) {
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: FULLSCREEN_VERTEX_SHADER,
    fragmentShaderSource: new ShaderSource({
      defines: [
        `HEIGHT_COUNT ${key.heightCount}`,
        `BRICK_COLUMNS ${BRICK_COLUMNS}`,
        `MAXIMUM_SPAWN_LEVELS ${PARTICLE_LIMITS.maximumLevels}`,
        `SPAWN_ATTEMPTS ${SPAWN_ATTEMPTS}`,
        // The CPU twin's constants (integrators.ts), so the GPU and the twin convert wind alike.
        floatDefine("EARTH_RADIUS_M", EARTH_RADIUS_M),
        floatDefine("MINIMUM_COS_LATITUDE", MINIMUM_COS_LATITUDE),
        ...(key.verticalMotion ? ["VERTICAL_MOTION"] : []),
        `DENSITY_CELLS ${DENSITY_CELLS}`,
        lifeFadeDefine(),
        ...(key.evenDensity ? ["EVEN_DENSITY"] : []),
        ...(key.stormMotion ? ["STORM_MOTION"] : []),
      ],
      sources: [
        randomChunk,
        ...(key.stormMotion ? [stormMotionChunk] : []),
        bricksChunk,
        windChunk,
        INTEGRATOR_CHUNKS[key.integrator],
        densityCellChunk,
        updateFrag,
      ],
    }),
    attributeLocations: FULLSCREEN_ATTRIBUTES,
  });
}

/** The trail pass's program (nothing in it varies). */
function createTrailProgram(context: Context) {
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: FULLSCREEN_VERTEX_SHADER,
    fragmentShaderSource: trailFrag,
    attributeLocations: FULLSCREEN_ATTRIBUTES,
  });
}

const TRAIL_SHADER_KEY = Object.freeze({});

/** The update pass's uniform values, set by the primitive before each step. */
export class StepParameters {
  dtS = 0;
  weight0 = 0;
  weightPerS = 0;
  step = 1;
  seed = 1;
  reset = 1;
  dropChance = 0;
  readonly lifetimeRangeS = new Cartesian2(1, 1);
  readonly spawnRectDeg = new Cartesian4();
  readonly boundsDeg = new Cartesian4();
  periodic = 0;
  readonly spawnHeightsM: number[] = new Array<number>(PARTICLE_LIMITS.maximumLevels).fill(0);
  spawnHeightCount = 1;
  heightsM: number[] = [0];
  /** Each wind component's brick atlas and page table per step (glsl/common/bricks.chunk.glsl). */
  u0: Texture3D | undefined;
  u1: Texture3D | undefined;
  v0: Texture3D | undefined;
  v1: Texture3D | undefined;
  w0: Texture3D | undefined;
  w1: Texture3D | undefined;
  uPages0: Texture | undefined;
  uPages1: Texture | undefined;
  vPages0: Texture | undefined;
  vPages1: Texture | undefined;
  wPages0: Texture | undefined;
  wPages1: Texture | undefined;
  /** The level's columns and rows, the space the page tables map from. */
  readonly levelSize = new Cartesian2(1, 1);
  /** The density pass's counts per cell, and the count above which a cell sheds particles (EVEN_DENSITY). */
  density: Texture | undefined;
  /** (An even share of the counted particles per cell, the count above which a cell is crowded.) */
  readonly densityShares = new Cartesian2(1, 1);
  /** 1 / densityRelaxationS: the shedding rate, per simulated second, where the density is far above the mean. */
  densityRatePerS = 0;
  /** The storm's move between the pair's steps, degrees (glsl/common/stormMotion.chunk.glsl). */
  readonly stormMotion: StormMotionUniforms = {
    motion: new Cartesian4(),
    metric: new Cartesian4(),
    radiiKm: new Cartesian2(),
  };
}

/**
 * The two simulation passes as DrawCommands with their own framebuffers: the update pass (three render targets,
 * Fig. 11) and the trail pass (one block of the trail ring buffer). The update pass owns the swap of the
 * ping-pong pair ({@link queueStep}). Programs are rebuilt only when {@link UpdateShaderKey} changes; render
 * states only when the texture size or trail length does.
 */
export class SimulationPasses {
  readonly params = new StepParameters();
  readonly updateCommand: DrawCommandType;
  readonly trailCommand: DrawCommandType;
  private readonly updatePrograms = new ProgramCache(createUpdateProgram);
  private readonly trailPrograms = new ProgramCache(createTrailProgram);
  private updateRenderState: RenderStateType | undefined;
  private trailRenderStates: RenderStateType[] = [];
  private readonly builtSize = { width: 0, height: 0, trailLength: 0 };
  /** The set the queued update pass reads, fixed when it is queued (the pair is swapped before it runs). */
  private stateRead: StateSet | undefined;
  /** The set the queued trail pass copies: the state before the step queued after it. */
  private trailSource: StateSet | undefined;
  private trailSlotOffset = 0;
  private textureWidth = 1;

  constructor(owner: unknown) {
    const p = this.params;
    const tex = (get: () => Texture | Texture3D | undefined) => get as () => unknown;
    this.updateCommand = new DrawCommand({
      owner,
      uniformMap: {
        u_positionRead: tex(() => this.stateRead?.position),
        u_velocityRead: tex(() => this.stateRead?.velocity),
        u_stateRead: tex(() => this.stateRead?.state),
        u_u0: tex(() => p.u0),
        u_u1: tex(() => p.u1),
        u_v0: tex(() => p.v0),
        u_v1: tex(() => p.v1),
        u_w0: tex(() => p.w0),
        u_w1: tex(() => p.w1),
        u_uPages0: tex(() => p.uPages0),
        u_uPages1: tex(() => p.uPages1),
        u_vPages0: tex(() => p.vPages0),
        u_vPages1: tex(() => p.vPages1),
        u_wPages0: tex(() => p.wPages0),
        u_wPages1: tex(() => p.wPages1),
        u_levelSize: () => p.levelSize,
        u_dtS: () => p.dtS,
        u_weight0: () => p.weight0,
        u_weightPerS: () => p.weightPerS,
        u_step: () => p.step,
        u_seed: () => p.seed,
        u_reset: () => p.reset,
        u_lifetimeRangeS: () => p.lifetimeRangeS,
        u_dropChance: () => p.dropChance,
        u_spawnRectDeg: () => p.spawnRectDeg,
        u_spawnHeightsM: () => p.spawnHeightsM,
        u_spawnHeightCount: () => p.spawnHeightCount,
        u_boundsDeg: () => p.boundsDeg,
        u_periodic: () => p.periodic,
        u_heightsM: () => p.heightsM,
        u_textureWidth: () => this.textureWidth,
        u_density: tex(() => p.density),
        u_densityShares: () => p.densityShares,
        u_densityRatePerS: () => p.densityRatePerS,
        u_stormMotion: () => p.stormMotion.motion,
        u_stormMotionMetric: () => p.stormMotion.metric,
        u_stormMotionRadiiKm: () => p.stormMotion.radiiKm,
      },
    });
    this.trailCommand = new DrawCommand({
      owner,
      uniformMap: {
        u_position: tex(() => this.trailSource?.position),
        u_state: tex(() => this.trailSource?.state),
        u_slotOffset: () => this.trailSlotOffset,
      },
    });
  }

  /**
   * Builds what is missing or stale for `textures` and `key`. Performance: compiles the update shader only when
   * the key changed; makes trailLength + 1 render states only when the sizes changed.
   */
  ensure(context: Context, textures: ParticleTextures, key: UpdateShaderKey): void {
    this.updateCommand.shaderProgram = this.updatePrograms.get(context, key);
    this.trailCommand.shaderProgram = this.trailPrograms.get(context, TRAIL_SHADER_KEY);
    this.ensureRenderStates(textures);
    const quad = context.getViewportQuadVertexArray();
    this.updateCommand.vertexArray = quad;
    this.trailCommand.vertexArray = quad;
  }

  private ensureRenderStates(textures: ParticleTextures): void {
    const { width, height, trailLength } = textures;
    const built = this.builtSize;
    if (built.width === width && built.height === height && built.trailLength === trailLength) return;
    this.releaseRenderStates();
    built.width = width;
    built.height = height;
    built.trailLength = trailLength;
    this.textureWidth = width;
    this.updateRenderState = renderStateFromCache({ viewport: new BoundingRectangle(0, 0, width, height) });
    for (let slot = 0; slot < trailLength; slot++) {
      this.trailRenderStates.push(
        renderStateFromCache({ viewport: new BoundingRectangle(0, slot * height, width, height) }),
      );
    }
    this.updateCommand.renderState = this.updateRenderState;
  }

  /**
   * Points the update pass from the current state (`textures.stateRead`) to the other set, and swaps the pair: the one
   * place it is swapped. From this call on `textures.stateRead` is the set this step writes, which the trail pass, the
   * draw and read-back see (the commands run later in the frame, in the order they are queued).
   */
  queueStep(textures: ParticleTextures): DrawCommandType {
    this.stateRead = textures.stateRead;
    this.updateCommand.framebuffer = textures.stateWrite.framebuffer;
    textures.swap();
    return this.updateCommand;
  }

  /**
   * Points the trail pass at `slot`, copying the current state (`textures.stateRead`): queued before the step, it
   * stores where the particles are before they move, so a stored point is always one the particle has left.
   */
  queueTrail(textures: ParticleTextures, slot: number): DrawCommandType {
    this.trailSource = textures.stateRead;
    this.trailSlotOffset = slot * textures.height;
    this.trailCommand.renderState = this.trailRenderStates[slot];
    this.trailCommand.framebuffer = textures.trailFramebuffer;
    return this.trailCommand;
  }

  /** Drops references to textures that are about to be destroyed (a count or trail change). */
  forgetTextures(): void {
    this.stateRead = undefined;
    this.trailSource = undefined;
    this.updateCommand.framebuffer = undefined;
    this.trailCommand.framebuffer = undefined;
  }

  private releaseRenderStates(): void {
    if (this.updateRenderState !== undefined) releaseRenderState(this.updateRenderState);
    for (const state of this.trailRenderStates) releaseRenderState(state);
    this.updateRenderState = undefined;
    this.trailRenderStates = [];
    this.builtSize.width = 0;
  }

  /** Frees the programs and render states. */
  destroy(): void {
    this.updatePrograms.destroy();
    this.trailPrograms.destroy();
    this.releaseRenderStates();
    this.forgetTextures();
  }
}
