/**
 * The volume's GPU side: the transfer-function texture, the programs, the
 * offscreen target of the edge pass and the two draw commands. It owns every
 * GPU resource the primitive creates (the field owns the level textures) and
 * frees each one when it is replaced or destroyed.
 *
 * Pass order in a frame: ray march (into the offscreen target when edges are on,
 * else straight into the scene) → edges (offscreen image over the scene).
 * Both are full-screen quads, no depth test or write, premultiplied-alpha
 * blending. Fused (the default), the fusion step (lib/fusion/) runs them after
 * the opaque primitives in every frustum, and the last of them blends the volume
 * over the particles; unfused, they sit in Pass.VOXELS, executeInClosestFrustum,
 * after the globe so its depth texture is valid, as Cesium's voxels do.
 */
import { BlendingState, BoundingSphere, PrimitiveType, type OrientedBoundingBox } from "cesium";
import {
  clampedSampler,
  createTargetTexture,
  DrawCommand,
  Framebuffer,
  Pass,
  PixelDatatype,
  PixelFormat,
  releaseRenderState,
  renderStateFromCache,
  Texture,
} from "../cesium/renderer";
import type { Context, FrameState, RenderState as RenderStateType } from "../cesium/types";
import { TRANSFER_FUNCTION_SIZE } from "./volumeTypes";
import { edgesPrograms, raymarchPrograms, type EdgesShaderKey, type RaymarchShaderKey } from "./volumeShaders";
import type { FusedVolume, ParticleVolumeFusion } from "../fusion/ParticleVolumeFusion";
import type { VolumeUniforms } from "./volumeUniforms";

/** The resources alive now, for leak tests. */
export interface VolumeResourceCounts {
  textures: number;
  framebuffers: number;
  programs: number;
  /** References this renderer holds in Cesium's render-state cache. */
  renderStates: number;
}

/** The two render states' descriptions: the ray march and edges blend over the scene, or overwrite the target. */
const BLEND_STATE = Object.freeze({
  depthTest: { enabled: false },
  depthMask: false,
  blending: BlendingState.PRE_MULTIPLIED_ALPHA_BLEND,
});
// Into the offscreen target every pixel is overwritten, so it needs no clear.
const OVERWRITE_STATE = Object.freeze({ depthTest: { enabled: false }, depthMask: false });

/** The volume's GPU resources and commands (see the file comment for the pass order). */
export class VolumeRenderer {
  private table: ReturnType<typeof createTableTexture> | undefined;
  private opaqueAhead: ReturnType<typeof createTableTexture> | undefined;
  private readonly raymarchPrograms = raymarchPrograms();
  private readonly edgesPrograms = edgesPrograms();
  private readonly edgesKey: EdgesShaderKey = { logDepth: false, fused: false };
  /** This volume's part in a fused frame: its commands in order, and whether it composites the particles. */
  private readonly fused: FusedVolume & { commands: ReturnType<typeof createCommand>[] };
  private target: ReturnType<typeof createTarget> | undefined;
  private readonly raymarchCommand: ReturnType<typeof createCommand>;
  private readonly edgesCommand: ReturnType<typeof createCommand>;
  // Render states come from Cesium's cache, which checks them against the context's limits: made on the first frame.
  private blendState: RenderStateType | undefined;
  private overwriteState: RenderStateType | undefined;

  constructor(
    owner: unknown,
    private readonly uniforms: VolumeUniforms,
    boundingVolume: BoundingSphere,
  ) {
    this.raymarchCommand = createCommand(owner, uniforms.raymarchMap, boundingVolume);
    this.edgesCommand = createCommand(owner, uniforms.edgesMap, boundingVolume);
    this.fused = { commands: [], particleWeight: 1 };
    uniforms.fused = this.fused;
  }

  /**
   * Uploads a new transfer-function table (RGBA half floats) and its opaque-ahead index (half floats of texel
   * indices, exact up to 2048). Creates the textures on first use.
   */
  setTable(context: Context, table: Uint16Array, opaqueAhead: Uint16Array): void {
    if (this.table === undefined) this.table = createTableTexture(context, table, PixelFormat.RGBA);
    else this.table.copyFrom({ source: { width: TRANSFER_FUNCTION_SIZE, height: 1, arrayBufferView: table } });
    if (this.opaqueAhead === undefined) this.opaqueAhead = createTableTexture(context, opaqueAhead, PixelFormat.RED);
    else
      this.opaqueAhead.copyFrom({ source: { width: TRANSFER_FUNCTION_SIZE, height: 1, arrayBufferView: opaqueAhead } });
    this.uniforms.table = this.table;
    this.uniforms.opaqueAhead = this.opaqueAhead;
  }

  /**
   * Pushes this frame's commands, or hands them to `fusion` (then `key.fusion` is not "off"); rebuilds a program
   * only when its key changed.
   */
  queue(
    frameState: FrameState,
    key: RaymarchShaderKey,
    edges: boolean,
    fusion: ParticleVolumeFusion | undefined,
    bounds: BoundingSphere | OrientedBoundingBox,
  ): void {
    const context = frameState.context;
    this.blendState ??= renderStateFromCache(BLEND_STATE);
    this.overwriteState ??= renderStateFromCache(OVERWRITE_STATE);
    this.raymarchCommand.shaderProgram = this.raymarchPrograms.get(context, key);
    this.raymarchCommand.vertexArray = context.getViewportQuadVertexArray();
    // The mode's bounds: the globe's sphere, or the map's box in 2D and Columbus view.
    this.raymarchCommand.boundingVolume = bounds;
    this.edgesCommand.boundingVolume = bounds;
    const commands = this.fused.commands;
    commands.length = 0;
    if (!edges) {
      this.freeEdges();
      this.raymarchCommand.framebuffer = undefined;
      this.raymarchCommand.renderState = this.blendState;
      commands.push(this.raymarchCommand);
    } else {
      this.prepareEdges(context, key.logDepth, fusion !== undefined);
      commands.push(this.raymarchCommand, this.edgesCommand);
    }
    if (fusion !== undefined) {
      fusion.submitVolume(frameState, this.fused, bounds);
      this.uniforms.fusion = fusion;
      return;
    }
    // Same pass and bounding volume: Cesium's stable back-to-front sort keeps this order.
    for (const command of commands) frameState.commandList.push(command);
  }

  private prepareEdges(context: Context, logDepth: boolean, fused: boolean): void {
    const target = this.ensureTarget(context, fused ? 2 : 1);
    this.edgesKey.logDepth = logDepth;
    this.edgesKey.fused = fused;
    this.raymarchCommand.framebuffer = target;
    this.raymarchCommand.renderState = this.overwriteState;
    this.uniforms.image = target.getColorTexture(0);
    this.uniforms.volumeOpacity = fused ? target.getColorTexture(1) : undefined;
    this.edgesCommand.shaderProgram = this.edgesPrograms.get(context, this.edgesKey);
    this.edgesCommand.vertexArray = this.raymarchCommand.vertexArray;
    this.edgesCommand.renderState = this.blendState;
  }

  /** Counts what is alive (the transfer-function texture, the target's texture and framebuffer, programs). */
  counts(): VolumeResourceCounts {
    return {
      textures: (this.table ? 1 : 0) + (this.opaqueAhead ? 1 : 0) + (this.target?.numberOfColorAttachments ?? 0),
      framebuffers: this.target ? 1 : 0,
      programs: (this.raymarchPrograms.built ? 1 : 0) + (this.edgesPrograms.built ? 1 : 0),
      renderStates: (this.blendState ? 1 : 0) + (this.overwriteState ? 1 : 0),
    };
  }

  /** Frees every GPU resource and drops its references in Cesium's render-state cache. */
  destroy(): void {
    this.freeEdges();
    this.raymarchPrograms.destroy();
    this.table = this.table?.destroy();
    this.uniforms.table = undefined;
    this.opaqueAhead = this.opaqueAhead?.destroy();
    this.uniforms.opaqueAhead = undefined;
    if (this.blendState !== undefined) releaseRenderState(this.blendState);
    if (this.overwriteState !== undefined) releaseRenderState(this.overwriteState);
    this.blendState = undefined;
    this.overwriteState = undefined;
    this.raymarchCommand.renderState = undefined;
    this.edgesCommand.renderState = undefined;
  }

  /** The edge pass's target: the image, and when fused the volume's own opacity as attachment 1. */
  private ensureTarget(context: Context, attachments: number) {
    const width = context.drawingBufferWidth;
    const height = context.drawingBufferHeight;
    const current = this.target;
    if (current !== undefined) {
      const texture = current.getColorTexture(0);
      const same = texture.width === width && texture.height === height;
      if (same && current.numberOfColorAttachments === attachments) return current;
      current.destroy();
    }
    this.target = createTarget(context, width, height, attachments);
    return this.target;
  }

  /** Frees the edge pass's target and program at once (when edges are turned off); the next frame recreates them. */
  releaseEdges(): void {
    this.freeEdges();
  }

  private freeEdges(): void {
    this.target = this.target?.destroy();
    this.edgesPrograms.destroy();
    this.uniforms.image = undefined;
    this.uniforms.volumeOpacity = undefined;
  }
}

function createCommand(owner: unknown, uniformMap: Record<string, () => unknown>, boundingVolume: BoundingSphere) {
  return new DrawCommand({
    owner,
    primitiveType: PrimitiveType.TRIANGLES,
    pass: Pass.VOXELS,
    uniformMap,
    boundingVolume,
    // Culled against the frustum and the globe's horizon by its bounding sphere, drawn once, in the nearest frustum.
    cull: true,
    occlude: true,
    executeInClosestFrustum: true,
  });
}

// Half floats: filterable in every WebGL2 context (no extension); the table holds opacities far below 1/255.
function createTableTexture(context: Context, bytes: Uint16Array, pixelFormat: number) {
  return new Texture({
    context,
    width: TRANSFER_FUNCTION_SIZE,
    height: 1,
    pixelFormat,
    pixelDatatype: PixelDatatype.HALF_FLOAT,
    flipY: false,
    sampler: clampedSampler(true),
    source: { width: TRANSFER_FUNCTION_SIZE, height: 1, arrayBufferView: bytes },
  });
}

function createTarget(context: Context, width: number, height: number, attachments: number) {
  const colorTextures = Array.from({ length: attachments }, () => createTargetTexture(context, width, height));
  return new Framebuffer({ context, colorTextures, destroyAttachments: true });
}
