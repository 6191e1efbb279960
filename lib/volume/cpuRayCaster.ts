/**
 * The CPU reference ray caster: the same geometry, sampling, transfer function
 * and compositing as glsl/volume/raymarch.frag.glsl, in float64. It renders
 * the test images the GPU is compared with, and serves pick().
 */
import {
  ellipsoidRoots,
  geodeticFromCartesian,
  shellInterval,
  type Geodetic,
  type Ray,
  type ShellBox,
} from "./shellGeometry";
import { pageIndexAt, sampleNearest, sampleTrilinear, stepPositionsInto, type VolumeValues } from "./cpuSampling";
import { lookupTransferFunction, rangeMayBeOpaque } from "./transferFunction";
import { CELL_TEXELS, cellGridSize } from "../field/cellRanges";
import { BRICK_COLUMNS } from "../field/brickLayout";
import { textureCoordinates, type VolumeLayout } from "./volumeLayout";
import type { InterpolationMode } from "./volumeTypes";

/** What a march needs besides the geometry. */
export interface MarchSettings {
  interpolation: InterpolationMode;
  hybridSpacing: number;
  stepVoxels: number;
  maximumSamples: number;
  earlyTerminationAlpha: number;
  /** [min, max] in the variable's units, mapped onto the table. */
  valueRange: readonly [number, number];
  /** RGBA half-float lookup table (transferFunction.ts). */
  table: Uint16Array;
  /** The path length, drawn metres, whose opacity the table's alpha is. */
  opacityLengthM: number;
  /** Offset of the first sample in steps, [0, 1); 0.5 samples segment midpoints (no jitter). */
  sampleOffset: number;
  /** Empty-space skipping, as the shader does it (not in hybrid mode); absent: every sample is taken. */
  emptySpace?: EmptySpace;
}

/**
 * What empty-space skipping reads: each step's cell ranges of the drawn level (lib/field/cellRanges.ts,
 * `levelCellRanges`) and the table's opaque-ahead index (`buildOpaqueAhead`), and the volume whose storm motion says
 * where each step is read. Where the volume has `pages` (bricks of coarser levels or of none drawing parts of the
 * view), each coarser level's cell ranges by level index too, as the GPU's range atlas holds them per brick (a level
 * without them is taken as possibly opaque throughout); pages with no brick are passed over whole, as the GPU passes
 * over them.
 */
export interface EmptySpace {
  readonly ranges0: Float32Array;
  readonly ranges1: Float32Array;
  readonly pageRanges0?: readonly (Float32Array | undefined)[];
  readonly pageRanges1?: readonly (Float32Array | undefined)[];
  readonly opaqueAhead: Uint16Array;
  readonly volume: VolumeValues;
}

/**
 * Where a ray meets the drawn box and the ground, and what a point is in longitude, latitude (radians) and drawn
 * height: the globe's ellipsoidal shell ({@link GLOBE_GEOMETRY}, 3D) or the map's box (`mapRayGeometry`, 2D and
 * Columbus view, with rays in map coordinates).
 */
export interface RayGeometry {
  /** The first stretch [tEnter, tExit] of the ray inside the drawn box, into `out`; false on a miss. */
  interval(ray: Ray, box: ShellBox, out: [number, number]): boolean;
  /** A world point's longitude, latitude and drawn height, into `out`. */
  geodetic(x: number, y: number, z: number, out: Geodetic): Geodetic;
  /** The distance along the ray to the ground, where the globe's depth stops it (Infinity for none). */
  groundDistance(ray: Ray): number;
  /**
   * Metres of the drawn scene per unit of t at the ray's point t: 1 where world units are metres (the globe), the
   * projection's local scale on the map.
   */
  metresPerUnit(ray: Ray, t: number): number;
}

/** Called at each composited sample: t along the ray, the value, the accumulated opacity after it. False stops. */
export type SampleVisitor = (t: number, value: number, accumulatedAlpha: number) => boolean;

const scratchInterval: [number, number] = [0, 0];
const scratchRoots: number[] = [];
const scratchGeodetic: Geodetic = { longitude: 0, latitude: 0, heightM: 0 };
const scratchUvw = new Float64Array(3);
const scratchUvwB = new Float64Array(3);
const scratchRgba = new Float64Array(4);
const scratchPositions = new Float64Array(4);
const here0 = new Float64Array(3);
const here1 = new Float64Array(3);
const last0 = new Float64Array(3);
const last1 = new Float64Array(3);
const speed0 = new Float64Array(3);
const speed1 = new Float64Array(3);
const scratchCells: [number, number, number] = [0, 0, 0];
const scratchLevelCells: [number, number, number] = [0, 0, 0];
const cellTexels0 = new Float64Array(3);
const cellTexels1 = new Float64Array(3);

/**
 * Samples of a straight texel-space path from `texel` moving `velocity` texels a sample that stay in the cell of
 * `cellTexels` texels (default the drawn level's cells) holding `texel` (the distance to the cell's exit face along
 * the path over the speed, on the axis that leaves first).
 */
export function samplesInCell(
  texel: ArrayLike<number>,
  velocity: ArrayLike<number>,
  cellTexels: ArrayLike<number> = CELL_TEXELS,
): number {
  let samples = Infinity;
  for (let axis = 0; axis < 3; axis++) {
    const v = velocity[axis];
    if (v === 0) continue;
    const size = cellTexels[axis];
    const low = Math.floor(texel[axis] / size) * size;
    const distance = v > 0 ? low + size - texel[axis] : texel[axis] - low;
    samples = Math.min(samples, distance / Math.abs(v));
  }
  return samples;
}

/** The cell index holding a texel-space point, clamped to the grid. */
function cellIndex(x: number, y: number, z: number, cells: readonly number[]): number {
  const cx = Math.min(cells[0] - 1, Math.max(0, Math.floor(x / CELL_TEXELS[0])));
  const cy = Math.min(cells[1] - 1, Math.max(0, Math.floor(y / CELL_TEXELS[1])));
  const cz = Math.min(cells[2] - 1, Math.max(0, Math.floor(z / CELL_TEXELS[2])));
  return cx + cells[0] * (cy + cells[1] * cz);
}

/** A cell key (see {@link stepCellOf}) for a point in a page with no brick: any such page adds nothing. */
const ABSENT_CELL = -2;
/** Keys of cells of level L are L · LEVEL_KEY + the cell's index in that level's grid. */
const LEVEL_KEY = 2 ** 26;

/**
 * The cell of the range grid holding drawn-level texel position `texel` at a step, as a key (the drawn level's cell
 * index without pages; with them L · LEVEL_KEY + the index in level L's grid, or ABSENT_CELL where no brick draws it,
 * as glsl/volume/emptySpace.chunk.glsl's rangeCellOf finds it), and the cell's size in drawn-level texels into
 * `cellTexels`: a coarser level's cells are larger, an absent page is one cell of a page over every height.
 */
function stepCellOf(
  volume: VolumeValues,
  step: 0 | 1,
  texel: Float64Array,
  cells: readonly number[],
  cellTexels: Float64Array,
): number {
  const pages = volume.pages;
  const page = pages === undefined ? -1 : pageIndexAt(volume.size, texel[0], texel[1]);
  const level = pages === undefined ? -1 : (step === 0 ? pages.levels0 : pages.levels1)[page];
  if (pages === undefined || level === pages.drawnLevel) {
    cellTexels.set(CELL_TEXELS);
    const key = cellIndex(texel[0], texel[1], texel[2], cells);
    return pages === undefined ? key : level * LEVEL_KEY + key;
  }
  if (level < 0) {
    cellTexels[0] = cellTexels[1] = BRICK_COLUMNS;
    cellTexels[2] = volume.size[2];
    return ABSENT_CELL;
  }
  const scale = 2 ** (level - pages.drawnLevel);
  const size = pages.sizes[level];
  cellTexels[0] = CELL_TEXELS[0] / scale;
  cellTexels[1] = CELL_TEXELS[1] / scale;
  cellTexels[2] = CELL_TEXELS[2];
  // The level's texel, kept inside the brick that draws the page (the GPU clamps its read onto that brick's slot).
  const [nx, ny] = volume.size;
  const x = Math.min(Math.max(texel[0], 0), nx);
  const y = Math.min(Math.max(texel[1], 0), ny);
  const across = Math.ceil(nx / BRICK_COLUMNS);
  const px = page % across;
  const py = (page - px) / across;
  const bx = Math.floor(px * scale) * BRICK_COLUMNS;
  const by = Math.floor(py * scale) * BRICK_COLUMNS;
  const lx = bx + Math.min(Math.max(x * scale - bx, 0), BRICK_COLUMNS - 0.001);
  const ly = by + Math.min(Math.max(y * scale - by, 0), BRICK_COLUMNS - 0.001);
  return level * LEVEL_KEY + cellIndex(lx, ly, texel[2], cellGridSize(size, scratchLevelCells));
}

/** The cell ranges a key of {@link stepCellOf} reads at a step; undefined: none. */
function rangesOf(skip: EmptySpace, step: 0 | 1, key: number): Float32Array | undefined {
  const pages = skip.volume.pages;
  const level = Math.floor(key / LEVEL_KEY);
  if (pages === undefined || level === pages.drawnLevel) return step === 0 ? skip.ranges0 : skip.ranges1;
  return (step === 0 ? skip.pageRanges0 : skip.pageRanges1)?.[level];
}

/**
 * Whether a sample reading the cells of keys key0 and key1 may have opacity: not in a page with no brick; else where a
 * blend of the two reads (between their cells' extremes) may have some.
 */
function cellsMayBeOpaque(
  skip: EmptySpace,
  key0: number,
  key1: number,
  valueRange: readonly [number, number],
): boolean {
  if (key0 === ABSENT_CELL || key1 === ABSENT_CELL) return false;
  const ranges0 = rangesOf(skip, 0, key0);
  const ranges1 = rangesOf(skip, 1, key1);
  if (ranges0 === undefined || ranges1 === undefined) return true;
  const i0 = 2 * (key0 % LEVEL_KEY);
  const i1 = 2 * (key1 % LEVEL_KEY);
  const low = Math.min(ranges0[i0], ranges1[i1]);
  const high = Math.max(ranges0[i0 + 1], ranges1[i1 + 1]);
  return rangeMayBeOpaque(skip.opaqueAhead, low, high, valueRange);
}

/** The first positive root of the ellipsoid (height 0): where the globe stops the ray, as the GPU's globe depth does. */
export function globeDistance(ray: Ray): number {
  scratchRoots.length = 0;
  ellipsoidRoots(ray, 0, scratchRoots);
  let t = Infinity;
  for (const root of scratchRoots) if (root > 0 && root < t) t = root;
  return t;
}

/** The globe's geometry (3D): the ellipsoidal shell, Bowring's geodetic formula, the ellipsoid as the ground. */
export const GLOBE_GEOMETRY: RayGeometry = {
  interval: shellInterval,
  geodetic: geodeticFromCartesian,
  groundDistance: globeDistance,
  metresPerUnit: () => 1,
};

function uvwAt(geometry: RayGeometry, layout: VolumeLayout, ray: Ray, t: number, result: Float64Array): Float64Array {
  const g = geometry.geodetic(
    ray.origin[0] + t * ray.direction[0],
    ray.origin[1] + t * ray.direction[1],
    ray.origin[2] + t * ray.direction[2],
    scratchGeodetic,
  );
  textureCoordinates(layout, g.longitude, g.latitude, g.heightM, result);
  return result;
}

/** Where the values come from: a level volume (the GPU's twin) or the field's CPU tiles (pick). */
export interface ValueSource {
  /** The value at a point given in radians and drawn metres and at its texture coordinates; NaN when missing. */
  value(longitude: number, latitude: number, drawnHeightM: number, uvw: Float64Array, nearest: boolean): number;
}

/** A {@link ValueSource} over level volumes, sampled exactly as the shader samples its 3D textures. */
export function volumeSource(volume: VolumeValues): ValueSource {
  return {
    value: (_longitude, _latitude, _heightM, uvw, nearest) =>
      nearest ? sampleNearest(volume, uvw[0], uvw[1], uvw[2]) : sampleTrilinear(volume, uvw[0], uvw[1], uvw[2]),
  };
}

function valueAt(
  geometry: RayGeometry,
  source: ValueSource,
  layout: VolumeLayout,
  ray: Ray,
  t: number,
  nearest: boolean,
): number {
  const uvw = uvwAt(geometry, layout, ray, t, scratchUvw);
  return source.value(scratchGeodetic.longitude, scratchGeodetic.latitude, scratchGeodetic.heightM, uvw, nearest);
}

/**
 * Marches one ray front to back (Eq. 2–3 with the corrected α′ᵢ₊₁ = α′ᵢ + (1 − α′ᵢ)αᵢ) and writes premultiplied
 * RGBA into `result`. `ray.direction` must be unit length; `geometry` (default the globe's) says where the ray
 * meets the box and the ground. Returns the number of samples taken.
 */
export function marchRay(
  ray: Ray,
  layout: VolumeLayout,
  source: ValueSource,
  settings: MarchSettings,
  result: Float64Array,
  visit?: SampleVisitor,
  geometry: RayGeometry = GLOBE_GEOMETRY,
): number {
  result.fill(0);
  if (!geometry.interval(ray, layout.box, scratchInterval)) return 0;
  const tEnter = scratchInterval[0];
  const tExit = Math.min(scratchInterval[1], geometry.groundDistance(ray));
  if (!(tExit > tEnter)) return 0;
  const a = uvwAt(geometry, layout, ray, tEnter, scratchUvwB);
  const ax = a[0] * layout.size[0];
  const ay = a[1] * layout.size[1];
  const az = a[2] * layout.size[2];
  const b = uvwAt(geometry, layout, ray, tExit, scratchUvwB);
  const voxels = Math.hypot(b[0] * layout.size[0] - ax, b[1] * layout.size[1] - ay, b[2] * layout.size[2] - az);
  const count = Math.max(1, Math.min(settings.maximumSamples, Math.ceil(voxels / settings.stepVoxels)));
  const dt = (tExit - tEnter) / count;
  const lengthsPerUnit = 1 / settings.opacityLengthM;
  const [vMin, vMax] = settings.valueRange;
  const s = settings.hybridSpacing;
  const nearest = settings.interpolation === "nearest";
  let anchorT0 = 0;
  let anchorV0 = 0;
  let anchorT1 = 0;
  let anchorV1 = 0;
  let taken = 0;
  const skip = settings.interpolation === "hybrid" ? undefined : settings.emptySpace;
  const cells = cellGridSize(layout.size, scratchCells);
  const [nx, ny, nz] = layout.size;
  let cell0 = -1;
  let cell1 = -1;
  let empty = false;
  let previous = -1;
  for (let i = 0; i < count; i++) {
    const t = tEnter + (i + settings.sampleOffset) * dt;
    let checked = false;
    if (skip !== undefined) {
      checked = true;
      // Empty-space skipping: a sample whose cells (where it reads each step) hold no value with opacity adds
      // nothing; the samples after it that stay in those cells, judged by the texel-space speed since the last
      // sample checked, less one for the path's curvature, are passed over unread.
      const uvw = uvwAt(geometry, layout, ray, t, scratchUvw);
      const p = stepPositionsInto(skip.volume, uvw[0], uvw[1], scratchPositions);
      here0[0] = p[0] * nx;
      here0[1] = p[1] * ny;
      here1[0] = p[2] * nx;
      here1[1] = p[3] * ny;
      here0[2] = here1[2] = uvw[2] * nz;
      const c0 = stepCellOf(skip.volume, 0, here0, cells, cellTexels0);
      const c1 = stepCellOf(skip.volume, 1, here1, cells, cellTexels1);
      if (c0 !== cell0 || c1 !== cell1) {
        cell0 = c0;
        cell1 = c1;
        empty = !cellsMayBeOpaque(skip, c0, c1, settings.valueRange);
      }
      let ahead = 0;
      if (empty && previous >= 0) {
        const gap = i - previous;
        for (let axis = 0; axis < 3; axis++) {
          speed0[axis] = (here0[axis] - last0[axis]) / gap;
          speed1[axis] = (here1[axis] - last1[axis]) / gap;
        }
        const inCell = Math.min(samplesInCell(here0, speed0, cellTexels0), samplesInCell(here1, speed1, cellTexels1));
        ahead = Math.floor(Math.min(inCell, count)) - 1;
      }
      last0.set(here0);
      last1.set(here1);
      previous = i;
      if (empty) {
        if (ahead >= 1) i += ahead;
        continue;
      }
    }
    let value: number;
    if (checked) {
      // The skip check left this sample's point in scratchGeodetic and its coordinates in scratchUvw.
      const g = scratchGeodetic;
      value = source.value(g.longitude, g.latitude, g.heightM, scratchUvw, nearest);
    } else if (settings.interpolation !== "hybrid") {
      value = valueAt(geometry, source, layout, ray, t, nearest);
    } else {
      if (i % s === 0) {
        // The previous anchor's far end is this sample: carry it, so each anchor costs one trilinear read.
        anchorV0 = i === 0 ? valueAt(geometry, source, layout, ray, t, false) : anchorV1;
        anchorT0 = t;
        anchorT1 = i + s < count ? tEnter + (i + s + settings.sampleOffset) * dt : tExit;
        anchorV1 = valueAt(geometry, source, layout, ray, anchorT1, false);
      }
      const span = anchorT1 - anchorT0;
      value = span > 0 ? anchorV0 + ((anchorV1 - anchorV0) * (t - anchorT0)) / span : anchorV0;
    }
    taken++;
    if (Number.isNaN(value)) continue;
    lookupTransferFunction(settings.table, (value - vMin) / (vMax - vMin), scratchRgba);
    // The table's opacity is for one opacity length of path; a step of its own length ℓ lets through (1 − α)^ℓ.
    const alpha = 1 - Math.pow(1 - scratchRgba[3], dt * geometry.metresPerUnit(ray, t) * lengthsPerUnit);
    const weight = (1 - result[3]) * alpha;
    result[0] += weight * scratchRgba[0];
    result[1] += weight * scratchRgba[1];
    result[2] += weight * scratchRgba[2];
    result[3] += weight;
    if (visit !== undefined && !visit(t, value, result[3])) break;
    if (result[3] >= settings.earlyTerminationAlpha) break;
  }
  return taken;
}

/** A ray through the centre of pixel (x, y) (y from the top), unit direction, written into `ray`; false for none. */
export type RayAt = (x: number, y: number, ray: Ray) => boolean;

/**
 * Renders a width × height image, premultiplied RGBA in [0, 1], rows from the top, into a new Float64Array.
 * Performance: O(pixels · samples); for tests and small images.
 */
export function renderReferenceImage(
  width: number,
  height: number,
  rayAt: RayAt,
  layout: VolumeLayout,
  volume: VolumeValues,
  settings: MarchSettings,
  rayGeometry: RayGeometry = GLOBE_GEOMETRY,
): Float64Array {
  const image = new Float64Array(width * height * 4);
  const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
  const pixel = new Float64Array(4);
  const source = volumeSource(volume);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (!rayAt(x, y, ray)) continue;
      marchRay(ray, layout, source, settings, pixel, undefined, rayGeometry);
      image.set(pixel, 4 * (x + width * y));
    }
  }
  return image;
}
