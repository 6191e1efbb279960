/**
 * The object both primitives fuse through (paper section 3.3): it owns the
 * shared depth framebuffer and, once per frame, one step in the pass after the
 * opaque primitives that runs, in every frustum the layers reach:
 *
 *   1. the scene's depth (globe, 3D Tiles, models, entities) is copied into
 *      the shared framebuffer, whose colours are cleared, and, for the
 *      volumes, beside it;
 *   2. every particle layer draws colour and depth into the shared framebuffer,
 *      depth-tested against the copy, so opaque things hide particles behind them;
 *   3. each fused volume marches its rays up to the scene's depth and composites
 *      the nearest particle in where the ray reaches it (Eq. 12; in front of the
 *      volume, inside it or behind it), or, with no fused volume this frame, the
 *      particle colour is blended over the scene as it is.
 *
 * Primitives in one scene share one by default ({@link ParticleVolumeFusion.forContext});
 * apps with several groups pass their own. GPU resources are freed when the last
 * primitive using it is destroyed and remade if another one starts.
 */
import { BlendingState, BoundingSphere, Color, OrientedBoundingBox } from "cesium";
import { unionOfAxisAlignedBoxes } from "../geometry/sceneModeBounds";
import { createFusionStep, executeDraw } from "../cesium/commands";
import { copySceneDepth } from "../cesium/gl";
import {
  ClearCommand,
  DrawCommand,
  Pass,
  releaseRenderState,
  renderStateFromCache,
  ShaderProgram,
  ShaderSource,
} from "../cesium/renderer";
import type {
  Context,
  DrawCommand as DrawCommandType,
  FrameState,
  PassState,
  RenderState as RenderStateType,
  Texture,
} from "../cesium/types";
import presentFragment from "../../glsl/fusion/present.frag.glsl";
import { FULLSCREEN_ATTRIBUTES, FULLSCREEN_VERTEX_SHADER } from "../shaders/fullscreen";
import { ProgramCache } from "../shaders/shaderKey";
import { FusionFramebuffer } from "./FusionFramebuffer";

/** A volume's part in a fused frame. */
export interface FusedVolume {
  /** Its draws, in order; the last one blends into the scene, earlier ones may draw into their own targets. */
  readonly commands: readonly DrawCommandType[];
  /** Set before the commands run: 1 for the first volume of the frame (it composites the particles), else 0. */
  particleWeight: number;
}

/** What is alive, for leak tests. */
export interface FusionResourceCounts {
  textures: number;
  framebuffers: number;
  programs: number;
}

const defaults = new WeakMap<object, ParticleVolumeFusion>();
const scratchSphere = new BoundingSphere();

/** The present pass's program (nothing in it varies). */
function createPresentProgram(context: Context) {
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: new ShaderSource({ sources: [FULLSCREEN_VERTEX_SHADER] }),
    fragmentShaderSource: new ShaderSource({ sources: [presentFragment] }),
    attributeLocations: FULLSCREEN_ATTRIBUTES,
  });
}

const PRESENT_SHADER_KEY = Object.freeze({});

/** The shared depth framebuffer and the per-frame fusion step (see the file comment). */
export class ParticleVolumeFusion {
  /** The group primitives in one Cesium context join when none is given. */
  static forContext(context: Context): ParticleVolumeFusion {
    let fusion = defaults.get(context);
    if (fusion === undefined) {
      fusion = new ParticleVolumeFusion();
      defaults.set(context, fusion);
    }
    return fusion;
  }

  private readonly target = new FusionFramebuffer();
  /** The step's bounds: every submitted layer's, a sphere on the globe or an axis-aligned box on the map. */
  private readonly boundingSphere = new BoundingSphere();
  private readonly boundingBox = new OrientedBoundingBox();
  private readonly step = createFusionStep(this, this.boundingSphere, (context, passState) =>
    this.run(context, passState),
  );
  private readonly particleDraws: DrawCommandType[] = [];
  private readonly volumes: FusedVolume[] = [];
  private frameNumber = -1;
  private users = 0;
  private clearCommand: InstanceType<typeof ClearCommand> | undefined;
  private presentCommand: DrawCommandType | undefined;
  private readonly presentPrograms = new ProgramCache(createPresentProgram);
  private presentState: RenderStateType | undefined;

  /** The particles' premultiplied colour of the frustum being drawn (undefined before the first fused frame). */
  get particleColorTexture(): Texture | undefined {
    return this.target.colorTexture;
  }

  /** The nearest particle's depth, packed in 24 bits of rgb (alpha 1 where a particle was drawn). */
  get particleDepthTexture(): Texture | undefined {
    return this.target.particleDepthTexture;
  }

  /** The scene's depth alone, in the frustum's own depth encoding (log depth when it is on). */
  get sceneDepthTexture(): Texture | undefined {
    return this.target.sceneDepthTexture;
  }

  /** A primitive starts using this group (balanced by {@link release}). */
  retain(): void {
    this.users++;
  }

  /** A primitive stops using this group; the last one frees the GPU resources. */
  release(): void {
    this.users = Math.max(0, this.users - 1);
    if (this.users === 0) this.freeGpu();
  }

  /**
   * Queues a particle layer's draw for this frame; it draws into the shared framebuffer. `bounds`: a sphere on the
   * globe, or an axis-aligned box on the 2D / Columbus view map.
   */
  submitParticles(frameState: FrameState, draw: DrawCommandType, bounds: BoundingSphere | OrientedBoundingBox): void {
    this.begin(frameState, bounds);
    this.particleDraws.push(draw);
  }

  /** Queues a volume's draws for this frame. */
  submitVolume(frameState: FrameState, volume: FusedVolume, bounds: BoundingSphere | OrientedBoundingBox): void {
    this.begin(frameState, bounds);
    this.volumes.push(volume);
  }

  /** The resources alive now. */
  counts(): FusionResourceCounts {
    const { textures, framebuffers } = this.target.resourceCount;
    return { textures, framebuffers, programs: this.presentPrograms.built ? 1 : 0 };
  }

  private begin(frameState: FrameState, bounds: BoundingSphere | OrientedBoundingBox): void {
    const list = frameState.commandList;
    if (frameState.frameNumber !== this.frameNumber || list.lastIndexOf(this.step as never) < 0) {
      this.frameNumber = frameState.frameNumber;
      this.particleDraws.length = 0;
      this.volumes.length = 0;
      this.step.boundingVolume =
        bounds instanceof OrientedBoundingBox
          ? OrientedBoundingBox.clone(bounds, this.boundingBox)
          : BoundingSphere.clone(bounds, this.boundingSphere);
      list.push(this.step as never);
      return;
    }
    if (bounds instanceof OrientedBoundingBox && this.step.boundingVolume === this.boundingBox) {
      unionOfAxisAlignedBoxes(this.boundingBox, bounds, this.boundingBox);
      return;
    }
    // A sphere and a box (layers of one scene drawn in different modes' coordinates cannot meet; kept safe).
    if (this.step.boundingVolume === this.boundingBox) {
      BoundingSphere.fromOrientedBoundingBox(this.boundingBox, this.boundingSphere);
      this.step.boundingVolume = this.boundingSphere;
    }
    const sphere =
      bounds instanceof OrientedBoundingBox ? BoundingSphere.fromOrientedBoundingBox(bounds, scratchSphere) : bounds;
    BoundingSphere.union(this.boundingSphere, sphere, this.boundingSphere);
  }

  private run(context: Context, passState: PassState): void {
    this.target.ensure(context);
    const framebuffer = this.target.framebuffer!;
    this.clearCommand ??= new ClearCommand({ color: new Color(0, 0, 0, 0) });
    this.clearCommand.framebuffer = framebuffer;
    this.clearCommand.execute(context, passState);
    copySceneDepth(context, passState, framebuffer);
    // The scene's depth alone is read by the volumes' rays only: a frame without one does not copy it.
    if (this.volumes.length > 0) copySceneDepth(context, passState, this.target.sceneDepthFramebuffer!);
    for (const draw of this.particleDraws) {
      draw.framebuffer = framebuffer;
      executeDraw(draw, context, passState);
    }
    if (this.volumes.length === 0) {
      if (this.particleDraws.length > 0) executeDraw(this.preparePresent(context), context, passState);
      return;
    }
    this.volumes.forEach((volume, index) => {
      volume.particleWeight = index === 0 ? 1 : 0;
      for (const command of volume.commands) executeDraw(command, context, passState);
    });
  }

  private preparePresent(context: Context): DrawCommandType {
    this.presentState ??= renderStateFromCache({
      depthTest: { enabled: false },
      depthMask: false,
      blending: BlendingState.PRE_MULTIPLIED_ALPHA_BLEND,
    });
    this.presentCommand ??= new DrawCommand({
      owner: this,
      pass: Pass.OPAQUE,
      uniformMap: { u_particleColor: () => this.target.colorTexture },
    });
    this.presentCommand.shaderProgram = this.presentPrograms.get(context, PRESENT_SHADER_KEY);
    this.presentCommand.renderState = this.presentState;
    this.presentCommand.vertexArray = context.getViewportQuadVertexArray();
    return this.presentCommand;
  }

  private freeGpu(): void {
    this.target.destroy();
    this.presentPrograms.destroy();
    if (this.presentState !== undefined) releaseRenderState(this.presentState);
    this.presentState = undefined;
    this.presentCommand = undefined;
    this.clearCommand = undefined;
    this.particleDraws.length = 0;
    this.volumes.length = 0;
    this.frameNumber = -1;
  }
}
