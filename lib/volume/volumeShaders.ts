/**
 * The volume's shader programs: which `#define`s a frame needs (the shader key)
 * and building the programs from glsl/. Constants that mirror TypeScript
 * (interpolation codes, table sizes, the ellipsoid) are injected here so that
 * none is typed twice.
 */
import shellSource from "../../glsl/common/shell.glsl";
import edgesFragment from "../../glsl/volume/edges.frag.glsl";
import raymarchFragment from "../../glsl/volume/raymarch.frag.glsl";
import fullscreenVertex from "../../glsl/common/fullscreen.vert.glsl";
import fusionSource from "../../glsl/fusion/fusion.glsl";
import samplingSource from "../../glsl/volume/sampling.glsl";
import { ShaderProgram, ShaderSource } from "../cesium/renderer";
import type { Context } from "../cesium/types";
import { WGS84_RADII_M } from "./shellGeometry";
import {
  HEIGHT_TABLE_SIZE,
  INTERPOLATION_CODES,
  TRANSFER_FUNCTION_SIZE,
  type InterpolationMode,
} from "./volumeDefaults";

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
}

/** True when two keys ask for the same shader text (compared field by field: no string per frame). */
export function sameKey(a: RaymarchShaderKey, b: RaymarchShaderKey): boolean {
  return (
    a.interpolation === b.interpolation &&
    a.silhouette === b.silhouette &&
    a.logDepth === b.logDepth &&
    a.fusion === b.fusion
  );
}

/** The upper-case define name of a mode: "trilinear-manual" → "TRILINEAR_MANUAL". */
function defineName(mode: InterpolationMode): string {
  return `INTERPOLATION_${mode.toUpperCase().replace("-", "_")}`;
}

/** Every define of the ray-march fragment shader for `key`. */
export function raymarchDefines(key: RaymarchShaderKey): string[] {
  const { a, b } = WGS84_RADII_M;
  const defines = (Object.keys(INTERPOLATION_CODES) as InterpolationMode[]).map(
    (mode) => `${defineName(mode)} ${INTERPOLATION_CODES[mode]}`,
  );
  defines.push(
    `INTERPOLATION ${defineName(key.interpolation)}`,
    `HEIGHT_TABLE_SIZE ${HEIGHT_TABLE_SIZE}`,
    `TRANSFER_FUNCTION_SIZE ${TRANSFER_FUNCTION_SIZE}`,
    `ELLIPSOID_A ${a.toFixed(6)}`,
    `ELLIPSOID_B ${b.toFixed(6)}`,
    `ELLIPSOID_E2 ${(1 - (b * b) / (a * a)).toPrecision(17)}`,
    `ELLIPSOID_EP2 ${((a * a) / (b * b) - 1).toPrecision(17)}`,
  );
  if (key.silhouette) defines.push("SILHOUETTE");
  if (key.fusion !== "off") defines.push("FUSION");
  if (key.fusion === "fused-edges") defines.push("FUSION_EDGES");
  // Read log depth from the globe depth texture without Cesium deriving a log-depth-writing shader (as voxels do).
  if (key.logDepth) defines.push("LOG_DEPTH_READ_ONLY");
  return defines;
}

/** The ray-march fragment shader's text with its chunks in place. */
export function raymarchFragmentText(): string {
  return raymarchFragment
    .replace("#include_shell", shellSource)
    .replace("#include_sampling", samplingSource)
    .replace("#include_fusion", fusionSource);
}

const ATTRIBUTE_LOCATIONS = { position: 0 };

/**
 * The ray-march program for `key`, from Cesium's shader cache (destroy() releases the cache's reference).
 * Performance: compiles and links on a new key (tens of ms); a cache hit costs nothing.
 */
export function createRaymarchProgram(context: Context, key: RaymarchShaderKey) {
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: new ShaderSource({ sources: [fullscreenVertex] }),
    fragmentShaderSource: new ShaderSource({ sources: [raymarchFragmentText()], defines: raymarchDefines(key) }),
    attributeLocations: ATTRIBUTE_LOCATIONS,
  });
}

/** The edge-enhancement program; `fused`: it finds edges on the volume's own opacity (the image holds particles). */
export function createEdgesProgram(context: Context, logDepth: boolean, fused: boolean) {
  const defines = logDepth ? ["LOG_DEPTH_READ_ONLY"] : [];
  if (fused) defines.push("FUSION");
  return ShaderProgram.fromCache({
    context,
    vertexShaderSource: new ShaderSource({ sources: [fullscreenVertex] }),
    fragmentShaderSource: new ShaderSource({
      sources: [edgesFragment],
      defines,
    }),
    attributeLocations: ATTRIBUTE_LOCATIONS,
  });
}
