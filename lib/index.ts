/**
 * cesium-typhoon: typhoon wind volumes and GPU wind particles for CesiumJS.
 *
 * @packageDocumentation
 */
export { VERSION } from "./version";
export { assertWebGL2, isWebGL2Available, WEBGL2_REQUIRED_MESSAGE } from "./cesium/capabilities";
export { MINIMUM_CESIUM_VERSION } from "./cesium/capabilities";
export { TyphoonField } from "./field/TyphoonField";
export type {
  FieldVariable,
  TyphoonFieldError,
  TyphoonFieldTileError,
  TyphoonFieldContextLostError,
  TyphoonFieldGpuLimitError,
  TyphoonFieldOptions,
  VolumeBounds,
  VolumeTextures,
} from "./field/fieldTypes";
export { FIELD_DEFAULTS, FIELD_OPTIONS } from "./field/fieldOptions";
export type { ResolvedFieldOptions } from "./field/fieldOptions";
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
  ManifestTrack,
  Provenance,
  ProvenanceSource,
  Quantization,
  TilesMeta,
  TrackPoint,
  VariableMeta,
  VariableRole,
  VerticalAxis,
} from "./data/manifestTypes";
export { TyphoonVolumePrimitive } from "./volume/TyphoonVolumePrimitive";
export {
  addStormTrack,
  intensityClassOf,
  TRACK_INTENSITY_CLASSES,
  type StormTrackEntities,
  type StormTrackOptions,
} from "./track/StormTrackEntities";
export { INTERPOLATION_CODES } from "./volume/volumeTypes";
export { VOLUME_DEFAULTS, VOLUME_OPTIONS } from "./volume/volumeOptions";
export type { VolumeOptionContext } from "./volume/volumeOptions";
export type {
  ClipBounds,
  ColorStop,
  EdgeOptions,
  InterpolationMode,
  OpacityStop,
  ResolvedVolumeOptions,
  SilhouetteOptions,
  TyphoonVolumeOptions,
  VolumeOptionValues,
} from "./volume/volumeTypes";
export type { VolumePickResult } from "./volume/volumePick";
export { drawVolumeLegend, type VolumeLegendOptions } from "./volume/legend";
export { formatUnits } from "./legend/formatUnits";
export {
  buildOpaqueAhead,
  buildTransferFunction,
  mayHaveEmptyCells,
  rangeMayBeOpaque,
} from "./volume/transferFunction";
export { CELL_TEXELS, levelCellRanges } from "./field/cellRanges";
export { BRICK_COLUMNS, BRICK_PITCH } from "./field/brickLayout";
export { BRICK_ATLAS_SHRINK_FRAMES } from "./field/BrickPyramid";
export {
  renderReferenceImage,
  marchRay,
  volumeSource,
  GLOBE_GEOMETRY,
  type RayGeometry,
  type EmptySpace,
  type MarchSettings,
  type RayAt,
  type SampleVisitor,
  type ValueSource,
} from "./volume/cpuRayCaster";
export type { BrickPages, VolumeValues } from "./volume/cpuSampling";
export {
  KM_PER_DEGREE,
  MAXIMUM_STORM_SPEED_MPS,
  createStormMotion,
  motionInTextureUnitsInto,
  motionPositionsInto,
  motionShiftWeight,
  stormMotionInto,
  type StormMotion,
  type TimeBlending,
} from "./field/stormMotion";
export { mapRayGeometry } from "./volume/mapGeometry";
export { createLayout, updateLayout, type VolumeLayout } from "./volume/volumeLayout";
export type { Geodetic, Ray, ShellBox } from "./volume/shellGeometry";
export { ParticleVolumeFusion } from "./fusion/ParticleVolumeFusion";
export type { FusedVolume, FusionResourceCounts } from "./fusion/ParticleVolumeFusion";
export { DEFAULT_HEIGHT_EXAGGERATION, HEIGHT_EXAGGERATION_OPTION } from "./geometry/drawnHeight";
export type { OptionSpec, OptionTable, RangeEnds } from "./options/optionTable";
export { WindParticlePrimitive } from "./particles/WindParticlePrimitive";
export type { ParticleSnapshot } from "./particles/WindParticlePrimitive";
export {
  PARTICLE_DEFAULTS,
  PARTICLE_INTEGRATORS,
  PARTICLE_LIMITS,
  PARTICLE_OPTIONS,
  PARTICLE_TRAIL_STYLES,
} from "./particles/particleOptions";
export type {
  ParticleIntegrator,
  ParticleTrailStyle,
  ResolvedParticleOptions,
  SpeedColorStop,
  WindParticleOptions,
} from "./particles/particleOptions";
export { createSpeedLegend } from "./particles/colorRamp";
export type { SpeedLegendOptions } from "./particles/colorRamp";
export { COLOR_BUFFER_FLOAT_REQUIRED_MESSAGE } from "./particles/ParticleTextures";
export {
  EARTH_RADIUS_M,
  MINIMUM_COS_LATITUDE,
  stepParticle,
  trackParticle,
  createIntegratorScratch,
} from "./particles/integrators";
export type { IntegratorScratch, ParticleDomain, WindSampler } from "./particles/integrators";
