import { RuntimeError } from "cesium";
import {
  ContextLimits,
  PixelDatatype,
  PixelFormat,
  Sampler,
  Texture3D,
  TextureMagnificationFilter,
  TextureMinificationFilter,
  TextureWrap,
} from "../cesium/renderer";
import type { Context } from "../cesium/types";
import { HALF_FLOAT_MAX, encodeHalfFloats } from "../data/halfFloat";
import type { VariableMeta } from "../data/manifestTypes";
import type { TilePlacement } from "../data/tileGrid";

/** How a variable is stored on the GPU. */
export interface TextureFormat {
  /** PixelDatatype.HALF_FLOAT (R16F) or PixelDatatype.FLOAT (R32F). */
  readonly pixelDatatype: number;
  readonly bytesPerSample: 2 | 4;
  /** False when Cesium will sample it NEAREST (R32F without OES_texture_float_linear). */
  readonly linear: boolean;
}

/**
 * R16F, linearly filterable on every WebGL2 GPU, unless the variable's range
 * overflows half floats (±65504) or `preferFloat`: then R32F, filtered linearly
 * only where `context.textureFloatLinear`. A preference for R32F without that
 * extension falls back to R16F; an overflowing range takes R32F filtered NEAREST.
 */
export function chooseTextureFormat(context: Context, variable: VariableMeta, preferFloat: boolean): TextureFormat {
  const overflowsHalf = Math.max(Math.abs(variable.min), Math.abs(variable.max)) > HALF_FLOAT_MAX;
  if (overflowsHalf || (preferFloat && context.textureFloatLinear)) {
    return { pixelDatatype: PixelDatatype.FLOAT, bytesPerSample: 4, linear: context.textureFloatLinear };
  }
  return { pixelDatatype: PixelDatatype.HALF_FLOAT, bytesPerSample: 2, linear: true };
}

const QUIET_NAN_HALF = 0x7e00;
let scratchHalf = new Uint16Array(0);

/**
 * Creates a whole-level 3D texture filled with NaN (missing) so that tiles not
 * yet loaded read as missing rather than as zero wind.
 *
 * Performance: uploads width · height · depth texels to the GPU and allocates one buffer of that size.
 * @throws RuntimeError naming `label` when a side exceeds ContextLimits.maximum3DTextureSize.
 */
export function createLevelTexture(
  context: Context,
  format: TextureFormat,
  width: number,
  height: number,
  depth: number,
  label: string,
): Texture3D {
  const limit = ContextLimits.maximum3DTextureSize;
  if (width > limit || height > limit || depth > limit) {
    throw new RuntimeError(
      `${label}: a ${width} × ${height} × ${depth} volume exceeds this GPU's maximum 3D texture size (${limit}); use a coarser level.`,
    );
  }
  const count = width * height * depth;
  const fill =
    format.bytesPerSample === 2 ? new Uint16Array(count).fill(QUIET_NAN_HALF) : new Float32Array(count).fill(NaN);
  const filter = format.linear ? TextureMagnificationFilter.LINEAR : TextureMagnificationFilter.NEAREST;
  return new Texture3D({
    context,
    width,
    height,
    depth,
    pixelFormat: PixelFormat.RED,
    pixelDatatype: format.pixelDatatype,
    sampler: new Sampler({
      wrapS: TextureWrap.CLAMP_TO_EDGE,
      wrapT: TextureWrap.CLAMP_TO_EDGE,
      wrapR: TextureWrap.CLAMP_TO_EDGE,
      minificationFilter: format.linear ? TextureMinificationFilter.LINEAR : TextureMinificationFilter.NEAREST,
      magnificationFilter: filter,
    }),
    // Texture3D does not support flipY; rows are already south-first in the tile.
    flipY: false,
    source: { width, height, depth, arrayBufferView: fill },
  });
}

/**
 * Copies one decoded tile into its place in a level texture.
 *
 * Performance: uploads the tile's texels; R16F reuses a module scratch buffer that grows to the largest tile.
 */
export function uploadTile(
  texture: Texture3D,
  format: TextureFormat,
  tile: Float32Array,
  placement: TilePlacement,
): void {
  let view: ArrayBufferView = tile;
  if (format.bytesPerSample === 2) {
    if (scratchHalf.length < tile.length) scratchHalf = new Uint16Array(tile.length);
    view = encodeHalfFloats(tile, scratchHalf.subarray(0, tile.length));
  }
  texture.copyFrom({
    source: { width: placement.width, height: placement.height, depth: placement.depth, arrayBufferView: view },
    xOffset: placement.column0,
    yOffset: placement.row0,
    zOffset: 0,
  });
}

/**
 * The cell ranges of a level texture on the GPU: one RG32F texel (min, max) a cell, read with texelFetch.
 * Performance: uploads 8 bytes a cell.
 */
export function createCellRangeTexture(
  context: Context,
  cells: readonly [number, number, number],
  ranges: Float32Array,
): Texture3D {
  return new Texture3D({
    context,
    width: cells[0],
    height: cells[1],
    depth: cells[2],
    pixelFormat: PixelFormat.RG,
    pixelDatatype: PixelDatatype.FLOAT,
    sampler: new Sampler({
      wrapS: TextureWrap.CLAMP_TO_EDGE,
      wrapT: TextureWrap.CLAMP_TO_EDGE,
      wrapR: TextureWrap.CLAMP_TO_EDGE,
      minificationFilter: TextureMinificationFilter.NEAREST,
      magnificationFilter: TextureMagnificationFilter.NEAREST,
    }),
    flipY: false,
    source: { width: cells[0], height: cells[1], depth: cells[2], arrayBufferView: ranges },
  });
}

/** Uploads a level's cell ranges again (after tiles widened them). Performance: 8 bytes a cell. */
export function uploadCellRanges(texture: Texture3D, ranges: Float32Array): void {
  texture.copyFrom({
    source: { width: texture.width, height: texture.height, depth: texture.depth, arrayBufferView: ranges },
    xOffset: 0,
    yOffset: 0,
    zOffset: 0,
  });
}
