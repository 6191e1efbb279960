import {
  BlendEquation,
  BlendFunction,
  BoundingRectangle,
  Cartesian2,
  Cartesian4,
  Color,
  ComponentDatatype,
  PrimitiveType,
} from "cesium";
import {
  Buffer,
  BufferUsage,
  ClearCommand,
  clampedSampler,
  createVertexArray,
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
  ClearCommand as ClearCommandType,
  Context,
  DrawCommand as DrawCommandType,
  Framebuffer as FramebufferType,
  RenderState as RenderStateType,
  Texture as TextureType,
  VertexArray,
} from "../cesium/types";
import densityCellChunk from "../../glsl/particles/densityCell.chunk.glsl";
import densityFrag from "../../glsl/particles/density.frag.glsl";
import densityVert from "../../glsl/particles/density.vert.glsl";
import { ProgramCache } from "../shaders/shaderKey";
import type { ParticleTextures } from "./ParticleTextures";

/** The density grid's side: cells × cells over the spawn rectangle. */
export const DENSITY_CELLS = 8;

/** Most particles counted per step: every n-th one beyond, so the pass costs the same at a million particles. */
export const DENSITY_SAMPLES = 16384;

/** Every how many particles one is counted: 1 up to {@link DENSITY_SAMPLES} particles. */
export function densitySampleStride(count: number): number {
  return Math.max(1, Math.ceil(count / DENSITY_SAMPLES));
}

/** The particles counted per step with that stride. */
export function densitySampleCount(count: number): number {
  return Math.ceil(count / densitySampleStride(count));
}

const DENSITY_SHADER_KEY = Object.freeze({});

function createDensityProgram(context: Context) {
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: new ShaderSource({
      sources: [densityCellChunk, densityVert],
      defines: [`DENSITY_CELLS ${DENSITY_CELLS}`],
    }),
    fragmentShaderSource: densityFrag,
    attributeLocations: { a_sample: 0 },
  });
}

/**
 * The density pass (glsl/particles/density.vert.glsl): before each step, how many particles each cell of a
 * {@link DENSITY_CELLS}² grid over the part of the domain in view holds, counted from at most
 * {@link DENSITY_SAMPLES} of them into a half-float texture that the update pass reads to shed particles where they
 * crowd (`densityRelaxationS`). A clear and one draw of points; 8 × 8 texels.
 */
export class DensityPass {
  private readonly clearCommand: ClearCommandType;
  private readonly drawCommand: DrawCommandType;
  /** The clear and the draw, in the order they run. */
  private readonly commands: readonly [ClearCommandType, DrawCommandType];
  private readonly programs = new ProgramCache(createDensityProgram);
  private countTexture: TextureType | undefined;
  private framebuffer: FramebufferType | undefined;
  private vertexArray: VertexArray | undefined;
  private renderState: RenderStateType | undefined;
  private textures: ParticleTextures | undefined;
  private stride = 1;

  /** `spawnRectDeg`: the update pass's spawn rectangle (west, south, east, north degrees), read when the pass runs. */
  constructor(owner: unknown, spawnRectDeg: Cartesian4) {
    this.clearCommand = new ClearCommand({ color: new Color(0, 0, 0, 0), owner });
    this.drawCommand = new DrawCommand({
      owner,
      primitiveType: PrimitiveType.POINTS,
      uniformMap: {
        u_position: () => this.textures?.stateRead.position,
        u_state: () => this.textures?.stateRead.state,
        u_textureWidth: () => this.textures?.width ?? 1,
        u_sampleStride: () => this.stride,
        u_spawnRectDeg: () => spawnRectDeg,
      },
    });
    this.commands = [this.clearCommand, this.drawCommand];
  }

  /** The per-cell counts of the last pass (undefined before the first). */
  get texture(): TextureType | undefined {
    return this.countTexture;
  }

  /**
   * For `count` particles, into `out`: x, a cell's even share of the counted particles; y, the count above which a
   * cell is crowded, the even share and twice its Poisson noise, so that chance alone sheds few particles.
   */
  static sharesInto(count: number, out: Cartesian2): Cartesian2 {
    const even = densitySampleCount(count) / (DENSITY_CELLS * DENSITY_CELLS);
    out.x = even;
    out.y = even + 2 * Math.sqrt(even);
    return out;
  }

  /**
   * The clear and the draw that count `count` particles of `textures` (the current state, read when they run), to
   * run before the step's update pass. Performance: allocates the 8 × 8 target, 64 KiB of vertices and the program
   * on first use only.
   */
  queue(context: Context, textures: ParticleTextures, count: number): readonly [ClearCommandType, DrawCommandType] {
    this.textures = textures;
    this.ensure(context);
    this.stride = densitySampleStride(count);
    const draw = this.drawCommand;
    draw.shaderProgram = this.programs.get(context, DENSITY_SHADER_KEY);
    draw.vertexArray = this.vertexArray;
    draw.renderState = this.renderState;
    draw.framebuffer = this.framebuffer;
    draw.count = densitySampleCount(count);
    this.clearCommand.framebuffer = this.framebuffer;
    return this.commands;
  }

  private ensure(context: Context): void {
    if (this.countTexture !== undefined) return;
    this.countTexture = new Texture({
      context,
      width: DENSITY_CELLS,
      height: DENSITY_CELLS,
      pixelFormat: PixelFormat.RGBA,
      pixelDatatype: PixelDatatype.HALF_FLOAT,
      sampler: clampedSampler(false),
      flipY: false,
    });
    this.framebuffer = new Framebuffer({ context, colorTextures: [this.countTexture], destroyAttachments: false });
    const vertices = Buffer.createVertexBuffer({
      context,
      typedArray: Float32Array.from({ length: DENSITY_SAMPLES }, (_, i) => i),
      usage: BufferUsage.STATIC_DRAW,
    });
    this.vertexArray = createVertexArray(context, [
      { index: 0, vertexBuffer: vertices, componentsPerAttribute: 1, componentDatatype: ComponentDatatype.FLOAT },
    ]);
    this.renderState = renderStateFromCache({
      viewport: new BoundingRectangle(0, 0, DENSITY_CELLS, DENSITY_CELLS),
      blending: {
        enabled: true,
        equationRgb: BlendEquation.ADD,
        equationAlpha: BlendEquation.ADD,
        functionSourceRgb: BlendFunction.ONE,
        functionSourceAlpha: BlendFunction.ONE,
        functionDestinationRgb: BlendFunction.ONE,
        functionDestinationAlpha: BlendFunction.ONE,
      },
    });
  }

  /** Drops the state textures before they are destroyed. */
  forgetTextures(): void {
    this.textures = undefined;
  }

  /** Frees the target, vertex array (and its buffer), render state and program. */
  destroy(): void {
    this.framebuffer?.destroy();
    this.countTexture?.destroy();
    this.vertexArray?.destroy();
    if (this.renderState !== undefined) releaseRenderState(this.renderState);
    this.programs.destroy();
    this.framebuffer = undefined;
    this.countTexture = undefined;
    this.vertexArray = undefined;
    this.renderState = undefined;
    this.textures = undefined;
  }
}
