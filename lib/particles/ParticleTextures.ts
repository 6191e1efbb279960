import { PixelDatatype, PixelFormat, RuntimeError } from "cesium";
import { clampedSampler, ContextLimits, Framebuffer, Texture } from "../cesium/renderer";
import type { Context, Framebuffer as FramebufferType, Texture as TextureType } from "../cesium/types";

/** The message for GPUs that cannot render into float textures. */
export const COLOR_BUFFER_FLOAT_REQUIRED_MESSAGE =
  "WindParticlePrimitive needs EXT_color_buffer_float (float32 render targets) to keep particle positions in " +
  "float32; this GPU or browser does not offer it. 8-bit packed positions make particles jitter, so the " +
  "primitive does not fall back to them.";

/** One side of the ping-pong: the paper's position, velocity and state textures and the framebuffer over them. */
export interface StateSet {
  /** RGBA32F: longitude °, latitude °, height m, 1. */
  readonly position: TextureType;
  /** RGBA32F: u, v, w m/s at the position, horizontal speed m/s. */
  readonly velocity: TextureType;
  /** RGBA32F: age s, lifetime s, birth step, alive (1) or unplaced (0). */
  readonly state: TextureType;
  /** The three as render targets 0, 1, 2 of the update pass. */
  readonly framebuffer: FramebufferType;
}

function floatTexture(context: Context, width: number, height: number): TextureType {
  return new Texture({
    context,
    width,
    height,
    pixelFormat: PixelFormat.RGBA,
    pixelDatatype: PixelDatatype.FLOAT,
    sampler: clampedSampler(false),
    flipY: false,
  });
}

function createSet(context: Context, width: number, height: number): StateSet {
  const position = floatTexture(context, width, height);
  const velocity = floatTexture(context, width, height);
  const state = floatTexture(context, width, height);
  const framebuffer = new Framebuffer({
    context,
    colorTextures: [position, velocity, state],
    destroyAttachments: false,
  });
  return { position, velocity, state, framebuffer };
}

function destroySet(set: StateSet): void {
  set.framebuffer.destroy();
  set.position.destroy();
  set.velocity.destroy();
  set.state.destroy();
}

/** Width and height of a texture with one texel per particle: as square as the count allows. */
export function particleTextureSize(count: number): { width: number; height: number } {
  const width = Math.ceil(Math.sqrt(count));
  return { width, height: Math.ceil(count / width) };
}

/**
 * Why `count` particles with `trailLength` stored points do not fit textures of at most `maximumTextureSize`
 * texels a side (the trail ring buffer stacks `trailLength` blocks in y), or undefined when they fit.
 */
export function trailTextureProblem(
  count: number,
  trailLength: number,
  maximumTextureSize: number,
): string | undefined {
  const { width, height } = particleTextureSize(count);
  if (width <= maximumTextureSize && height * trailLength <= maximumTextureSize) return undefined;
  return (
    `WindParticlePrimitive: ${count} particles with trailLength ${trailLength} need a ${width} × ` +
    `${height * trailLength} trail texture, over this GPU's maximum texture size ${maximumTextureSize}; use fewer ` +
    "particles or a shorter trail."
  );
}

/**
 * The particle state on the GPU: two {@link StateSet}s read and written in turn (swapped in {@link swap} only),
 * and the trail ring buffer, `trailLength` blocks of the particle texture's size stacked in y.
 */
export class ParticleTextures {
  readonly width: number;
  readonly height: number;
  readonly trailLength: number;
  /** RGBA32F: longitude °, latitude °, height m, birth step of the particle that stored it. */
  readonly trail: TextureType;
  readonly trailFramebuffer: FramebufferType;
  private readonly sets: readonly [StateSet, StateSet];
  private readIndex = 0;
  private version = 0;
  private destroyed = false;

  /**
   * @throws RuntimeError when float render targets are missing or the textures exceed the maximum texture size
   * ({@link trailTextureProblem}, which the primitive checks first).
   * Performance: allocates 6 + 1 float textures of 16 bytes per particle (the trail: 16 × trailLength).
   */
  constructor(context: Context, count: number, trailLength: number) {
    if (!context.colorBufferFloat) throw new RuntimeError(COLOR_BUFFER_FLOAT_REQUIRED_MESSAGE);
    const problem = trailTextureProblem(count, trailLength, ContextLimits.maximumTextureSize);
    if (problem !== undefined) throw new RuntimeError(problem);
    const { width, height } = particleTextureSize(count);
    this.width = width;
    this.height = height;
    this.trailLength = trailLength;
    this.sets = [createSet(context, width, height), createSet(context, width, height)];
    this.trail = floatTexture(context, width, height * trailLength);
    this.trailFramebuffer = new Framebuffer({ context, colorTextures: [this.trail], destroyAttachments: false });
  }

  /** The set holding the current state. */
  get stateRead(): StateSet {
    return this.sets[this.readIndex];
  }

  /** The set the next update pass writes. */
  get stateWrite(): StateSet {
    return this.sets[1 - this.readIndex];
  }

  /** Makes the set just written the current one. The only place the ping-pong pairs are swapped. */
  swap(): void {
    this.readIndex = 1 - this.readIndex;
    this.version++;
  }

  /** Changes whenever the current state does (a step or an upload): what reads it may be stale. */
  get stateVersion(): number {
    return this.version;
  }

  /** Overwrites the current state (one texel per particle, width × height × 4 floats each). */
  upload(position: Float32Array, velocity: Float32Array, state: Float32Array): void {
    const { stateRead, width, height } = this;
    stateRead.position.copyFrom({ source: { width, height, arrayBufferView: position } });
    stateRead.velocity.copyFrom({ source: { width, height, arrayBufferView: velocity } });
    stateRead.state.copyFrom({ source: { width, height, arrayBufferView: state } });
    this.version++;
  }

  /** GPU bytes held. */
  get sizeInBytes(): number {
    return 16 * this.width * this.height * (6 + this.trailLength);
  }

  isDestroyed(): boolean {
    return this.destroyed;
  }

  /** Frees every texture and framebuffer. */
  destroy(): undefined {
    if (this.destroyed) return undefined;
    this.destroyed = true;
    destroySet(this.sets[0]);
    destroySet(this.sets[1]);
    this.trailFramebuffer.destroy();
    this.trail.destroy();
    return undefined;
  }
}
