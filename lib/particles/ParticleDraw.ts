import {
  BlendingState,
  BoundingSphere,
  Cartesian2,
  Cartesian3,
  ComponentDatatype,
  DepthFunction,
  IndexDatatype,
  Intersect,
  PixelDatatype,
  PixelFormat,
  OrientedBoundingBox,
  PrimitiveType,
  SceneMode,
  type MapProjection,
} from "cesium";
import {
  boundingVolumeInSceneMode,
  mapBoxOf,
  mapProjectionUniform,
  type ModeBoundingVolume,
} from "../geometry/sceneModeBounds";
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
  FrameState,
  RenderState as RenderStateType,
  Texture as TextureType,
  VertexArray,
} from "../cesium/types";
import type { VolumeBounds } from "../field/fieldTypes";
import depthPackingChunk from "../../glsl/common/depthPacking.chunk.glsl";
import colorChunk from "../../glsl/particles/color.chunk.glsl";
import drawFrag from "../../glsl/particles/draw.frag.glsl";
import headsVert from "../../glsl/particles/heads.vert.glsl";
import particleChunk from "../../glsl/particles/particle.chunk.glsl";
import placementChunk from "../../glsl/particles/placement.chunk.glsl";
import positionChunk from "../../glsl/particles/position.chunk.glsl";
import ribbonVert from "../../glsl/particles/ribbon.vert.glsl";
import { ellipsoidDefines } from "../shaders/ellipsoid";
import { ProgramCache } from "../shaders/shaderKey";
import { lifeFadeDefine, RAMP_TEXELS, rampToRgba } from "./colorRamp";
import type { ParticleTrailStyle, SpeedColorStop } from "./particleOptions";
import type { ParticleTextures } from "./ParticleTextures";
import { placementDefines, RibbonPlacement } from "./RibbonPlacement";
import { drawnSegments } from "./trailDetail";

/** Strip points per trail segment with Bézier smoothing on. */
export const SMOOTH_SUBDIVISIONS = 4;

/**
 * Vertices of one particle's triangle strip: the head's tip, then two per strip point (the particle and
 * `subdivisions` points per drawn segment, a segment joining every `stride`-th stored trail point).
 */
export function ribbonVertexCount(trailLength: number, subdivisions: number, stride = 1): number {
  return 1 + 2 * (1 + drawnSegments(trailLength, stride) * subdivisions);
}

/** Most particles per instance: SwiftShader's cost per instance is then a small share of the draw. */
const MAXIMUM_BATCH_PARTICLES = 1024;

/** Vertex indices of a batch are 16-bit. */
const INDEX_LIMIT = 1 << 16;

/** Particles per instance for `particleVertices` vertices each: as many as 16-bit indices reach, at most 1,024. */
export function batchParticles(particleVertices: number): number {
  return Math.min(MAXIMUM_BATCH_PARTICLES, Math.floor(INDEX_LIMIT / particleVertices));
}

/** One batch's vertices: the index of each in the batch (particle × particleVertices + vertex), one float each. */
function batchVertices(count: number): Float32Array {
  return Float32Array.from({ length: count }, (_, i) => i);
}

/**
 * One batch's triangles: each particle's strip (vertex k, k + 1, k + 2) as indexed triangles, so that every vertex
 * is shaded once through the vertex cache and no triangle joins two particles. (Measured on SwiftShader: strips
 * joined by repeated vertices took 1.2–1.8 times as long at 4,096 and 16,384 particles, and primitive restart 2.2
 * times as long as those; docs/performance.md.)
 */
export function batchTriangleIndices(particles: number, particleVertices: number): Uint16Array {
  const triangles = particleVertices - 2;
  const indices = new Uint16Array(particles * triangles * 3);
  let n = 0;
  for (let particle = 0; particle < particles; particle++) {
    const first = particle * particleVertices;
    for (let k = 0; k < triangles; k++) {
      indices[n++] = first + k;
      indices[n++] = first + k + 1;
      indices[n++] = first + k + 2;
    }
  }
  return indices;
}

/** Vertices per particle for a style: the ribbon's strip, or a head's one point. */
function particleVerticesOf(key: DrawShaderKey): number {
  if (key.style === "head") return 1;
  return ribbonVertexCount(key.trailLength, key.smooth ? SMOOTH_SUBDIVISIONS : 1, key.pointStride);
}

/** What changes the draw shader's text. */
interface DrawShaderKey {
  /** Ribbons (head and trail) or heads alone. */
  style: ParticleTrailStyle;
  /** Points stored per particle. */
  trailLength: number;
  /** Every how many stored points the ribbon draws one (lib/particles/trailDetail.ts); 1 for heads. */
  pointStride: number;
  /** Bézier-smoothed trails ({@link SMOOTH_SUBDIVISIONS} strip points per segment) or straight ones. */
  smooth: boolean;
  /** The scene's logarithmic depth buffer: the draw writes log depth itself. */
  logDepth: boolean;
}

/**
 * The draw program for `key`: the vertex stage places the strip (from the placement texture) or the sprite (from
 * the state textures), the fragment stage packs depth for fusion.
 */
function createDrawProgram(context: Context, key: DrawShaderKey) {
  const depthDefines = key.logDepth ? ["LOG_DEPTH"] : [];
  const heads = key.style === "head";
  const particleVertices = particleVerticesOf(key);
  const vertexDefines = [
    ...depthDefines,
    `PARTICLE_VERTICES ${particleVertices}`,
    `BATCH_PARTICLES ${batchParticles(particleVertices)}`,
  ];
  if (heads) {
    vertexDefines.push(...ellipsoidDefines(), lifeFadeDefine());
  } else {
    vertexDefines.push(
      ...placementDefines(key.trailLength),
      `SUBDIVISIONS ${key.smooth ? SMOOTH_SUBDIVISIONS : 1}`,
      `POINT_STRIDE ${key.pointStride}`,
      `DRAWN_SEGMENTS ${drawnSegments(key.trailLength, key.pointStride)}`,
    );
    if (key.smooth) vertexDefines.push("SMOOTH_TRAILS");
  }
  const fragmentDefines = heads ? [...depthDefines, "POINT_HEADS"] : depthDefines;
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: new ShaderSource({
      sources: heads
        ? [positionChunk, colorChunk, particleChunk, headsVert]
        : [placementChunk, particleChunk, ribbonVert],
      defines: vertexDefines,
    }),
    fragmentShaderSource: new ShaderSource({ sources: [depthPackingChunk, drawFrag], defines: fragmentDefines }),
    attributeLocations: { a_batchVertex: 0 },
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
  /** The scene's map projection: (1 for Web Mercator else 0, semi-major axis m), see sceneModeBounds.ts. */
  readonly mapProjection = new Cartesian2(0, 6378137);
}

/**
 * The particles' one draw: an instanced DrawCommand, an instance per particle, drawing a triangle strip (head and
 * trail, `trailStyle: "ribbon"`) or a point sprite (the head alone, `"head"`). The fusion step (lib/fusion/) runs
 * it into the shared framebuffer, depth-tested against the scene's depth and writing its own, premultiplied.
 */
export class ParticleDraw {
  readonly params = new DrawParameters();
  readonly command: DrawCommandType;
  private readonly programs = new ProgramCache(createDrawProgram);
  private readonly key: DrawShaderKey = {
    style: "ribbon",
    trailLength: 0,
    pointStride: 1,
    smooth: false,
    logDepth: false,
  };
  /** The ribbon's placement pass; made for the first ribbon, freed when the style changes to heads. */
  private placement: RibbonPlacement | undefined;
  /** Counts colour-ramp uploads (the placement writes colours). */
  private rampVersion = 0;
  private builtParticleVertices = 0;
  private vertexArray: VertexArray | undefined;
  private rampTexture: TextureType | undefined;
  private readonly rampTexels = new Uint8Array(RAMP_TEXELS * 4);
  private renderState: RenderStateType | undefined;
  private textures: ParticleTextures | undefined;
  private particleCount = 0;
  /** Bounds of every drawn particle position on the globe (ECEF), on the map (2D, Columbus view), and both (morphs). */
  private readonly globeSphere = new BoundingSphere();
  private readonly mapBox = new OrientedBoundingBox();
  private readonly morphSphere = new BoundingSphere();
  /** Those of the scene mode drawn in (the fusion step culls and bins by it). */
  boundingVolume: ModeBoundingVolume = this.globeSphere;
  private projectionSeen: MapProjection | undefined;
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
      boundingVolume: this.globeSphere,
      cull: true,
      uniformMap: {
        u_position: () => t()?.stateRead.position,
        u_velocity: () => t()?.stateRead.velocity,
        u_state: () => t()?.stateRead.state,
        u_placed: () => this.placement?.texture,
        u_originHigh: () => this.placement?.originHigh,
        u_originLow: () => this.placement?.originLow,
        u_colorRamp: () => this.rampTexture,
        u_speedRangeMps: () => p.speedRangeMps,
        u_textureWidth: () => t()?.width ?? 1,
        u_particleCount: () => this.particleCount,
        u_textureHeight: () => t()?.height ?? 1,
        u_widthPx: () => p.widthPx,
        u_headLengthPx: () => p.headLengthPx,
        u_opacity: () => p.opacity,
        u_heightMap: () => p.heightMap,
        u_mapProjection: () => p.mapProjection,
      },
    });
  }

  /** Uploads a new colour ramp (RAMP_TEXELS texels). Performance: one 1 KiB upload; no new texture. */
  setColorRamp(context: Context, stops: readonly SpeedColorStop[]): void {
    const { minimumMps, maximumMps } = rampToRgba(stops, this.rampTexels);
    this.params.speedRangeMps.x = minimumMps;
    this.params.speedRangeMps.y = maximumMps;
    this.rampVersion++;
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
   * Makes the command ready to draw `count` particles from `textures` in `style` (ribbons drawing every
   * `pointStride`-th stored point), and returns the ribbon's
   * placement pass when it must run first this frame (undefined otherwise: heads, nothing changed since it last
   * ran, or the particles outside the view in 3D, where it runs once they are back).
   * Performance: compiles the draw shader only when the style, trail length, stride, smoothing or log depth changed;
   * otherwise sets a few fields and compares the placement's inputs.
   */
  prepare(
    frameState: FrameState,
    textures: ParticleTextures,
    count: number,
    style: ParticleTrailStyle,
    smooth: boolean,
    pointStride: number,
    bounds: VolumeBounds,
  ): DrawCommandType | undefined {
    const { context, mode, mapProjection } = frameState;
    this.textures = textures;
    const heads = style === "head";
    if (heads) this.releasePlacement();
    const placement = heads ? undefined : this.ensurePlacement(context, textures);
    const key = this.key;
    key.style = style;
    key.trailLength = textures.trailLength;
    key.pointStride = heads ? 1 : pointStride;
    key.smooth = smooth;
    key.logDepth = frameState.useLogDepth;
    const program = this.programs.get(context, key);
    const particleVertices = particleVerticesOf(key);
    if (this.vertexArray === undefined || particleVertices !== this.builtParticleVertices) {
      this.vertexArray?.destroy();
      const batch = batchParticles(particleVertices);
      const vertices = Buffer.createVertexBuffer({
        context,
        typedArray: batchVertices(batch * particleVertices),
        usage: BufferUsage.STATIC_DRAW,
      });
      const indices = heads
        ? undefined
        : Buffer.createIndexBuffer({
            context,
            typedArray: batchTriangleIndices(batch, particleVertices),
            usage: BufferUsage.STATIC_DRAW,
            indexDatatype: IndexDatatype.UNSIGNED_SHORT,
          });
      this.vertexArray = createVertexArray(
        context,
        [{ index: 0, vertexBuffer: vertices, componentsPerAttribute: 1, componentDatatype: ComponentDatatype.FLOAT }],
        indices,
      );
      this.builtParticleVertices = particleVertices;
    }
    this.particleCount = count;
    this.renderState ??= renderStateFromCache({
      depthTest: { enabled: true, func: DepthFunction.LESS },
      depthMask: true,
      blending: BlendingState.PRE_MULTIPLIED_ALPHA_BLEND,
    });
    this.updateSpheres(bounds, mapProjection);
    this.boundingVolume = boundingVolumeInSceneMode(this.globeSphere, this.mapBox, mode, this.morphSphere);
    mapProjectionUniform(mapProjection, this.params.mapProjection);
    const command = this.command;
    command.boundingVolume = this.boundingVolume;
    command.primitiveType = heads ? PrimitiveType.POINTS : PrimitiveType.TRIANGLES;
    command.shaderProgram = program;
    command.vertexArray = this.vertexArray;
    command.renderState = this.renderState;
    command.instanceCount = Math.ceil(count / batchParticles(particleVertices));
    if (placement === undefined) return undefined;
    placement.setOrigin(this.boundingVolume.center);
    // Out of view on the globe the placement waits (its inputs stay unseen); in 2D a second viewport may show
    // what the camera's own culling volume does not, so there it always runs.
    const outOfView =
      mode === SceneMode.SCENE3D &&
      frameState.cullingVolume.computeVisibility(this.boundingVolume) === Intersect.OUTSIDE;
    if (outOfView) return undefined;
    return placement.commandIfStale(this.params, textures.stateVersion, frameState.morphTime, this.rampVersion);
  }

  /** The placement for `textures`, made on first use. */
  private ensurePlacement(context: Context, textures: ParticleTextures): RibbonPlacement {
    this.placement ??= new RibbonPlacement(
      this.command.owner,
      this.params,
      () => this.textures,
      () => this.rampTexture,
    );
    this.placement.ensure(context, textures);
    return this.placement;
  }

  private updateSpheres(bounds: VolumeBounds, projection: MapProjection): void {
    const map = this.params.heightMap;
    const same = bounds === this.boundsSeen && Cartesian2.equals(map, this.heightMapSeen);
    if (same && projection === this.projectionSeen) return;
    this.boundsSeen = bounds;
    this.projectionSeen = projection;
    Cartesian2.clone(map, this.heightMapSeen);
    const points: Cartesian3[] = [];
    for (const lon of [bounds.west, (bounds.west + bounds.east) / 2, bounds.east]) {
      for (const lat of [bounds.south, (bounds.south + bounds.north) / 2, bounds.north]) {
        for (const h of [bounds.minimumHeightM, bounds.maximumHeightM]) {
          points.push(Cartesian3.fromDegrees(lon, lat, h * map.x + map.y));
        }
      }
    }
    BoundingSphere.fromPoints(points, this.globeSphere);
    const drawn = {
      ...bounds,
      minimumHeightM: bounds.minimumHeightM * map.x + map.y,
      maximumHeightM: bounds.maximumHeightM * map.x + map.y,
    };
    mapBoxOf(drawn, projection, this.mapBox);
  }

  /** Forgets the textures before they are destroyed (the placement runs again for the next ones). */
  forgetTextures(): void {
    this.textures = undefined;
    this.placement?.invalidate();
  }

  /** Frees the ribbon's placement (after a change to heads: 16 bytes per particle per block). */
  releasePlacement(): void {
    this.placement?.destroy();
    this.placement = undefined;
  }

  /** Frees the program, vertex array, buffers, ramp texture and render state. */
  destroy(): void {
    this.programs.destroy();
    this.releasePlacement();
    // The vertex array destroys its buffers (Cesium's vertexArrayDestroyable).
    this.vertexArray?.destroy();
    this.rampTexture?.destroy();
    if (this.renderState !== undefined) releaseRenderState(this.renderState);
    this.vertexArray = undefined;
    this.rampTexture = undefined;
    this.renderState = undefined;
    this.textures = undefined;
  }
}
