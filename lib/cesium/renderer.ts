/**
 * Cesium's private renderer classes and enums (DrawCommand, Texture3D, Framebuffer, ShaderProgram, …), re-exported
 * with the narrow types of ./types, and the factories the library builds them with. A Cesium upgrade that changes
 * one of them touches lib/cesium/ only.
 */
import * as Cesium from "cesium";
import type * as T from "./types";

interface PrivateCesium {
  DrawCommand: new (options?: Partial<T.DrawCommand>) => T.DrawCommand;
  ClearCommand: new (options?: Partial<T.ClearCommand>) => T.ClearCommand;
  ShaderProgram: {
    fromCache(options: {
      context: T.Context;
      vertexShaderSource: string | T.ShaderSource;
      fragmentShaderSource: string | T.ShaderSource;
      attributeLocations?: Record<string, number>;
    }): T.ShaderProgram;
  };
  ShaderSource: new (options: {
    sources?: string[];
    defines?: string[];
    pickColorQualifier?: string;
  }) => T.ShaderSource;
  Texture: new (options: {
    context: T.Context;
    width: number;
    height: number;
    pixelFormat?: number;
    pixelDatatype?: number;
    sampler?: T.Sampler;
    flipY?: boolean;
    source?: { width: number; height: number; arrayBufferView: ArrayBufferView };
  }) => T.Texture;
  /** The release (`cesium` exports it; `@cesium/engine` sets globalThis.CESIUM_VERSION instead). */
  readonly VERSION?: string;
  Texture3D: new (options: {
    context: T.Context;
    width: number;
    height: number;
    depth: number;
    pixelFormat?: number;
    pixelDatatype?: number;
    sampler?: T.Sampler;
    flipY?: boolean;
    source?: { width: number; height: number; depth: number; arrayBufferView: ArrayBufferView };
  }) => T.Texture3D;
  Framebuffer: new (options: {
    context: T.Context;
    colorTextures?: T.Texture[];
    depthTexture?: T.Texture;
    depthStencilTexture?: T.Texture;
    destroyAttachments?: boolean;
  }) => T.Framebuffer;
  RenderState: { fromCache(state?: object): T.RenderState };
  Sampler: new (options: {
    wrapS?: number;
    wrapT?: number;
    wrapR?: number;
    minificationFilter?: number;
    magnificationFilter?: number;
  }) => T.Sampler;
  VertexArray: {
    fromGeometry(options: {
      context: T.Context;
      geometry: Cesium.Geometry;
      attributeLocations: Record<string, number>;
      bufferUsage?: number;
      interleave?: boolean;
    }): T.VertexArray;
  };
  Buffer: {
    createVertexBuffer(options: {
      context: T.Context;
      typedArray?: ArrayBufferView;
      sizeInBytes?: number;
      usage: number;
    }): T.Buffer;
    createIndexBuffer(options: {
      context: T.Context;
      typedArray: Uint16Array | Uint32Array;
      usage: number;
      indexDatatype: number;
    }): T.Buffer;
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
  PixelFormat: { readonly RED: number; readonly RG: number; readonly RGBA: number; readonly DEPTH_STENCIL: number };
  PixelDatatype: {
    readonly HALF_FLOAT: number;
    readonly FLOAT: number;
    readonly UNSIGNED_BYTE: number;
    readonly UNSIGNED_INT_24_8: number;
  };
}

/** Cesium's module as this library sees it; only lib/cesium/ reads it. */
export const privateCesium = Cesium as unknown as PrivateCesium;

export const DrawCommand = privateCesium.DrawCommand;
export type DrawCommand = T.DrawCommand;
export const ClearCommand = privateCesium.ClearCommand;
export type ClearCommand = T.ClearCommand;
export const ShaderProgram = privateCesium.ShaderProgram;
export type ShaderProgram = T.ShaderProgram;
export const ShaderSource = privateCesium.ShaderSource;
export type ShaderSource = T.ShaderSource;
export const Texture = privateCesium.Texture;
export type Texture = T.Texture;
export const Texture3D = privateCesium.Texture3D;
export type Texture3D = T.Texture3D;
export const Framebuffer = privateCesium.Framebuffer;
export type Framebuffer = T.Framebuffer;
export const RenderState = privateCesium.RenderState;
export type RenderState = T.RenderState;
export const Sampler = privateCesium.Sampler;
export type Sampler = T.Sampler;
export const VertexArray = privateCesium.VertexArray;
export type VertexArray = T.VertexArray;
export const Buffer = privateCesium.Buffer;
export type Buffer = T.Buffer;
export const BufferUsage = privateCesium.BufferUsage;
export const Pass = privateCesium.Pass;
export const ContextLimits = privateCesium.ContextLimits;
export const TextureMinificationFilter = privateCesium.TextureMinificationFilter;
export const TextureMagnificationFilter = privateCesium.TextureMagnificationFilter;
export const TextureWrap = privateCesium.TextureWrap;
/** Single-channel texture format (R16F / R32F with the datatypes below) and RGBA (RGBA8 lookup tables and targets). */
export const PixelFormat = privateCesium.PixelFormat;
/** HALF_FLOAT (R16F, linearly filterable on WebGL2), FLOAT (R32F, linear only with OES_texture_float_linear), UNSIGNED_BYTE (RGBA8). */
export const PixelDatatype = privateCesium.PixelDatatype;

/** An RGBA8 render target texture, sampled nearest (full-screen passes read it texel for texel). */
export function createTargetTexture(context: T.Context, width: number, height: number): T.Texture {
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
export function clampedSampler(linear: boolean): T.Sampler {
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

/** `new VertexArray({ context, attributes, indexBuffer })`: a vertex array over buffers the caller made (no geometry); destroying it destroys them. */
export function createVertexArray(
  context: T.Context,
  attributes: readonly T.VertexAttributeSpec[],
  indexBuffer?: T.Buffer,
): T.VertexArray {
  const VertexArrayClass = (Cesium as unknown as { VertexArray: new (options: object) => T.VertexArray }).VertexArray;
  return new VertexArrayClass({ context, attributes, indexBuffer });
}

/**
 * The description each cached render state was made from. Cesium's cache counts references per description (its
 * JSON), not per RenderState instance, so a release must hand the description back; keeping it here lets owners
 * hold only the state. Equal descriptions share one cache entry, so whichever of them is kept releases it.
 */
const renderStateDescriptions = new WeakMap<T.RenderState, object>();

/**
 * `RenderState.fromCache(description)`: a render state shared through Cesium's cache. Every state taken here is
 * given back with {@link releaseRenderState} when its owner replaces it or is destroyed.
 */
export function renderStateFromCache(description: object): T.RenderState {
  const state = privateCesium.RenderState.fromCache(description);
  renderStateDescriptions.set(state, description);
  return state;
}

/** Drops one reference to a render state made by {@link renderStateFromCache}, freeing it with the last. */
export function releaseRenderState(renderState: T.RenderState): void {
  const description = renderStateDescriptions.get(renderState);
  if (description === undefined) {
    throw new Cesium.DeveloperError("releaseRenderState: the state was not made by renderStateFromCache.");
  }
  (Cesium as unknown as { RenderState: { removeFromCache(state: object): void } }).RenderState.removeFromCache(
    description,
  );
}
