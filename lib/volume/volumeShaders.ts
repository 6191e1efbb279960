/**
 * The volume's shader programs: which `#define`s a frame needs (the shader keys) and building the programs from
 * glsl/. Constants that mirror TypeScript (interpolation codes, table sizes, the ellipsoid) are injected here so
 * that none is typed twice; chunks are joined by Cesium's ShaderSource `sources` list, in dependency order.
 */
import bricksChunk from "../../glsl/common/bricks.chunk.glsl";
import depthPackingChunk from "../../glsl/common/depthPacking.chunk.glsl";
import shellChunk from "../../glsl/common/shell.chunk.glsl";
import stormMotionChunk from "../../glsl/common/stormMotion.chunk.glsl";
import fusionChunk from "../../glsl/fusion/fusion.chunk.glsl";
import edgesFragment from "../../glsl/volume/edges.frag.glsl";
import emptySpaceChunk from "../../glsl/volume/emptySpace.chunk.glsl";
import raymarchFragment from "../../glsl/volume/raymarch.frag.glsl";
import samplingChunk from "../../glsl/volume/sampling.chunk.glsl";
import { ShaderProgram, ShaderSource } from "../cesium/renderer";
import type { Context } from "../cesium/types";
import { ellipsoidDefines } from "../shaders/ellipsoid";
import { FULLSCREEN_ATTRIBUTES, FULLSCREEN_VERTEX_SHADER } from "../shaders/fullscreen";
import { ProgramCache } from "../shaders/shaderKey";
import { BRICK_COLUMNS, BRICK_PITCH } from "../field/brickLayout";
import { CELL_TEXELS } from "../field/cellRanges";
import { HEIGHT_TABLE_SIZE, INTERPOLATION_CODES, TRANSFER_FUNCTION_SIZE, type InterpolationMode } from "./volumeTypes";

/** What changes the ray-march shader's text. */
export interface RaymarchShaderKey {
  /** The mode the shader runs ("trilinear" on textures the GPU cannot filter runs "trilinear-manual"). */
  interpolation: InterpolationMode;
  silhouette: boolean;
  logDepth: boolean;
  /**
   * "off": unfused. "fused": stop at the scene's depth, march only this frustum's slab and composite the nearest
   * particle in. "fused-edges": as "fused", and also write the volume's own opacity for the edge pass.
   */
  fusion: "off" | "fused" | "fused-edges";
  /** The pair blends along the storm's track ("motion" blending with a track): each step read at a shifted point. */
  stormMotion: boolean;
  /** Empty-space skipping (not in "hybrid" mode, whose anchors carry on from sample to sample). */
  emptySpace: boolean;
}

/** What changes the edge pass's shader text. */
export interface EdgesShaderKey {
  logDepth: boolean;
  /** The image holds particles too: find edges on the volume's own opacity (the ray march's attachment 1). */
  fused: boolean;
}

/** The upper-case define name of a mode: "trilinear-manual" → "TRILINEAR_MANUAL". */
function defineName(mode: InterpolationMode): string {
  return `INTERPOLATION_${mode.toUpperCase().replace("-", "_")}`;
}

/** Every define of the ray-march fragment shader for `key`. */
export function raymarchDefines(key: RaymarchShaderKey): string[] {
  const defines = (Object.keys(INTERPOLATION_CODES) as InterpolationMode[]).map(
    (mode) => `${defineName(mode)} ${INTERPOLATION_CODES[mode]}`,
  );
  defines.push(
    `INTERPOLATION ${defineName(key.interpolation)}`,
    `HEIGHT_TABLE_SIZE ${HEIGHT_TABLE_SIZE}`,
    `TRANSFER_FUNCTION_SIZE ${TRANSFER_FUNCTION_SIZE}`,
    `BRICK_COLUMNS ${BRICK_COLUMNS}`,
    `BRICK_PITCH ${BRICK_PITCH}`,
    ...ellipsoidDefines(),
  );
  if (key.silhouette) defines.push("SILHOUETTE");
  if (key.fusion !== "off") defines.push("FUSION");
  if (key.fusion === "fused-edges") defines.push("FUSION_EDGES");
  if (key.stormMotion) defines.push("STORM_MOTION");
  if (key.emptySpace)
    defines.push("EMPTY_SPACE", `CELL_TEXELS vec3(${CELL_TEXELS.map((n) => n.toFixed(1)).join(", ")})`);
  // Read log depth from the globe depth texture without Cesium deriving a log-depth-writing shader (as voxels do).
  if (key.logDepth) defines.push("LOG_DEPTH_READ_ONLY");
  return defines;
}

/** The ray-march fragment shader's sources for `key`: each chunk after what it needs, the pass last. */
function raymarchSources(key: RaymarchShaderKey): string[] {
  const fusion = key.fusion === "off" ? [] : [depthPackingChunk, fusionChunk];
  const motion = key.stormMotion ? [stormMotionChunk] : [];
  const emptySpace = key.emptySpace ? [emptySpaceChunk] : [];
  return [shellChunk, ...motion, bricksChunk, samplingChunk, ...emptySpace, ...fusion, raymarchFragment];
}

/**
 * The ray-march program for `key`, from Cesium's shader cache (destroy() releases the cache's reference).
 * Performance: compiles and links on a new key (tens of ms); a cache hit costs nothing.
 */
function createRaymarchProgram(context: Context, key: RaymarchShaderKey) {
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: new ShaderSource({ sources: [FULLSCREEN_VERTEX_SHADER] }),
    fragmentShaderSource: new ShaderSource({ sources: raymarchSources(key), defines: raymarchDefines(key) }),
    attributeLocations: FULLSCREEN_ATTRIBUTES,
  });
}

/** The edge-enhancement program for `key`. */
function createEdgesProgram(context: Context, key: EdgesShaderKey) {
  const defines = key.logDepth ? ["LOG_DEPTH_READ_ONLY"] : [];
  if (key.fused) defines.push("FUSION");
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: new ShaderSource({ sources: [FULLSCREEN_VERTEX_SHADER] }),
    fragmentShaderSource: new ShaderSource({ sources: [edgesFragment], defines }),
    attributeLocations: FULLSCREEN_ATTRIBUTES,
  });
}

/** The ray-march program, rebuilt only when its {@link RaymarchShaderKey} changes. */
export function raymarchPrograms(): ProgramCache<RaymarchShaderKey> {
  return new ProgramCache(createRaymarchProgram);
}

/** The edge pass's program, rebuilt only when its {@link EdgesShaderKey} changes. */
export function edgesPrograms(): ProgramCache<EdgesShaderKey> {
  return new ProgramCache(createEdgesProgram);
}
