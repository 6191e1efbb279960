/**
 * What the page must have: WebGL2 (3D textures, GLSL ES 3.00) and a CesiumJS at least MINIMUM_CESIUM_VERSION,
 * checked once per context (assertCapabilities).
 */
import { DeveloperError, RuntimeError } from "cesium";
import { privateCesium, Texture3D } from "./renderer";
import type { Context } from "./types";

/**
 * The oldest CesiumJS the library runs on, measured by the consumer test (test/render/package/): 1.137 and older
 * lack ContextLimits.maximum3DTextureSize and Texture3D#copyFrom, which the field's textures need.
 */
export const MINIMUM_CESIUM_VERSION = "1.138";

/** Throws a RuntimeError naming `who` when the page's Cesium is older than {@link MINIMUM_CESIUM_VERSION}. */
export function assertSupportedCesium(who: string): void {
  const limits = privateCesium.ContextLimits as { readonly maximum3DTextureSize?: number };
  const version = privateCesium.VERSION ?? (globalThis as { CESIUM_VERSION?: string }).CESIUM_VERSION ?? "(unknown)";
  if (
    limits.maximum3DTextureSize === undefined ||
    typeof (Texture3D.prototype as Partial<Texture3D>).copyFrom !== "function"
  ) {
    throw new RuntimeError(
      `${who}: cesium-typhoon needs CesiumJS ${MINIMUM_CESIUM_VERSION} or newer; this page has CesiumJS ${version}.`,
    );
  }
}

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

const checkedContexts = new WeakSet<Context>();

/**
 * {@link assertWebGL2} and {@link assertSupportedCesium} once per context for the whole library: the first caller on a
 * context pays the check, every later frame and every other primitive or field on it only a WeakSet lookup. A context
 * that failed is not remembered, so the next caller fails too, naming itself.
 */
export function assertCapabilities(context: Context, who: string): void {
  if (checkedContexts.has(context)) return;
  assertWebGL2(context, who);
  assertSupportedCesium(who);
  checkedContexts.add(context);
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
