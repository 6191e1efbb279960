/**
 * cesium-typhoon: typhoon wind volumes and GPU wind particles for CesiumJS.
 *
 * @packageDocumentation
 */
export { VERSION } from "./version";
export { WEBGL2_REQUIRED_MESSAGE, assertWebGL2, isWebGL2Available } from "./cesium/webgl2";
