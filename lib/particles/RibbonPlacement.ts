import { BoundingRectangle, Cartesian2, Cartesian3, RuntimeError } from "cesium";
import {
  clampedSampler,
  ContextLimits,
  DrawCommand,
  Framebuffer,
  PixelDatatype,
  PixelFormat,
  releaseRenderState,
  renderStateFromCache,
  ShaderProgram,
  ShaderSource,
  Texture,
} from "../cesium/renderer";
import type {
  Context,
  DrawCommand as DrawCommandType,
  Framebuffer as FramebufferType,
  RenderState as RenderStateType,
  Texture as TextureType,
} from "../cesium/types";
import colorChunk from "../../glsl/particles/color.chunk.glsl";
import placeFrag from "../../glsl/particles/place.frag.glsl";
import placementChunk from "../../glsl/particles/placement.chunk.glsl";
import positionChunk from "../../glsl/particles/position.chunk.glsl";
import { encodePosition } from "../geometry/encodedPosition";
import { ellipsoidDefines } from "../shaders/ellipsoid";
import { FULLSCREEN_ATTRIBUTES, FULLSCREEN_VERTEX_SHADER } from "../shaders/fullscreen";
import { ProgramCache } from "../shaders/shaderKey";
import { lifeFadeDefine } from "./colorRamp";
import type { ParticleTextures } from "./ParticleTextures";

/**
 * The placement texture's blocks (glsl/particles/placement.chunk.glsl): polyline points 0 … trailLength, a point
 * ahead of the head and the colour, each of the particle texture's size, stacked in y.
 */
export interface PlacementLayout {
  readonly trailLength: number;
  /** trailLength + 3. */
  readonly blocks: number;
  readonly width: number;
  readonly height: number;
}

/**
 * Why the placement for particle textures of `width` × `height` texels and `trailLength` stored points does not fit
 * textures of at most `maximumTextureSize` texels a side, or undefined when it fits (at a million particles, trails
 * over 13 points do not on a GPU of 16,384).
 */
export function placementProblem(
  width: number,
  height: number,
  trailLength: number,
  maximumTextureSize: number,
): string | undefined {
  const blocks = trailLength + 3;
  if (width <= maximumTextureSize && blocks * height <= maximumTextureSize) return undefined;
  return (
    `WindParticlePrimitive: the ribbon's ${blocks} blocks of ${width} × ${height} texels (trailLength ` +
    `${trailLength} + 3) need a texture ${blocks * height} texels high, over this GPU's maximum texture size ` +
    `${maximumTextureSize}; use fewer particles, a shorter trail or trailStyle "head".`
  );
}

/**
 * The layout for particle textures of `width` × `height` texels and `trailLength` stored points.
 * @throws RuntimeError when it passes `maximumTextureSize` ({@link placementProblem}, which the primitive checks first).
 */
export function placementLayout(
  width: number,
  height: number,
  trailLength: number,
  maximumTextureSize: number,
): PlacementLayout {
  const problem = placementProblem(width, height, trailLength, maximumTextureSize);
  if (problem !== undefined) throw new RuntimeError(problem);
  const blocks = trailLength + 3;
  return { trailLength, blocks, width, height: blocks * height };
}

/** What changes the placement shader's text. */
interface PlacementShaderKey {
  trailLength: number;
}

/** The layout's defines (placement.chunk.glsl), for the pass and for the ribbon's vertex stage. */
export function placementDefines(trailLength: number): string[] {
  return [`TRAIL_LENGTH ${trailLength}`, `AHEAD_BLOCK ${trailLength + 1}`, `COLOR_BLOCK ${trailLength + 2}`];
}

function createPlacementProgram(context: Context, key: PlacementShaderKey) {
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: FULLSCREEN_VERTEX_SHADER,
    fragmentShaderSource: new ShaderSource({
      sources: [positionChunk, colorChunk, placementChunk, placeFrag],
      defines: [...ellipsoidDefines(), lifeFadeDefine(), ...placementDefines(key.trailLength)],
    }),
    attributeLocations: FULLSCREEN_ATTRIBUTES,
  });
}

/** The uniform values the placement shares with the draw (ParticleDraw's DrawParameters). */
export interface PlacementInputs {
  readonly heightMap: Cartesian2;
  readonly mapProjection: Cartesian2;
  readonly speedRangeMps: Cartesian2;
  readonly opacity: number;
  readonly headSlot: number;
}

/** Inputs compared frame to frame: the placement runs again only when one differs. */
const INPUT_COUNT = 14;

/**
 * The ribbon draw's placement pass (glsl/particles/place.frag.glsl): each particle's head, stored trail points, a
 * point ahead of it and its colour, in world space relative to {@link origin}, in a float texture the ribbon's
 * vertex stage fetches. It runs when what it reads changed (a step, an upload of state, the drawn heights, the scene
 * mode or morph, the colours), not every frame: while the clock stands the camera moves at no placement cost.
 */
export class RibbonPlacement {
  readonly command: DrawCommandType;
  /** Where placed positions are measured from (the draw's bounds' centre), and its two float32 halves. */
  readonly origin = new Cartesian3();
  readonly originHigh = new Cartesian3();
  readonly originLow = new Cartesian3();
  private readonly programs = new ProgramCache(createPlacementProgram);
  private readonly key: PlacementShaderKey = { trailLength: 0 };
  private layoutBuilt: PlacementLayout | undefined;
  private placedTexture: TextureType | undefined;
  private framebuffer: FramebufferType | undefined;
  private renderState: RenderStateType | undefined;
  private readonly seen = new Float64Array(INPUT_COUNT).fill(Number.NaN);
  private readonly now = new Float64Array(INPUT_COUNT);

  constructor(
    owner: unknown,
    inputs: PlacementInputs,
    textures: () => ParticleTextures | undefined,
    rampTexture: () => TextureType | undefined,
  ) {
    const t = textures;
    this.command = new DrawCommand({
      owner,
      uniformMap: {
        u_position: () => t()?.stateRead.position,
        u_velocity: () => t()?.stateRead.velocity,
        u_state: () => t()?.stateRead.state,
        u_trail: () => t()?.trail,
        u_colorRamp: rampTexture,
        u_speedRangeMps: () => inputs.speedRangeMps,
        u_opacity: () => inputs.opacity,
        u_heightMap: () => inputs.heightMap,
        u_mapProjection: () => inputs.mapProjection,
        u_textureHeight: () => t()?.height ?? 1,
        u_headSlot: () => inputs.headSlot,
        u_origin: () => this.origin,
      },
    });
  }

  /** The texture the ribbon reads (undefined before {@link ensure}). */
  get texture(): TextureType | undefined {
    return this.placedTexture;
  }

  /**
   * Makes the texture, framebuffer and program for `textures`. Performance: allocates 16 bytes per particle per
   * block (trailLength + 3 blocks) only when the particle texture's size or the trail length changed.
   * @throws RuntimeError when the texture would pass the GPU's maximum texture size.
   */
  ensure(context: Context, textures: ParticleTextures): void {
    const built = this.layoutBuilt;
    const { width, height, trailLength } = textures;
    if (
      built === undefined ||
      built.trailLength !== trailLength ||
      built.width !== width ||
      built.height !== built.blocks * height
    ) {
      this.freeTarget();
      const layout = placementLayout(width, height, trailLength, ContextLimits.maximumTextureSize);
      this.placedTexture = new Texture({
        context,
        width: layout.width,
        height: layout.height,
        pixelFormat: PixelFormat.RGBA,
        pixelDatatype: PixelDatatype.FLOAT,
        sampler: clampedSampler(false),
        flipY: false,
      });
      this.framebuffer = new Framebuffer({ context, colorTextures: [this.placedTexture], destroyAttachments: false });
      this.renderState = renderStateFromCache({ viewport: new BoundingRectangle(0, 0, layout.width, layout.height) });
      this.layoutBuilt = layout;
      this.invalidate();
    }
    const layout = this.layoutBuilt!;
    this.key.trailLength = layout.trailLength;
    const command = this.command;
    command.shaderProgram = this.programs.get(context, this.key);
    command.framebuffer = this.framebuffer;
    command.renderState = this.renderState;
    command.vertexArray = context.getViewportQuadVertexArray();
  }

  /** Measures placed positions from `center` from now on (the placement reruns if it moved). */
  setOrigin(center: Cartesian3): void {
    if (Cartesian3.equals(center, this.origin)) return;
    Cartesian3.clone(center, this.origin);
    encodePosition(center, this.originHigh, this.originLow);
  }

  /**
   * The placement command when an input changed since it last ran, else undefined.
   * `stateVersion`: ParticleTextures.stateVersion; `rampVersion`: changes with each colour-ramp upload.
   */
  commandIfStale(inputs: PlacementInputs, stateVersion: number, morphTime: number, rampVersion: number) {
    const now = this.now;
    now[0] = stateVersion;
    now[1] = morphTime;
    now[2] = rampVersion;
    now[3] = inputs.heightMap.x;
    now[4] = inputs.heightMap.y;
    now[5] = inputs.mapProjection.x;
    now[6] = inputs.mapProjection.y;
    now[7] = inputs.speedRangeMps.x;
    now[8] = inputs.speedRangeMps.y;
    now[9] = inputs.opacity;
    now[10] = this.origin.x;
    now[11] = this.origin.y;
    now[12] = this.origin.z;
    now[13] = inputs.headSlot;
    let same = true;
    for (let i = 0; i < INPUT_COUNT && same; i++) same = now[i] === this.seen[i];
    if (same) return undefined;
    this.seen.set(now);
    return this.command;
  }

  /** Forces the next {@link commandIfStale} to return the command (the textures it read are gone). */
  invalidate(): void {
    this.seen.fill(Number.NaN);
  }

  private freeTarget(): void {
    this.framebuffer?.destroy();
    this.placedTexture?.destroy();
    if (this.renderState !== undefined) releaseRenderState(this.renderState);
    this.framebuffer = undefined;
    this.placedTexture = undefined;
    this.renderState = undefined;
    this.layoutBuilt = undefined;
    this.command.framebuffer = undefined;
  }

  /** Frees the texture, framebuffer, render state and program. */
  destroy(): void {
    this.freeTarget();
    this.programs.destroy();
    this.command.shaderProgram = undefined;
  }
}
