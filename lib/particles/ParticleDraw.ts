import {
  BlendingState,
  BoundingSphere,
  Cartesian2,
  Cartesian3,
  ComponentDatatype,
  DepthFunction,
  PixelDatatype,
  PixelFormat,
  PrimitiveType,
} from "cesium";
import {
  Buffer,
  BufferUsage,
  clampedSampler,
  createVertexArray,
  DrawCommand,
  Pass,
  releaseRenderState,
  renderStateFromCache,
  ShaderProgram,
  ShaderSource,
  Texture,
} from "../cesium/renderer";
import type {
  Context,
  DrawCommand as DrawCommandType,
  RenderState as RenderStateType,
  Texture as TextureType,
  VertexArray,
} from "../cesium/types";
import type { VolumeBounds } from "../field/fieldTypes";
import depthPackingChunk from "../../glsl/common/depthPacking.chunk.glsl";
import drawFrag from "../../glsl/particles/draw.frag.glsl";
import drawVert from "../../glsl/particles/draw.vert.glsl";
import { ellipsoidDefines } from "../shaders/ellipsoid";
import { ProgramCache } from "../shaders/shaderKey";
import { RAMP_TEXELS, rampToRgba } from "./colorRamp";
import type { SpeedColorStop } from "./particleOptions";
import type { ParticleTextures } from "./ParticleTextures";

/** Quads per trail segment with Bézier smoothing on. */
export const SMOOTH_SUBDIVISIONS = 4;

/** Two triangles of a quad: (end 0/1, side −1/+1) per vertex. */
const QUAD_CORNERS = [0, -1, 1, -1, 1, 1, 0, -1, 1, 1, 0, 1];

/** The corners of `quads` quads in a row: one instance, one particle's head and trail pieces. */
function cornersOf(quads: number): Float32Array {
  const corners = new Float32Array(quads * QUAD_CORNERS.length);
  for (let q = 0; q < quads; q++) corners.set(QUAD_CORNERS, q * QUAD_CORNERS.length);
  return corners;
}

/** What changes the draw shader's text. */
interface DrawShaderKey {
  /** Points stored per particle. */
  trailLength: number;
  /** Bézier-smoothed trails ({@link SMOOTH_SUBDIVISIONS} quads per segment) or straight ones. */
  smooth: boolean;
  /** The scene's logarithmic depth buffer: the draw writes log depth itself. */
  logDepth: boolean;
}

/** The draw program for `key`: the vertex stage places the quads, the fragment stage packs depth for fusion. */
function createDrawProgram(context: Context, key: DrawShaderKey) {
  const vertexDefines = [
    `TRAIL_LENGTH ${key.trailLength}`,
    `SUBDIVISIONS ${key.smooth ? SMOOTH_SUBDIVISIONS : 1}`,
    ...ellipsoidDefines(),
  ];
  if (key.smooth) vertexDefines.push("SMOOTH_TRAILS");
  const depthDefines = key.logDepth ? ["LOG_DEPTH"] : [];
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: new ShaderSource({ sources: [drawVert], defines: [...vertexDefines, ...depthDefines] }),
    fragmentShaderSource: new ShaderSource({ sources: [depthPackingChunk, drawFrag], defines: depthDefines }),
    attributeLocations: { a_corner: 0 },
  });
}

/** The draw pass's uniform values, set by the primitive. */
export class DrawParameters {
  widthPx = 1;
  headLengthPx = 3;
  opacity = 1;
  /** Drawn height = x · data height + y (the volume's mapping). */
  readonly heightMap = new Cartesian2(1, 0);
  headSlot = 0;
  readonly speedRangeMps = new Cartesian2(0, 1);
}

/**
 * The particles' one draw (heads and trails in one instanced DrawCommand, an instance per particle). The fusion
 * step (lib/fusion/) runs it into the shared framebuffer, depth-tested against the scene's depth and writing its
 * own, premultiplied.
 */
export class ParticleDraw {
  readonly params = new DrawParameters();
  readonly command: DrawCommandType;
  private readonly programs = new ProgramCache(createDrawProgram);
  private readonly key: DrawShaderKey = { trailLength: 0, smooth: false, logDepth: false };
  private builtQuads = 0;
  private vertexArray: VertexArray | undefined;
  private rampTexture: TextureType | undefined;
  private readonly rampTexels = new Uint8Array(RAMP_TEXELS * 4);
  private renderState: RenderStateType | undefined;
  private textures: ParticleTextures | undefined;
  /** Bounds of every drawn particle position (the fusion step's culling uses it). */
  readonly boundingSphere = new BoundingSphere();
  private boundsSeen: VolumeBounds | undefined;
  private readonly heightMapSeen = new Cartesian2(Number.NaN, Number.NaN);

  constructor(owner: unknown) {
    const p = this.params;
    const t = () => this.textures;
    this.command = new DrawCommand({
      owner,
      // Run by the fusion step, not binned by Cesium; the pass only names where it belongs.
      pass: Pass.OPAQUE,
      primitiveType: PrimitiveType.TRIANGLES,
      boundingVolume: this.boundingSphere,
      cull: true,
      uniformMap: {
        u_position: () => t()?.stateRead.position,
        u_velocity: () => t()?.stateRead.velocity,
        u_state: () => t()?.stateRead.state,
        u_trail: () => t()?.trail,
        u_colorRamp: () => this.rampTexture,
        u_speedRangeMps: () => p.speedRangeMps,
        u_textureWidth: () => t()?.width ?? 1,
        u_textureHeight: () => t()?.height ?? 1,
        u_headSlot: () => p.headSlot,
        u_widthPx: () => p.widthPx,
        u_headLengthPx: () => p.headLengthPx,
        u_opacity: () => p.opacity,
        u_heightMap: () => p.heightMap,
      },
    });
  }

  /** Uploads a new colour ramp (RAMP_TEXELS texels). Performance: one 1 KiB upload; no new texture. */
  setColorRamp(context: Context, stops: readonly SpeedColorStop[]): void {
    const { minimumMps, maximumMps } = rampToRgba(stops, this.rampTexels);
    this.params.speedRangeMps.x = minimumMps;
    this.params.speedRangeMps.y = maximumMps;
    const source = { width: RAMP_TEXELS, height: 1, arrayBufferView: this.rampTexels };
    if (this.rampTexture === undefined) {
      this.rampTexture = new Texture({
        context,
        width: RAMP_TEXELS,
        height: 1,
        pixelFormat: PixelFormat.RGBA,
        pixelDatatype: PixelDatatype.UNSIGNED_BYTE,
        sampler: clampedSampler(true),
        flipY: false,
        source,
      });
    } else {
      this.rampTexture.copyFrom({ source });
    }
  }

  /**
   * Makes the command ready to draw `count` particles from `textures`. Performance: compiles the draw shader
   * only when the trail length, smoothing or log depth changed; otherwise sets a few fields.
   */
  prepare(
    context: Context,
    textures: ParticleTextures,
    count: number,
    smooth: boolean,
    logDepth: boolean,
    bounds: VolumeBounds,
  ): void {
    this.textures = textures;
    const key = this.key;
    key.trailLength = textures.trailLength;
    key.smooth = smooth;
    key.logDepth = logDepth;
    const program = this.programs.get(context, key);
    const subdivisions = smooth ? SMOOTH_SUBDIVISIONS : 1;
    const quads = 1 + textures.trailLength * subdivisions;
    if (this.vertexArray === undefined || quads !== this.builtQuads) {
      this.vertexArray?.destroy();
      const corners = Buffer.createVertexBuffer({
        context,
        typedArray: cornersOf(quads),
        usage: BufferUsage.STATIC_DRAW,
      });
      this.vertexArray = createVertexArray(context, [
        { index: 0, vertexBuffer: corners, componentsPerAttribute: 2, componentDatatype: ComponentDatatype.FLOAT },
      ]);
      this.builtQuads = quads;
    }
    this.renderState ??= renderStateFromCache({
      depthTest: { enabled: true, func: DepthFunction.LESS },
      depthMask: true,
      blending: BlendingState.PRE_MULTIPLIED_ALPHA_BLEND,
    });
    this.updateBoundingSphere(bounds);
    const command = this.command;
    command.shaderProgram = program;
    command.vertexArray = this.vertexArray;
    command.renderState = this.renderState;
    command.instanceCount = count;
  }

  private updateBoundingSphere(bounds: VolumeBounds): void {
    const map = this.params.heightMap;
    if (bounds === this.boundsSeen && Cartesian2.equals(map, this.heightMapSeen)) return;
    this.boundsSeen = bounds;
    Cartesian2.clone(map, this.heightMapSeen);
    const points: Cartesian3[] = [];
    for (const lon of [bounds.west, (bounds.west + bounds.east) / 2, bounds.east]) {
      for (const lat of [bounds.south, (bounds.south + bounds.north) / 2, bounds.north]) {
        for (const h of [bounds.minimumHeightM, bounds.maximumHeightM]) {
          points.push(Cartesian3.fromDegrees(lon, lat, h * map.x + map.y));
        }
      }
    }
    BoundingSphere.fromPoints(points, this.boundingSphere);
  }

  /** Forgets the textures before they are destroyed. */
  forgetTextures(): void {
    this.textures = undefined;
  }

  /** Frees the program, vertex array, buffer, ramp texture and render state. */
  destroy(): void {
    this.programs.destroy();
    // The vertex array destroys its buffer (Cesium's vertexArrayDestroyable).
    this.vertexArray?.destroy();
    this.rampTexture?.destroy();
    if (this.renderState !== undefined) releaseRenderState(this.renderState);
    this.vertexArray = undefined;
    this.rampTexture = undefined;
    this.renderState = undefined;
    this.textures = undefined;
  }
}
