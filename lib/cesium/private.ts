/**
 * The one place that touches Cesium's private renderer API.
 *
 * DrawCommand, Texture3D, Framebuffer, ShaderProgram and the rest are exported
 * by `cesium` at run time but are marked `@private` and have no declarations in
 * Cesium.d.ts, so they may change between releases. Everything the library
 * needs from them is declared here, narrowly, and every other module imports
 * them from this file: a Cesium upgrade that changes one of them touches this
 * file only.
 *
 * Checked against CesiumJS 1.145 (@cesium/engine 26.3); runs from CesiumJS 1.138 ({@link MINIMUM_CESIUM_VERSION}).
 */
import * as Cesium from "cesium";

// ---------------------------------------------------------------------------
// Narrow structural types of the private classes.
// ---------------------------------------------------------------------------

/** Anything a primitive must release in `destroy()`. */
export interface Destroyable {
  isDestroyed(): boolean;
  destroy(): undefined;
}

/** `Context`: the WebGL context wrapper (`frameState.context`). */
export interface Context {
  readonly webgl2: boolean;
  readonly _gl: WebGL2RenderingContext | WebGLRenderingContext;
  /** OES_texture_float_linear: FLOAT textures can be filtered linearly. */
  readonly textureFloatLinear: boolean;
  /** EXT_color_buffer_float: FLOAT textures can be framebuffer attachments. */
  readonly colorBufferFloat: boolean;
  readonly floatBlend: boolean;
  readonly depthTexture: boolean;
  readonly drawingBufferWidth: number;
  readonly drawingBufferHeight: number;
  readonly uniformState: unknown;
  /** Draws a full-screen quad; Cesium caches its vertex array on the context. */
  getViewportQuadVertexArray(): VertexArray;
}

/** The subset of `FrameState` a primitive reads. */
export interface FrameState {
  readonly context: Context;
  readonly commandList: Array<DrawCommand | ComputeCommand | ClearCommand>;
  readonly passes: {
    readonly render: boolean;
    readonly pick: boolean;
    readonly pickVoxel?: boolean;
    readonly depth: boolean;
    readonly postProcess?: boolean;
    readonly offscreen?: boolean;
  };
  readonly time: Cesium.JulianDate;
  readonly frameNumber: number;
  readonly mode: Cesium.SceneMode;
  readonly camera: Cesium.Camera;
  readonly cullingVolume: Cesium.CullingVolume;
  readonly pixelRatio: number;
  readonly useLogDepth: boolean;
  readonly verticalExaggeration: number;
  readonly verticalExaggerationRelativeHeight: number;
  readonly afterRender: Array<() => void>;
}

export interface Texture extends Destroyable {
  readonly width: number;
  readonly height: number;
  readonly sizeInBytes: number;
  copyFrom(options: { source: unknown; xOffset?: number; yOffset?: number; skipColorSpaceConversion?: boolean }): void;
}

export interface Texture3D extends Destroyable {
  readonly width: number;
  readonly height: number;
  readonly depth: number;
  readonly sizeInBytes: number;
  copyFrom(options: {
    source: { width: number; height: number; depth: number; arrayBufferView: ArrayBufferView };
    xOffset?: number;
    yOffset?: number;
    zOffset?: number;
  }): void;
}

export interface Framebuffer extends Destroyable {
  getColorTexture(index: number): Texture;
  readonly depthTexture: Texture | undefined;
  readonly depthStencilTexture: Texture | undefined;
  readonly numberOfColorAttachments: number;
}

export type ShaderProgram = Destroyable;
export type VertexArray = Destroyable;
export type Buffer = Destroyable;
export type RenderState = object;
export type Sampler = object;

export interface ShaderSource {
  readonly sources: string[];
  readonly defines: string[];
}

export interface DrawCommand {
  owner: unknown;
  pass: number;
  vertexArray: VertexArray | undefined;
  shaderProgram: ShaderProgram | undefined;
  renderState: RenderState | undefined;
  framebuffer: Framebuffer | undefined;
  uniformMap: Record<string, () => unknown> | undefined;
  primitiveType: Cesium.PrimitiveType;
  count: number | undefined;
  instanceCount: number;
  boundingVolume: Cesium.BoundingSphere | undefined;
  modelMatrix: Cesium.Matrix4 | undefined;
  cull: boolean;
  occlude: boolean;
  executeInClosestFrustum: boolean;
  pickOnly: boolean;
}

export interface ComputeCommand {
  owner: unknown;
  fragmentShaderSource: ShaderSource | undefined;
  shaderProgram: ShaderProgram | undefined;
  uniformMap: Record<string, () => unknown> | undefined;
  outputTexture: Texture | undefined;
  persists: boolean;
  preExecute: ((command: ComputeCommand) => void) | undefined;
  postExecute: ((texture: Texture) => void) | undefined;
}

export interface ClearCommand {
  execute(context: Context, passState?: unknown): void;
  color: Cesium.Color | undefined;
  depth: number | undefined;
  framebuffer: Framebuffer | undefined;
  renderState: RenderState | undefined;
  owner: unknown;
}

// ---------------------------------------------------------------------------
// Constructor and namespace shapes.
// ---------------------------------------------------------------------------

interface PrivateCesium {
  DrawCommand: new (options?: Partial<DrawCommand>) => DrawCommand;
  ComputeCommand: new (options?: Partial<ComputeCommand>) => ComputeCommand;
  ClearCommand: new (options?: Partial<ClearCommand>) => ClearCommand;
  ShaderProgram: {
    fromCache(options: {
      context: Context;
      vertexShaderSource: string | ShaderSource;
      fragmentShaderSource: string | ShaderSource;
      attributeLocations?: Record<string, number>;
    }): ShaderProgram;
  };
  ShaderSource: new (options: { sources?: string[]; defines?: string[]; pickColorQualifier?: string }) => ShaderSource;
  Texture: new (options: {
    context: Context;
    width: number;
    height: number;
    pixelFormat?: number;
    pixelDatatype?: number;
    sampler?: Sampler;
    flipY?: boolean;
    source?: { width: number; height: number; arrayBufferView: ArrayBufferView };
  }) => Texture;
  /** The release (`cesium` exports it; `@cesium/engine` sets globalThis.CESIUM_VERSION instead). */
  readonly VERSION?: string;
  Texture3D: new (options: {
    context: Context;
    width: number;
    height: number;
    depth: number;
    pixelFormat?: number;
    pixelDatatype?: number;
    sampler?: Sampler;
    flipY?: boolean;
    source?: { width: number; height: number; depth: number; arrayBufferView: ArrayBufferView };
  }) => Texture3D;
  Framebuffer: new (options: {
    context: Context;
    colorTextures?: Texture[];
    depthTexture?: Texture;
    depthStencilTexture?: Texture;
    destroyAttachments?: boolean;
  }) => Framebuffer;
  RenderState: { fromCache(state?: object): RenderState };
  Sampler: new (options: {
    wrapS?: number;
    wrapT?: number;
    wrapR?: number;
    minificationFilter?: number;
    magnificationFilter?: number;
  }) => Sampler;
  VertexArray: {
    fromGeometry(options: {
      context: Context;
      geometry: Cesium.Geometry;
      attributeLocations: Record<string, number>;
      bufferUsage?: number;
      interleave?: boolean;
    }): VertexArray;
  };
  Buffer: {
    createVertexBuffer(options: {
      context: Context;
      typedArray?: ArrayBufferView;
      sizeInBytes?: number;
      usage: number;
    }): Buffer;
  };
  BufferUsage: { STATIC_DRAW: number; DYNAMIC_DRAW: number; STREAM_DRAW: number };
  Pass: {
    readonly ENVIRONMENT: number;
    readonly COMPUTE: number;
    readonly GLOBE: number;
    readonly TERRAIN_CLASSIFICATION: number;
    readonly CESIUM_3D_TILE: number;
    readonly VOXELS: number;
    readonly OPAQUE: number;
    readonly TRANSLUCENT: number;
    readonly GAUSSIAN_SPLATS: number;
    readonly OVERLAY: number;
  };
  ContextLimits: {
    readonly maximumTextureSize: number;
    readonly maximum3DTextureSize: number;
    readonly maximumTextureImageUnits: number;
  };
  TextureMinificationFilter: { NEAREST: number; LINEAR: number };
  TextureMagnificationFilter: { NEAREST: number; LINEAR: number };
  TextureWrap: { CLAMP_TO_EDGE: number; REPEAT: number };
  PixelFormat: { readonly RED: number; readonly RGBA: number; readonly DEPTH_STENCIL: number };
  PixelDatatype: {
    readonly HALF_FLOAT: number;
    readonly FLOAT: number;
    readonly UNSIGNED_BYTE: number;
    readonly UNSIGNED_INT_24_8: number;
  };
}

const privateCesium = Cesium as unknown as PrivateCesium;

export const DrawCommand = privateCesium.DrawCommand;
export const ComputeCommand = privateCesium.ComputeCommand;
export const ClearCommand = privateCesium.ClearCommand;
export const ShaderProgram = privateCesium.ShaderProgram;
export const ShaderSource = privateCesium.ShaderSource;
export const Texture = privateCesium.Texture;
export const Texture3D = privateCesium.Texture3D;

/**
 * The oldest CesiumJS the library runs on, measured by the consumer test (test/render/package/): 1.137 and older
 * lack ContextLimits.maximum3DTextureSize and Texture3D#copyFrom, which the field's textures need.
 */
export const MINIMUM_CESIUM_VERSION = "1.138";

/** Throws a RuntimeError naming `who` when the page's Cesium is older than {@link MINIMUM_CESIUM_VERSION}. */
export function assertSupportedCesium(who: string): void {
  const limits = privateCesium.ContextLimits as { readonly maximum3DTextureSize?: number };
  const version = privateCesium.VERSION ?? (globalThis as { CESIUM_VERSION?: string }).CESIUM_VERSION ?? "(unknown)";
  if (
    limits.maximum3DTextureSize === undefined ||
    typeof (Texture3D.prototype as Partial<Texture3D>).copyFrom !== "function"
  ) {
    throw new Cesium.RuntimeError(
      `${who}: cesium-typhoon needs CesiumJS ${MINIMUM_CESIUM_VERSION} or newer; this page has CesiumJS ${version}.`,
    );
  }
}
export const Framebuffer = privateCesium.Framebuffer;
export const RenderState = privateCesium.RenderState;
export const Sampler = privateCesium.Sampler;
export const VertexArray = privateCesium.VertexArray;
export const Buffer = privateCesium.Buffer;
export const BufferUsage = privateCesium.BufferUsage;
export const Pass = privateCesium.Pass;
export const ContextLimits = privateCesium.ContextLimits;
export const TextureMinificationFilter = privateCesium.TextureMinificationFilter;
export const TextureMagnificationFilter = privateCesium.TextureMagnificationFilter;
export const TextureWrap = privateCesium.TextureWrap;

/** An RGBA8 render target texture, sampled nearest (full-screen passes read it texel for texel). */
export function createTargetTexture(context: Context, width: number, height: number): Texture {
  return new privateCesium.Texture({
    context,
    width,
    height,
    pixelFormat: privateCesium.PixelFormat.RGBA,
    pixelDatatype: privateCesium.PixelDatatype.UNSIGNED_BYTE,
    sampler: clampedSampler(false),
    flipY: false,
  });
}

/** A sampler that clamps to the edge in every direction and filters `linear`ly or nearest. */
export function clampedSampler(linear: boolean): Sampler {
  const filter = linear
    ? privateCesium.TextureMinificationFilter.LINEAR
    : privateCesium.TextureMinificationFilter.NEAREST;
  return new privateCesium.Sampler({
    wrapS: privateCesium.TextureWrap.CLAMP_TO_EDGE,
    wrapT: privateCesium.TextureWrap.CLAMP_TO_EDGE,
    wrapR: privateCesium.TextureWrap.CLAMP_TO_EDGE,
    minificationFilter: filter,
    magnificationFilter: linear
      ? privateCesium.TextureMagnificationFilter.LINEAR
      : privateCesium.TextureMagnificationFilter.NEAREST,
  });
}
/** Single-channel texture format (R16F / R32F with the datatypes below) and RGBA (RGBA8 lookup tables and targets). */
export const PixelFormat = privateCesium.PixelFormat;
/** HALF_FLOAT (R16F, linearly filterable on WebGL2), FLOAT (R32F, linear only with OES_texture_float_linear), UNSIGNED_BYTE (RGBA8). */
export const PixelDatatype = privateCesium.PixelDatatype;

/** True once the WebGL context is lost (then every GL call is a no-op and shaders fail to link). */
export function isContextLost(context: Context): boolean {
  // Test doubles of the context carry no _gl.
  return context._gl?.isContextLost() ?? false;
}

/** The private `scene.context`; Cesium.d.ts does not declare it. */
export function contextOf(scene: Cesium.Scene): Context {
  return (scene as unknown as { context: Context }).context;
}

// ---------------------------------------------------------------------------
// Particles (lib/particles/): MRT passes run once per frame, vertex arrays
// without geometry, cached render states released, float textures read back.
// ---------------------------------------------------------------------------

/** One vertex attribute of {@link createVertexArray}. */
export interface VertexAttributeSpec {
  readonly index: number;
  readonly vertexBuffer: Buffer;
  readonly componentsPerAttribute: number;
  readonly componentDatatype: number;
}

/** `new VertexArray({ context, attributes })`: a vertex array over buffers the caller made (no geometry, no indices). */
export function createVertexArray(context: Context, attributes: readonly VertexAttributeSpec[]): VertexArray {
  const VertexArrayClass = (Cesium as unknown as { VertexArray: new (options: object) => VertexArray }).VertexArray;
  return new VertexArrayClass({ context, attributes });
}

/** Drops one reference to a render state made by `RenderState.fromCache`, freeing it with the last. */
export function releaseRenderState(renderState: RenderState): void {
  (Cesium as unknown as { RenderState: { removeFromCache(state: RenderState): void } }).RenderState.removeFromCache(
    renderState,
  );
}

/** What {@link createOncePerFrameCommand} returns: pushed onto `frameState.commandList` like a ComputeCommand. */
export interface OncePerFrameCommand {
  readonly pass: number;
  /** The draws to run, in order; the owner may change the list between frames. */
  readonly draws: DrawCommand[];
  owner: unknown;
  execute(computeEngine: unknown): void;
}

/**
 * A command that Cesium runs once per frame, before the frustum loop (it sits in the COMPUTE pass), and that
 * executes ordinary DrawCommands with their own framebuffers. ComputeCommand cannot do this: the ComputeEngine
 * makes a single-target framebuffer per command and clears it, so multiple render targets and partial viewports
 * are impossible through it. Cesium calls `execute(computeEngine)` on every COMPUTE-pass command; the engine
 * holds the context the draws need.
 */
export function createOncePerFrameCommand(owner: unknown): OncePerFrameCommand {
  return {
    pass: privateCesium.Pass.COMPUTE,
    draws: [],
    owner,
    execute(computeEngine: unknown): void {
      const context = (computeEngine as { _context: unknown })._context;
      for (const draw of this.draws) (draw as unknown as { execute(context: unknown): void }).execute(context);
    },
  };
}

/**
 * Reads an RGBA32F 2D texture back to the CPU with `gl.readPixels`, row 0 first, 4 floats per texel.
 * Performance: stalls the GPU pipeline; for tests and debugging, not per frame.
 */
export function readFloatTexture(context: Context, texture: Texture, result: Float32Array): Float32Array {
  const gl = context._gl as WebGL2RenderingContext;
  const framebuffer = gl.createFramebuffer();
  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  const glTexture = (texture as unknown as { _texture: WebGLTexture })._texture;
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, glTexture, 0);
  gl.readPixels(0, 0, texture.width, texture.height, gl.RGBA, gl.FLOAT, result);
  gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
  gl.deleteFramebuffer(framebuffer);
  return result;
}

// ---------------------------------------------------------------------------
// Fusion (lib/fusion/): one step per frustum after the OPAQUE pass that runs
// the fused draws in a fixed order, and the scene depth copied into a texture.
// ---------------------------------------------------------------------------

/** `passState`: Cesium's per-pass state; `framebuffer` undefined means the canvas. */
export interface PassState {
  readonly framebuffer: Framebuffer | undefined;
}

/**
 * The pass the fused layers draw in: the first one after Pass.OPAQUE that Cesium executes plainly (sorted by
 * bounding-volume centre, no derived OIT or log-depth commands for a ClearCommand). Cesium executes it in every
 * frustum after the opaque primitives, so the depth buffer then holds the globe, 3D Tiles, models and entities.
 */
export const FUSION_PASS: number = privateCesium.Pass.GAUSSIAN_SPLATS;

/** The step {@link createFusionStep} returns: pushed onto `frameState.commandList` once per frame. */
export interface FusionStep {
  pass: number;
  owner: unknown;
  boundingVolume: Cesium.BoundingSphere;
  cull: boolean;
  occlude: boolean;
  executeInClosestFrustum: boolean;
}

/**
 * A command that Cesium executes in {@link FUSION_PASS} of every frustum its bounding sphere overlaps and that
 * calls `run(context, passState)`. It is a ClearCommand so that Scene.executeCommand calls its `execute` at once
 * (no derived commands); inside, the caller executes its DrawCommands in the order fusion needs, which the
 * pass's sort by distance could not promise for commands of two primitives.
 */
export function createFusionStep(
  owner: unknown,
  boundingVolume: Cesium.BoundingSphere,
  run: (context: Context, passState: PassState) => void,
): FusionStep {
  const ClearCommandClass = privateCesium.ClearCommand as unknown as new () => FusionStep & {
    execute(context: Context, passState: PassState): void;
  };
  const step = new ClearCommandClass();
  step.pass = FUSION_PASS;
  step.owner = owner;
  step.boundingVolume = boundingVolume;
  step.cull = true;
  step.occlude = true;
  // Every frustum: each one composites the part of the rays inside it (see glsl/fusion/fusion.glsl).
  step.executeInClosestFrustum = false;
  step.execute = run;
  return step;
}

/** Executes a DrawCommand now, with its own framebuffer or the pass's (no derived commands). */
export function executeDraw(command: DrawCommand, context: Context, passState: PassState): void {
  (command as unknown as { execute(context: Context, passState: PassState): void }).execute(context, passState);
}

/**
 * Copies the depth buffer the scene is drawing into (the canvas, or Cesium's scene framebuffer, multisampled or
 * not) into `target`'s DEPTH24_STENCIL8 attachment with `blitFramebuffer`; an MSAA source is resolved on the way.
 * Restores the framebuffer binding Cesium believes current and the scissor test, since Cesium caches both.
 */
export function copySceneDepth(context: Context, passState: PassState, target: Framebuffer): void {
  const gl = context._gl as WebGL2RenderingContext;
  const handle = (framebuffer: Framebuffer | undefined) =>
    framebuffer === undefined ? null : (framebuffer as unknown as { _framebuffer: WebGLFramebuffer })._framebuffer;
  const width = context.drawingBufferWidth;
  const height = context.drawingBufferHeight;
  const scissor = gl.isEnabled(gl.SCISSOR_TEST);
  if (scissor) gl.disable(gl.SCISSOR_TEST);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, handle(passState.framebuffer));
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, handle(target));
  gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.DEPTH_BUFFER_BIT, gl.NEAREST);
  const current = (context as unknown as { _currentFramebuffer: Framebuffer | undefined })._currentFramebuffer;
  gl.bindFramebuffer(gl.FRAMEBUFFER, handle(current));
  if (scissor) gl.enable(gl.SCISSOR_TEST);
}
