/**
 * TypeScript mirror of the tile-format v1 manifest (`manifest.json`), the
 * contract between the Node writer in `data-tools/tiles/` and this reader.
 * Field names and meanings follow the contract word for word.
 */

/** The `format` string every manifest carries. */
export const TILE_FORMAT_NAME = "cesium-typhoon-tiles";

/** Manifest versions this library reads. */
export const SUPPORTED_TILE_FORMAT_VERSIONS: readonly number[] = [1];

/** A regular axis of cell centres, in degrees. */
export interface GridAxis {
  /** Centre of the first cell, degrees (longitude may run past 180 for a domain across the antimeridian). */
  readonly start: number;
  /** Distance between neighbouring cell centres, degrees, > 0. */
  readonly step: number;
  /** Number of cells, ≥ 1. */
  readonly count: number;
}

/** How the writer turned the source's vertical levels into heights. */
export type HeightSource = "geopotential" | "standard-atmosphere" | "height" | "single-level";

/** The source's vertical coordinate, kept for labels and readouts. */
export interface VerticalAxis {
  /** Source variable name, e.g. "pressure_level". */
  readonly name: string;
  /** Units of `values`, e.g. "hPa". */
  readonly units: string;
  /** Original level values, in the same (height-ascending) order as `Grid.heights`. */
  readonly values: readonly number[];
  readonly heightSource: HeightSource;
}

/** The finest level's grid: regular in longitude and latitude, irregular in height. */
export interface Grid {
  /** West → east. */
  readonly longitude: GridAxis;
  /** South → north. */
  readonly latitude: GridAxis;
  /** Metres above the ellipsoid, strictly ascending, one per vertical level (nz). */
  readonly heights: readonly number[];
  readonly vertical: VerticalAxis;
}

/** What a variable means to the primitives. */
export type VariableRole = "u" | "v" | "w" | "speed" | "scalar";

/** Linear dequantization of one time step: value = offset + scale × code. */
export interface Quantization {
  readonly offset: number;
  readonly scale: number;
}

/** One variable's metadata. */
export interface VariableMeta {
  readonly role: VariableRole;
  /** UDUNITS string, e.g. "m s-1". */
  readonly units: string;
  readonly longName: string;
  readonly standardName?: string;
  /** PNG bit depth of its tiles. */
  readonly bits: 8 | 16;
  /** 2^bits − 1; this code decodes to NaN. */
  readonly missingCode: number;
  /** One entry per time index. */
  readonly quantization: readonly Quantization[];
  /** Worst-case |decoded − source| over all cells and times, in `units`. */
  readonly maxError: number;
  /** Minimum over all valid source values, in `units`. */
  readonly min: number;
  /** Maximum over all valid source values, in `units`. */
  readonly max: number;
}

/** One level of the quadtree pyramid (0 = coarsest, last = the grid itself). */
export interface LevelMeta {
  /** Source cells per level cell along each axis: 2^(levels − 1 − level). */
  readonly factor: number;
  readonly longitude: GridAxis;
  readonly latitude: GridAxis;
  /** ceil(longitude.count / maxColumns). */
  readonly tilesX: number;
  /** ceil(latitude.count / maxColumns). */
  readonly tilesY: number;
}

/** Where the tiles are and how the pyramid is cut. */
export interface TilesMeta {
  /** Template relative to the manifest, with `{variable}`, `{time}`, `{level}`, `{x}`, `{y}` (y = 0 southmost). */
  readonly url: string;
  /** Columns (and rows) per full tile. */
  readonly maxColumns: number;
  readonly levels: readonly LevelMeta[];
}

/** One source file the tile set was made from. */
export interface ProvenanceSource {
  readonly file: string;
  readonly format: string;
  readonly variables: readonly string[];
}

/** How and from what the tile set was made. */
export interface Provenance {
  readonly tool: string;
  readonly toolVersion: string;
  /** ISO-8601 UTC. */
  readonly created: string;
  readonly sources: readonly ProvenanceSource[];
  readonly conversions: readonly string[];
  readonly options: Readonly<Record<string, unknown>>;
}

/** The storm's centre at one time of the tile set (docs/tiles.md, `track`). */
export interface TrackPoint {
  /** Degrees east, in the grid's longitude range (may run past 180). */
  readonly longitude: number;
  /** Degrees north. */
  readonly latitude: number;
  /** The best track's maximum sustained wind, or for a track found in the grid the strongest gridded wind, m/s. */
  readonly maxWindMps?: number;
  /** Minimum central pressure, hPa (best tracks that give it). */
  readonly pressureHpa?: number;
  /** For a track found in the grid: grid points in the ring of strongest wind it was found around. */
  readonly ringPoints?: number;
}

/** The storm's track carried by a tile set (`typhoon-tiles build --track`): one point per time, null where none. */
export interface ManifestTrack {
  /** Where it came from: a best-track file and its format, or how it was found in the grid. */
  readonly source: string;
  /** One per entry of `times`; null where the storm was not found, or outside the best track's times or the grid. */
  readonly points: readonly (TrackPoint | null)[];
}

/** A validated `manifest.json`. */
export interface Manifest {
  readonly format: typeof TILE_FORMAT_NAME;
  readonly version: number;
  readonly grid: Grid;
  /** ISO-8601 UTC, strictly ascending, ≥ 1. */
  readonly times: readonly string[];
  readonly variables: Readonly<Record<string, VariableMeta>>;
  readonly tiles: TilesMeta;
  readonly provenance: Provenance;
  /** The storm's track, where the tile set was built with one. */
  readonly track?: ManifestTrack;
}

/** Size limits past which a manifest is refused before anything is allocated for it. */
export const MANIFEST_LIMITS = {
  /** Cells along one horizontal axis of any level. */
  maximumAxisCount: 100_000,
  /** Vertical levels. */
  maximumVerticalCount: 1024,
  /** Time steps. */
  maximumTimeCount: 100_000,
  /** Variables. */
  maximumVariableCount: 64,
  /** Pyramid levels. */
  maximumLevelCount: 16,
  /** Tile PNGs over all variables, times and levels. */
  maximumTileCount: 1_000_000,
  /** Columns per tile. */
  maximumTileColumns: 4096,
} as const;
