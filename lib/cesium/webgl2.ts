import { DeveloperError } from "cesium";
import type { Context } from "./private";

/**
 * The message shown wherever WebGL2 is missing: the primitives need 3D
 * textures and GLSL 300, which WebGL1 does not have.
 */
export const WEBGL2_REQUIRED_MESSAGE =
  "cesium-typhoon needs WebGL2 (3D textures and GLSL ES 3.00). This browser or GPU gave Cesium a WebGL1 context. " +
  "Use a current Chrome, Edge, Firefox or Safari 15+, and do not pass `contextOptions.requestWebgl1: true` to the Viewer.";

/** Throws a DeveloperError naming `who` when `context` is not WebGL2. */
export function assertWebGL2(context: Context, who: string): void {
  if (!context.webgl2) {
    throw new DeveloperError(`${who}: ${WEBGL2_REQUIRED_MESSAGE}`);
  }
}

/** True when the page can create a WebGL2 context at all (for pages that want to warn before building a Viewer). */
export function isWebGL2Available(): boolean {
  if (typeof document === "undefined") return false;
  const canvas = document.createElement("canvas");
  const gl = canvas.getContext("webgl2");
  const available = gl !== null;
  gl?.getExtension("WEBGL_lose_context")?.loseContext();
  return available;
}
