/**
 * cesium-typhoon: typhoon wind volumes and GPU wind particles for CesiumJS.
 *
 * @packageDocumentation
 */
export { VERSION } from "./version";
export { WEBGL2_REQUIRED_MESSAGE, assertWebGL2, isWebGL2Available } from "./cesium/webgl2";
export { TyphoonField } from "./field/TyphoonField";
export type {
  FieldVariable,
  TyphoonFieldError,
  TyphoonFieldOptions,
  VolumeBounds,
  VolumeTextures,
} from "./field/fieldTypes";
export { FIELD_DEFAULTS } from "./field/fieldTypes";
export type { FieldTime } from "./field/fieldTime";
export type { FetchLike, ResponseLike } from "./data/loader";
export type { TimeMode } from "./data/timeline";
export { MANIFEST_LIMITS, SUPPORTED_TILE_FORMAT_VERSIONS, TILE_FORMAT_NAME } from "./data/manifestTypes";
export type {
  Grid,
  GridAxis,
  HeightSource,
  LevelMeta,
  Manifest,
  Provenance,
  Quantization,
  TilesMeta,
  VariableMeta,
  VariableRole,
  VerticalAxis,
} from "./data/manifestTypes";
