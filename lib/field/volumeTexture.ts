import { RuntimeError } from "cesium";
import { clampedSampler, ContextLimits, PixelDatatype, PixelFormat, Texture, Texture3D } from "../cesium/renderer";
import type { Context } from "../cesium/types";
import { HALF_FLOAT_MAX, encodeHalfFloats } from "../data/halfFloat";
import type { VariableMeta } from "../data/manifestTypes";
import { BRICK_PITCH } from "./brickLayout";
import { BRICK_CELLS } from "./cellRanges";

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

let scratchHalf = new Uint16Array(0);

/**
 * Creates a brick atlas (lib/field/BrickPyramid.ts): slotsX × slotsY bricks of BRICK_PITCH² texels over `depth`
 * heights, left blank (only slots the page table points at are read).
 *
 * Performance: allocates the texture on the GPU, uploads nothing.
 * @throws RuntimeError naming `label` when a side exceeds ContextLimits.maximum3DTextureSize.
 */
export function createBrickAtlas(
  context: Context,
  format: TextureFormat,
  slotsX: number,
  slotsY: number,
  depth: number,
  label: string,
): Texture3D {
  const width = slotsX * BRICK_PITCH;
  const height = slotsY * BRICK_PITCH;
  const limit = ContextLimits.maximum3DTextureSize;
  if (width > limit || height > limit || depth > limit) {
    throw new RuntimeError(
      `${label}: a ${width} × ${height} × ${depth} brick atlas exceeds this GPU's maximum 3D texture size (${limit}); use a coarser level.`,
    );
  }
  return new Texture3D({
    context,
    width,
    height,
    depth,
    pixelFormat: PixelFormat.RED,
    pixelDatatype: format.pixelDatatype,
    sampler: clampedSampler(format.linear),
    flipY: false,
  });
}

/**
 * Copies one brick with its border (gatherBrick's BRICK_PITCH² · depth values) into slot (slotX, slotY) of an atlas.
 *
 * Performance: uploads the brick; R16F reuses a module scratch buffer.
 */
export function uploadBrick(
  atlas: Texture3D,
  format: TextureFormat,
  brick: Float32Array,
  slotX: number,
  slotY: number,
): void {
  let view: ArrayBufferView = brick;
  if (format.bytesPerSample === 2) {
    if (scratchHalf.length < brick.length) scratchHalf = new Uint16Array(brick.length);
    view = encodeHalfFloats(brick, scratchHalf.subarray(0, brick.length));
  }
  atlas.copyFrom({
    source: { width: BRICK_PITCH, height: BRICK_PITCH, depth: atlas.depth, arrayBufferView: view },
    xOffset: slotX * BRICK_PITCH,
    yOffset: slotY * BRICK_PITCH,
    zOffset: 0,
  });
}

/** A page table: one RGBA32F texel per brick of a level (see BrickPyramid), read with texelFetch. */
export function createPageTable(context: Context, bricksX: number, bricksY: number, entries: Float32Array): Texture {
  return new Texture({
    context,
    width: bricksX,
    height: bricksY,
    pixelFormat: PixelFormat.RGBA,
    pixelDatatype: PixelDatatype.FLOAT,
    sampler: clampedSampler(false),
    flipY: false,
    source: { width: bricksX, height: bricksY, arrayBufferView: entries },
  });
}

/** Uploads a page table's entries again. Performance: 16 bytes a brick. */
export function uploadPageTable(pageTable: Texture, entries: Float32Array): void {
  pageTable.copyFrom({ source: { width: pageTable.width, height: pageTable.height, arrayBufferView: entries } });
}

/**
 * A cell-range atlas: one RG32F texel (min, max) per cell of each brick slot (BRICK_CELLS per brick), read with
 * texelFetch; left blank (only slots the page table points at are read).
 * Performance: allocates 8 bytes a cell on the GPU, uploads nothing.
 */
export function createCellRangeTexture(context: Context, cells: readonly [number, number, number]): Texture3D {
  return new Texture3D({
    context,
    width: cells[0],
    height: cells[1],
    depth: cells[2],
    pixelFormat: PixelFormat.RG,
    pixelDatatype: PixelDatatype.FLOAT,
    sampler: clampedSampler(false),
    flipY: false,
  });
}

/** Copies one brick's cell ranges (brickCellRangesInto) into slot (slotX, slotY). Performance: 8 bytes a cell. */
export function uploadBrickRanges(atlas: Texture3D, ranges: Float32Array, slotX: number, slotY: number): void {
  atlas.copyFrom({
    source: { width: BRICK_CELLS[0], height: BRICK_CELLS[1], depth: atlas.depth, arrayBufferView: ranges },
    xOffset: slotX * BRICK_CELLS[0],
    yOffset: slotY * BRICK_CELLS[1],
    zOffset: 0,
  });
}
