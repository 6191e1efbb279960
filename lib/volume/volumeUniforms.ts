/**
 * The uniform values of the volume's passes, held in one object that is
 * filled each frame from the layout and options (no allocation), and the two
 * uniform maps Cesium reads them through. The option uniforms are read from the
 * primitive's one resolved options object.
 */
import { Cartesian2, Cartesian3, Cartesian4, Matrix3, type MapProjection, type OrientedBoundingBox } from "cesium";
import { mapProjectionUniform } from "../geometry/sceneModeBounds";
import type { Texture, Texture3D } from "../cesium/types";
import type { FusedVolume, ParticleVolumeFusion } from "../fusion/ParticleVolumeFusion";
import { parseColor } from "./transferFunction";
import { HEIGHT_TABLE_SIZE, type EdgeOptions, type ResolvedVolumeOptions } from "./volumeTypes";
import type { VolumeLayout } from "./volumeLayout";
import type { VolumeBounds } from "../field/fieldTypes";
import { createStormMotion, motionInTextureUnitsInto, type StormMotion } from "../field/stormMotion";
import { stormMotionUniformsInto, type StormMotionUniforms } from "../shaders/stormMotionUniforms";

/** Uniform values of both passes, refreshed in place each frame. */
export class VolumeUniforms {
  /** Each step's brick atlas and page table (glsl/common/bricks.chunk.glsl). */
  volume0: Texture3D | undefined;
  volume1: Texture3D | undefined;
  pages0: Texture | undefined;
  pages1: Texture | undefined;
  /** Each step's cell ranges and the table's opaque-ahead index, for empty-space skipping. */
  cellRanges0: Texture3D | undefined;
  cellRanges1: Texture3D | undefined;
  opaqueAhead: Texture | undefined;
  table: Texture | undefined;
  image: Texture | undefined;
  timeWeight = 0;
  /** The storm's move in the level texture's coordinates (glsl/common/stormMotion.chunk.glsl). */
  private readonly textureMotion = createStormMotion();
  readonly stormMotion: StormMotionUniforms = {
    motion: new Cartesian4(),
    metric: new Cartesian4(),
    radiiKm: new Cartesian2(),
  };
  readonly volumeSize = new Cartesian3(1, 1, 1);
  readonly valueRange = new Cartesian2(0, 1);
  readonly box = new Cartesian4();
  readonly boxHeights = new Cartesian2();
  readonly data = new Cartesian4();
  readonly heightMap = new Cartesian4();
  readonly heightTable: Cartesian4[] = Array.from({ length: HEIGHT_TABLE_SIZE / 4 }, () => new Cartesian4());
  readonly march = new Cartesian4();
  inverseOpacityLength = 1;
  maximumSamples = 1;
  readonly silhouette = new Cartesian2();
  /** 2D and Columbus view: the map projection (see sceneModeBounds.ts) and the drawn box in map coordinates. */
  readonly mapProjection = new Cartesian2(0, 6378137);
  readonly mapBoxMinimum = new Cartesian3();
  readonly mapBoxMaximum = new Cartesian3();
  private readonly mapBoxHalf = new Cartesian3();
  readonly edge = new Cartesian2();
  readonly edgeColor = new Cartesian3();
  /** The fusion group the volume drew through this frame, and its part in it. */
  fusion: ParticleVolumeFusion | undefined;
  fused: FusedVolume | undefined;
  /** λ of Eq. 12. */
  fusionLambda = 0;
  private readonly fusionParameters = new Cartesian2();

  /** (λ, particle weight), read at draw time: the fusion group sets the weight just before the volume draws. */
  private readonly fusionUniform = (): Cartesian2 =>
    Cartesian2.fromElements(this.fusionLambda, this.fused?.particleWeight ?? 0, this.fusionParameters);

  private readonly fusionMap: Record<string, () => unknown> = {
    u_particleColor: () => this.fusion?.particleColorTexture,
    u_particleDepth: () => this.fusion?.particleDepthTexture,
    u_sceneDepth: () => this.fusion?.sceneDepthTexture,
    u_fusion: this.fusionUniform,
  };
  /** The ray march's volume-only opacity (attachment 1 of the edge pass's target when fused). */
  volumeOpacity: Texture | undefined;

  readonly raymarchMap: Record<string, () => unknown> = {
    u_volume0: () => this.volume0,
    u_volume1: () => this.volume1,
    u_pages0: () => this.pages0,
    u_pages1: () => this.pages1,
    u_timeWeight: () => this.timeWeight,
    u_stormMotion: () => this.stormMotion.motion,
    u_stormMotionMetric: () => this.stormMotion.metric,
    u_stormMotionRadiiKm: () => this.stormMotion.radiiKm,
    u_volumeSize: () => this.volumeSize,
    u_table: () => this.table,
    u_cellRanges0: () => this.cellRanges0,
    u_cellRanges1: () => this.cellRanges1,
    u_opaqueAhead: () => this.opaqueAhead,
    u_valueRange: () => this.valueRange,
    u_box: () => this.box,
    u_boxHeights: () => this.boxHeights,
    u_data: () => this.data,
    u_heightMap: () => this.heightMap,
    u_heightTable: () => this.heightTable,
    u_march: () => this.march,
    u_inverseOpacityLength: () => this.inverseOpacityLength,
    u_maximumSamples: () => this.maximumSamples,
    u_silhouette: () => this.silhouette,
    u_mapProjection: () => this.mapProjection,
    u_mapBoxMinimum: () => this.mapBoxMinimum,
    u_mapBoxMaximum: () => this.mapBoxMaximum,
    ...this.fusionMap,
  };

  readonly edgesMap: Record<string, () => unknown> = {
    u_image: () => this.image,
    u_edge: () => this.edge,
    u_edgeColor: () => this.edgeColor,
    u_volumeOpacity: () => this.volumeOpacity,
  };

  /** Copies the layout (geometry and height table) into the uniforms. */
  setLayout(layout: VolumeLayout): void {
    const { box } = layout;
    Cartesian4.fromElements(box.west, box.south, box.east, box.north, this.box);
    Cartesian2.fromElements(box.minimumHeightM, box.maximumHeightM, this.boxHeights);
    Cartesian4.fromElements(layout.dataWest, layout.dataSouth, layout.longitudeSpan, layout.latitudeSpan, this.data);
    const range = layout.tableMaximumHeightM - layout.tableMinimumHeightM;
    Cartesian4.fromElements(
      layout.heightScale,
      layout.heightOffsetM,
      layout.tableMinimumHeightM,
      range > 0 ? 1 / range : 0,
      this.heightMap,
    );
    const table = layout.heightTable;
    for (let i = 0; i < this.heightTable.length; i++) {
      Cartesian4.fromElements(table[4 * i], table[4 * i + 1], table[4 * i + 2], table[4 * i + 3], this.heightTable[i]);
    }
    Cartesian3.fromElements(layout.size[0], layout.size[1], layout.size[2], this.volumeSize);
  }

  /** Copies the pair's storm motion (degrees) into the uniforms, in the level texture's coordinates. */
  setStormMotion(motion: StormMotion, bounds: VolumeBounds): void {
    stormMotionUniformsInto(motionInTextureUnitsInto(motion, bounds, this.textureMotion), this.stormMotion);
  }

  /** Copies the map's projection and the drawn box on it (an axis-aligned box) into the uniforms. No allocation. */
  setMap(projection: MapProjection, box: OrientedBoundingBox): void {
    mapProjectionUniform(projection, this.mapProjection);
    Matrix3.getScale(box.halfAxes, this.mapBoxHalf);
    Cartesian3.subtract(box.center, this.mapBoxHalf, this.mapBoxMinimum);
    Cartesian3.add(box.center, this.mapBoxHalf, this.mapBoxMaximum);
  }

  /** Copies the march, transfer-function range, silhouette and edge settings from the resolved options. */
  setOptions(options: Readonly<ResolvedVolumeOptions>): void {
    Cartesian4.fromElements(
      options.stepVoxels,
      options.earlyTerminationAlpha,
      options.hybridSpacing,
      options.jitter ? 1 : 0,
      this.march,
    );
    this.maximumSamples = options.maximumSamples;
    this.inverseOpacityLength = 1 / options.opacityLengthM;
    const [min, max] = options.valueRange;
    Cartesian2.fromElements(min, 1 / (max - min), this.valueRange);
    const { silhouette, edges } = options;
    Cartesian2.fromElements(silhouette.strength, silhouette.exponent, this.silhouette);
    Cartesian2.fromElements(edges.threshold, edges.strength, this.edge);
    // A CSS colour is parsed once per new value, not per frame.
    if (edges.color !== this.parsedEdgeColor) {
      parseColor(edges.color, "edges.color", this.edgeRgb);
      this.parsedEdgeColor = edges.color;
    }
    Cartesian3.fromElements(this.edgeRgb[0], this.edgeRgb[1], this.edgeRgb[2], this.edgeColor);
  }

  private parsedEdgeColor: EdgeOptions["color"] | undefined;
  private readonly edgeRgb = [1, 1, 1];
}
