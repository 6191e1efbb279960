/**
 * Narrow structural types of Cesium's private renderer classes (Context, FrameState, DrawCommand, Texture3D, …).
 *
 * Cesium exports these classes at run time but marks them `@private`: Cesium.d.ts does not declare them and they
 * may change between releases. Only what this library reads or sets is declared. The rest of lib/cesium/:
 * renderer.ts (the classes and enums, and factories), commands.ts (the commands Cesium runs for us),
 * gl.ts (raw WebGL where Cesium has no API) and capabilities.ts (WebGL2 and the CesiumJS release).
 *
 * Checked against CesiumJS 1.145 (@cesium/engine 26.3); runs from CesiumJS 1.138 (MINIMUM_CESIUM_VERSION).
 */
import type * as Cesium from "cesium";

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
  readonly commandList: Array<DrawCommand | ClearCommand | OncePerFrameCommand | FusionStep>;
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
  /** 1 in 3D, 0 in 2D and Columbus view, in between during a morph (czm_morphTime). */
  readonly morphTime: number;
  /** The 2D and Columbus view map's projection (GeographicProjection or WebMercatorProjection). */
  readonly mapProjection: Cesium.MapProjection;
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
  boundingVolume: Cesium.BoundingSphere | Cesium.OrientedBoundingBox | undefined;
  modelMatrix: Cesium.Matrix4 | undefined;
  cull: boolean;
  occlude: boolean;
  executeInClosestFrustum: boolean;
  pickOnly: boolean;
}

export interface ClearCommand {
  execute(context: Context, passState?: unknown): void;
  color: Cesium.Color | undefined;
  depth: number | undefined;
  framebuffer: Framebuffer | undefined;
  renderState: RenderState | undefined;
  owner: unknown;
}

/** One vertex attribute of {@link createVertexArray}. */
export interface VertexAttributeSpec {
  readonly index: number;
  readonly vertexBuffer: Buffer;
  readonly componentsPerAttribute: number;
  readonly componentDatatype: number;
}

/** What {@link createOncePerFrameCommand} returns: pushed onto `frameState.commandList` like a ComputeCommand. */
export interface OncePerFrameCommand {
  readonly pass: number;
  /** The draws (and clears) to run, in order; the owner may change the list between frames. */
  readonly draws: Array<DrawCommand | ClearCommand>;
  owner: unknown;
  execute(computeEngine: unknown): void;
}

/** `passState`: Cesium's per-pass state; `framebuffer` undefined means the canvas. */
export interface PassState {
  readonly framebuffer: Framebuffer | undefined;
}

/** The step {@link createFusionStep} returns: pushed onto `frameState.commandList` once per frame. */
export interface FusionStep {
  pass: number;
  owner: unknown;
  /** A sphere on the globe, or an axis-aligned box on the 2D / Columbus view map (Cesium bins and culls by either). */
  boundingVolume: Cesium.BoundingSphere | Cesium.OrientedBoundingBox;
  cull: boolean;
  occlude: boolean;
  executeInClosestFrustum: boolean;
}
