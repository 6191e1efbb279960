// Empty-space skipping on the CPU twin of the ray march: each cell's range holds every trilinear read inside it,
// the table's opaque-ahead index says which ranges draw nothing, and a march that skips them composites exactly what
// the full march does, with fewer samples. Where the one-texel border is left out of the ranges, skipping loses
// opacity next to cell faces: the border is what makes it exact.
import { addTileToRanges, CELL_TEXELS, createCellRanges } from "../../../../lib/field/cellRanges";
import {
  marchRay,
  samplesInCell,
  volumeSource,
  type EmptySpace,
  type MarchSettings,
} from "../../../../lib/volume/cpuRayCaster";
import { sampleTrilinear, type VolumeValues } from "../../../../lib/volume/cpuSampling";
import { cartesianFromGeodetic, type Ray } from "../../../../lib/volume/shellGeometry";
import {
  buildOpaqueAhead,
  buildTransferFunction,
  mayHaveEmptyCells,
  rangeMayBeOpaque,
} from "../../../../lib/volume/transferFunction";
import { createLayout, updateLayout } from "../../../../lib/volume/volumeLayout";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";
import { BRICK_COLUMNS } from "../../../../lib/field/brickLayout";

const D = Math.PI / 180;
const size: [number, number, number] = [40, 32, 8];
const heights = [0, 500, 1000, 2000, 3000, 5000, 8000, 12000];
const bounds = { west: 110, south: 10, east: 130, north: 26, minimumHeightM: 0, maximumHeightM: 12000 };

/**
 * Calm air (5 m/s) with a storm of up to 60 m/s around texel `center` of a level of `levelSize` texels, its width in
 * proportion to the level's.
 */
function stormValues(center: [number, number], levelSize: readonly number[] = size): Float32Array {
  const [nx, ny, nz] = levelSize;
  const spread = 12 * (nx / size[0]) ** 2;
  const values = new Float32Array(nx * ny * nz);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const r2 = (i - center[0]) ** 2 + (j - center[1]) ** 2;
        values[i + nx * (j + ny * k)] = 5 + 55 * Math.exp(-r2 / spread) * (1 - k / 10);
      }
  return values;
}

function rangesOf(values: Float32Array, border: boolean, levelSize: readonly number[] = size): Float32Array {
  const ranges = createCellRanges(levelSize);
  const placement = { column0: 0, row0: 0, width: levelSize[0], height: levelSize[1], depth: levelSize[2] };
  if (border) {
    addTileToRanges(ranges, levelSize, values, placement, 0);
    return ranges;
  }
  // The ranges of each cell's own texels only (the mistake the border prevents).
  const [nx, ny] = size;
  const cx = Math.ceil(size[0] / CELL_TEXELS[0]);
  const cy = Math.ceil(size[1] / CELL_TEXELS[1]);
  for (let k = 0; k < size[2]; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const v = values[i + nx * (j + ny * k)];
        const c = 2 * (Math.floor(i / 8) + cx * (Math.floor(j / 8) + cy * Math.floor(k / 4)));
        ranges[c] = Math.min(ranges[c], v);
        ranges[c + 1] = Math.max(ranges[c + 1], v);
      }
  return ranges;
}

// Opacity only above 20 m/s: calm air is clear.
const table = buildTransferFunction(
  [{ position: 0, color: [1, 1, 1] }],
  [
    { position: 0, opacity: 0 },
    { position: 0.3, opacity: 0 },
    { position: 0.35, opacity: 0.1 },
    { position: 1, opacity: 0.6 },
  ],
  new Uint16Array(TRANSFER_FUNCTION_SIZE * 4),
);
const opaqueAhead = buildOpaqueAhead(table, new Uint16Array(TRANSFER_FUNCTION_SIZE));
const valueRange: [number, number] = [0, 64];

const layout = createLayout();
updateLayout(layout, bounds, size, heights, {}, 30, 1, 0);

function settings(emptySpace?: MarchSettings["emptySpace"]): MarchSettings {
  return {
    interpolation: "trilinear-manual",
    hybridSpacing: 3,
    stepVoxels: 0.5,
    maximumSamples: 4096,
    earlyTerminationAlpha: 1,
    valueRange,
    table,
    opacityLengthM: 50_000,
    sampleOffset: 0.5,
    emptySpace,
  };
}

/** Oblique rays from the south-west, 600 km up, fanned over the box. */
function rays(): Ray[] {
  const out: Ray[] = [];
  for (let a = 0; a < 12; a++) {
    for (let b = 0; b < 6; b++) {
      const origin = cartesianFromGeodetic((105 + a) * D, 5 * D, 600_000, [0, 0, 0]);
      const to = cartesianFromGeodetic((112 + 1.3 * a) * D, (12 + 2.2 * b) * D, 0, [0, 0, 0]);
      const d = to.map((v, i) => v - origin[i]);
      const length = Math.hypot(...d);
      out.push({ origin, direction: [d[0] / length, d[1] / length, d[2] / length] });
    }
  }
  return out;
}

describe("cell ranges", () => {
  test("every trilinear read inside a cell lies in the cell's range (the one-texel border included)", () => {
    const values = stormValues([22.3, 14.6]);
    const ranges = rangesOf(values, true);
    const volume: VolumeValues = { values0: values, values1: values, weight: 0, size };
    const cx = Math.ceil(size[0] / 8);
    const cy = Math.ceil(size[1] / 8);
    let checked = 0;
    for (let n = 0; n < 5000; n++) {
      const u = ((n * 0.6180339) % 1) * size[0];
      const v = ((n * 0.7548776) % 1) * size[1];
      const w = ((n * 0.5698403) % 1) * size[2];
      const value = sampleTrilinear(volume, u / size[0], v / size[1], w / size[2]);
      const c = 2 * (Math.floor(u / 8) + cx * (Math.floor(v / 8) + cy * Math.floor(w / 4)));
      expect(value).toBeGreaterThanOrEqual(ranges[c] - 1e-5);
      expect(value).toBeLessThanOrEqual(ranges[c + 1] + 1e-5);
      checked++;
    }
    expect(checked).toBe(5000);
  });

  test("missing texels are left out; a cell with none keeps an empty range that draws nothing", () => {
    const values = new Float32Array(size[0] * size[1] * size[2]).fill(NaN);
    const ranges = rangesOf(values, true);
    expect(ranges[0]).toBe(Infinity);
    expect(ranges[1]).toBe(-Infinity);
    expect(rangeMayBeOpaque(opaqueAhead, ranges[0], ranges[1], valueRange)).toBe(false);
  });
});

describe("the opaque-ahead index", () => {
  test("a range is transparent exactly where the linearly read table is zero over it", () => {
    // Zero up to texel 76 (0.3 of 255 = 76.5), non-zero from 77: 19.2 m/s is clear, 19.4 m/s is not.
    expect(opaqueAhead[0]).toBe(77);
    expect(rangeMayBeOpaque(opaqueAhead, 0, 19.0, valueRange)).toBe(false);
    expect(rangeMayBeOpaque(opaqueAhead, 0, 19.5, valueRange)).toBe(true);
    expect(rangeMayBeOpaque(opaqueAhead, 40, 41, valueRange)).toBe(true);
    // Below the value range the table is clamped to its first texel: clear.
    expect(rangeMayBeOpaque(opaqueAhead, -50, -10, valueRange)).toBe(false);
  });

  test("skipping turns itself off where no cell can be empty: the default ramp gives every wind some opacity", () => {
    expect(mayHaveEmptyCells(opaqueAhead, 0, 64, valueRange)).toBe(true);
    // Clear only at the very bottom (texel 0), as the default stops are: a cell's span holds two texels or more.
    const everyWind = buildTransferFunction(
      [{ position: 0, color: [1, 1, 1] }],
      [
        { position: 0, opacity: 0 },
        { position: 0.3, opacity: 0.02 },
        { position: 1, opacity: 0.35 },
      ],
      new Uint16Array(TRANSFER_FUNCTION_SIZE * 4),
    );
    const ahead = buildOpaqueAhead(everyWind, new Uint16Array(TRANSFER_FUNCTION_SIZE));
    expect(mayHaveEmptyCells(ahead, 0, 64, valueRange)).toBe(false);
    // The calm table is clear below 19 m/s: a variable that never falls below 30 m/s has no cell to skip.
    expect(mayHaveEmptyCells(opaqueAhead, 30, 64, valueRange)).toBe(false);
  });

  test("samplesInCell is the distance to the cell's exit face over the speed", () => {
    expect(samplesInCell([3, 3, 1], [0.5, 0, 0])).toBe(10);
    expect(samplesInCell([3, 3, 1], [-0.5, 0, 0])).toBe(6);
    expect(samplesInCell([3, 3, 1], [0, 0, 0.25])).toBe(12);
  });
});

describe("a march that skips empty space", () => {
  const values = stormValues([22.3, 14.6]);
  const later = stormValues([23.1, 15.2]);
  const volume: VolumeValues = { values0: values, values1: later, weight: 0.4, size };
  const source = volumeSource(volume);
  const emptySpace = { ranges0: rangesOf(values, true), ranges1: rangesOf(later, true), opaqueAhead, volume };

  test("composites what the full march does, with a third of the samples or fewer", () => {
    const full = new Float64Array(4);
    const skipped = new Float64Array(4);
    let fullSamples = 0;
    let skippedSamples = 0;
    let drawn = 0;
    for (const ray of rays()) {
      fullSamples += marchRay(ray, layout, source, settings(), full);
      skippedSamples += marchRay(ray, layout, source, settings(emptySpace), skipped);
      for (let c = 0; c < 4; c++) expect(skipped[c]).toBeCloseTo(full[c], 12);
      if (full[3] > 0.05) drawn++;
    }
    console.log(`empty-space skipping: ${skippedSamples} samples against ${fullSamples} (${drawn} of 72 rays drawn)`);
    expect(drawn).toBeGreaterThan(5);
    expect(skippedSamples).toBeLessThan(fullSamples / 3);
  });

  test("without the one-texel border the ranges miss reads next to cell faces, and the image loses opacity", () => {
    // A sharp front on a cell face: 5 m/s west of texel 16, 60 east of it. Reads in the last half texel of the
    // calm cell mix in the storm, which only the border puts in that cell's range.
    const front = new Float32Array(values.length).map((_v, n) => (n % size[0] >= 16 ? 60 : 5));
    const frontVolume: VolumeValues = { values0: front, values1: front, weight: 0, size };
    const exact = { ranges0: rangesOf(front, true), ranges1: rangesOf(front, true), opaqueAhead, volume: frontVolume };
    const careless = { ...exact, ranges0: rangesOf(front, false), ranges1: rangesOf(front, false) };
    const frontSource = volumeSource(frontVolume);
    const full = new Float64Array(4);
    const skipped = new Float64Array(4);
    let worst = 0;
    for (const ray of rays()) {
      marchRay(ray, layout, frontSource, settings(), full);
      marchRay(ray, layout, frontSource, settings(exact), skipped);
      for (let c = 0; c < 4; c++) expect(skipped[c]).toBeCloseTo(full[c], 12);
      marchRay(ray, layout, frontSource, settings(careless), skipped);
      worst = Math.max(worst, full[3] - skipped[3]);
    }
    console.log(`ranges without the border: worst opacity lost ${worst.toFixed(4)}`);
    expect(worst).toBeGreaterThan(0.001);
  });
});

describe("a march through bricks of several levels that skips empty space", () => {
  // The drawn level (1) is two bricks wide; level 0 is half its size. The storm sits in the west brick, weaker air
  // with a second, coarser storm in the east one.
  const fine: [number, number, number] = [2 * BRICK_COLUMNS, BRICK_COLUMNS, 8];
  const coarse: [number, number, number] = [BRICK_COLUMNS, BRICK_COLUMNS / 2, 8];
  const fineLayout = createLayout();
  updateLayout(fineLayout, bounds, fine, heights, {}, 30, 1, 0);
  const values0 = [stormValues([48, 18], coarse), stormValues([60, 35], fine)];
  const values1 = [stormValues([49, 18], coarse), stormValues([61, 36], fine)];

  function bricked(levels: number[]): { volume: VolumeValues; emptySpace: EmptySpace } {
    const pages = {
      levels0: Int8Array.from(levels),
      levels1: Int8Array.from(levels),
      drawnLevel: 1,
      values0,
      values1,
      sizes: [coarse, fine] as const,
    };
    const volume: VolumeValues = { values0: values0[1], values1: values1[1], weight: 0.4, size: fine, pages };
    const emptySpace = {
      ranges0: rangesOf(values0[1], true, fine),
      ranges1: rangesOf(values1[1], true, fine),
      pageRanges0: [rangesOf(values0[0], true, coarse)],
      pageRanges1: [rangesOf(values1[0], true, coarse)],
      opaqueAhead,
      volume,
    };
    return { volume, emptySpace };
  }

  /** Samples of the full and the skipping march over the fan of rays, checking that both composite the same. */
  function march(levels: number[]): { full: number; skipped: number; drawn: number } {
    const { volume, emptySpace } = bricked(levels);
    const source = volumeSource(volume);
    const full = new Float64Array(4);
    const skippedPixel = new Float64Array(4);
    const counts = { full: 0, skipped: 0, drawn: 0 };
    for (const ray of rays()) {
      counts.full += marchRay(ray, fineLayout, source, settings(), full);
      counts.skipped += marchRay(ray, fineLayout, source, settings(emptySpace), skippedPixel);
      for (let c = 0; c < 4; c++) expect(skippedPixel[c]).toBeCloseTo(full[c], 12);
      if (full[3] > 0.05) counts.drawn++;
    }
    return counts;
  }

  test("a coarser level's larger cells are skipped and the image is the full march's", () => {
    const counts = march([1, 0]);
    console.log(`bricks of levels 1 and 0: ${counts.skipped} samples against ${counts.full} (${counts.drawn} drawn)`);
    expect(counts.drawn).toBeGreaterThan(5);
    expect(counts.skipped).toBeLessThan(counts.full / 2);
  });

  test("a page with no brick is passed over whole: no value is read where no page has one", () => {
    const half = march([1, -1]);
    const none = march([-1, -1]);
    console.log(`east page absent: ${half.skipped} of ${half.full}; no page: ${none.skipped} of ${none.full}`);
    expect(half.drawn).toBeGreaterThan(5);
    expect(half.skipped).toBeLessThan(march([1, 0]).skipped);
    expect(none.drawn).toBe(0);
    expect(none.skipped).toBe(0);
  });

  test("without a coarser level's own ranges its cells are all marched, the image unchanged", () => {
    const { volume, emptySpace } = bricked([1, 0]);
    const withoutCoarse = { ...emptySpace, pageRanges0: undefined, pageRanges1: undefined };
    const source = volumeSource(volume);
    const pixel = new Float64Array(4);
    const reference = new Float64Array(4);
    let withRanges = 0;
    let without = 0;
    for (const ray of rays()) {
      withRanges += marchRay(ray, fineLayout, source, settings(emptySpace), reference);
      without += marchRay(ray, fineLayout, source, settings(withoutCoarse), pixel);
      for (let c = 0; c < 4; c++) expect(pixel[c]).toBeCloseTo(reference[c], 12);
    }
    expect(without).toBeGreaterThan(withRanges);
  });
});
