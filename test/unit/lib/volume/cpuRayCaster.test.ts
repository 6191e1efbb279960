import { marchRay, volumeSource, type MarchSettings } from "../../../../lib/volume/cpuRayCaster";
import { sampleNearest, sampleTrilinear, type VolumeValues } from "../../../../lib/volume/cpuSampling";
import { cartesianFromGeodetic, type Ray } from "../../../../lib/volume/shellGeometry";
import { fromHalfBits } from "../../../../lib/data/halfFloat";
import { buildTransferFunction } from "../../../../lib/volume/transferFunction";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";
import { createLayout, updateLayout } from "../../../../lib/volume/volumeLayout";

const D = Math.PI / 180;
const heights = [0, 1000, 2000, 3000];
const size: [number, number, number] = [10, 10, 4];
const bounds = { west: 110, south: 10, east: 120, north: 20, minimumHeightM: 0, maximumHeightM: 3000 };

function volumeOf(f: (i: number, j: number, k: number) => number, weight = 0): VolumeValues {
  const values = new Float32Array(size[0] * size[1] * size[2]);
  for (let k = 0; k < size[2]; k++)
    for (let j = 0; j < size[1]; j++)
      for (let i = 0; i < size[0]; i++) values[i + size[0] * (j + size[1] * k)] = f(i, j, k);
  return { values0: values, values1: values.map((v) => v + 10), weight, size };
}

/** A table with constant colour and constant opacity a per opacity length. */
function constantTable(a: number): Uint16Array {
  return buildTransferFunction(
    [{ position: 0, color: [1, 1, 1] }],
    [{ position: 0, opacity: a }],
    new Uint16Array(TRANSFER_FUNCTION_SIZE * 4),
  );
}

/** One opacity length: 100 km, a level of the column below (1 km of data height × 100). */
const OPACITY_LENGTH_M = 100_000;

function settings(overrides: Partial<MarchSettings> = {}): MarchSettings {
  return {
    interpolation: "trilinear-manual",
    hybridSpacing: 3,
    stepVoxels: 0.5,
    maximumSamples: 512,
    earlyTerminationAlpha: 1,
    valueRange: [0, 100],
    table: constantTable(0.2),
    opacityLengthM: OPACITY_LENGTH_M,
    sampleOffset: 0.5,
    ...overrides,
  };
}

// Straight down through the box centre, exaggerated 100× so the column is 4 voxels deep and 300 km high.
const layout = createLayout();
updateLayout(layout, bounds, size, heights, {}, 100, 1, 0);
const down: Ray = {
  origin: cartesianFromGeodetic(115 * D, 15 * D, 1_000_000, [0, 0, 0]),
  direction: [0, 0, 0],
};
{
  const to = cartesianFromGeodetic(115 * D, 15 * D, 0, [0, 0, 0]);
  const d = to.map((v, i) => v - down.origin[i]);
  const len = Math.hypot(...d);
  down.direction = [d[0] / len, d[1] / len, d[2] / len];
}
const rgba = new Float64Array(4);

describe("CPU reference ray caster", () => {
  test("compositing a uniform column gives 1 − (1 − a)^(length / opacity length) (Eq. 2–3, corrected), whatever the step", () => {
    const tableAlpha = fromHalfBits(constantTable(0.2)[3]);
    // The column runs from the box's top to its floor: 300 km drawn, 3 opacity lengths.
    const expected = 1 - Math.pow(1 - tableAlpha, 3);
    for (const stepVoxels of [0.1, 0.5, 1.5]) {
      marchRay(down, layout, volumeSource(volumeOf(() => 50)), settings({ stepVoxels }), rgba);
      expect(rgba[3]).toBeCloseTo(expected, 3);
      // Premultiplied white: colour equals opacity.
      expect(rgba[0]).toBeCloseTo(rgba[3], 12);
    }
  });

  test("opacity follows metres, not voxels: thin and thick levels of the same depth weigh the same", () => {
    // The same 300 km column on levels crowded at the bottom: the ray crosses the same metres and the same 3 voxels
    // but spends them differently; per metre the result is the same. A horizontal ray of the same length through the
    // box crosses 2.8 voxels of 1° cells, and gathers the same opacity too.
    const uniform = volumeSource(volumeOf(() => 50));
    marchRay(down, layout, uniform, settings(), rgba);
    const vertical = rgba[3];
    const crowded = createLayout();
    updateLayout(crowded, bounds, size, [0, 200, 600, 3000], {}, 100, 1, 0);
    marchRay(down, crowded, uniform, settings(), rgba);
    expect(rgba[3]).toBeCloseTo(vertical, 9);
    // East along 15° N at 150 km drawn height, from 112° to a point 300 km of chord further.
    const origin = cartesianFromGeodetic(112 * D, 15 * D, 150_000, [0, 0, 0]);
    const toward = cartesianFromGeodetic(118 * D, 15 * D, 150_000, [0, 0, 0]);
    const d = toward.map((v, i) => v - origin[i]);
    const length = Math.hypot(...d);
    const east: Ray = { origin, direction: [d[0] / length, d[1] / length, d[2] / length] };
    let t = 0;
    marchRay(east, layout, uniform, settings({ stepVoxels: 0.05 }), rgba, (at, _value, alpha) => {
      t = at;
      return alpha < vertical;
    });
    expect(t).toBeGreaterThan(290_000);
    expect(t).toBeLessThan(310_000);
  });

  test("early termination stops the ray once the opacity reaches the threshold", () => {
    const dense = settings({ table: constantTable(0.9), stepVoxels: 0.1 });
    const all = marchRay(down, layout, volumeSource(volumeOf(() => 50)), dense, rgba);
    const early = marchRay(
      down,
      layout,
      volumeSource(volumeOf(() => 50)),
      { ...dense, earlyTerminationAlpha: 0.5 },
      rgba,
    );
    expect(early).toBeLessThan(all / 5);
    expect(rgba[3]).toBeGreaterThanOrEqual(0.5);
  });

  test("the sample count is the ray's voxel length over the step, capped by maximumSamples", () => {
    expect(marchRay(down, layout, volumeSource(volumeOf(() => 50)), settings({ stepVoxels: 0.25 }), rgba)).toBe(12);
    expect(
      marchRay(down, layout, volumeSource(volumeOf(() => 50)), settings({ stepVoxels: 0.25, maximumSamples: 5 }), rgba),
    ).toBe(5);
  });

  test("missing (NaN) data is transparent", () => {
    marchRay(down, layout, volumeSource(volumeOf(() => NaN)), settings(), rgba);
    expect(rgba[3]).toBe(0);
  });

  test("hybrid equals trilinear where the field is linear along the ray, and differs where it is not", () => {
    const linear = volumeSource(volumeOf((_i, _j, k) => 20 * k));
    const ramp = settings({
      table: buildTransferFunction(
        [
          { position: 0, color: [0, 0, 1] },
          { position: 1, color: [1, 0, 0] },
        ],
        [
          { position: 0, opacity: 0.1 },
          { position: 1, opacity: 0.4 },
        ],
        new Uint16Array(TRANSFER_FUNCTION_SIZE * 4),
      ),
      stepVoxels: 0.2,
    });
    const reference = new Float64Array(4);
    marchRay(down, layout, linear, ramp, reference);
    marchRay(down, layout, linear, { ...ramp, interpolation: "hybrid", hybridSpacing: 4 }, rgba);
    for (let c = 0; c < 4; c++) expect(rgba[c]).toBeCloseTo(reference[c], 3);
    const curved = volumeSource(volumeOf((_i, _j, k) => [0, 90, 0, 90][k]));
    marchRay(down, layout, curved, ramp, reference);
    marchRay(down, layout, curved, { ...ramp, interpolation: "hybrid", hybridSpacing: 6 }, rgba);
    expect(Math.abs(rgba[0] - reference[0])).toBeGreaterThan(0.01);
  });

  test("time blending reads v0 + (v1 − v0)·w (Eq. 13) in both samplers", () => {
    const volume = volumeOf((i, j, k) => i + j + k, 0.25);
    expect(sampleNearest(volume, 0.05, 0.05, 0.125)).toBeCloseTo(2.5, 6);
    expect(sampleTrilinear(volume, 0.1, 0.1, 0.25)).toBeCloseTo(0.5 + 0.5 + 0.5 + 2.5, 6);
  });

  test("trilinear uses the correct weights: the value at a cell's corner point is the mean of its 8 texels", () => {
    let n = 0;
    const volume = volumeOf(() => (n++ * 0.37) % 5);
    const expected =
      [0, 1]
        .flatMap((c) => [0, 1].flatMap((b) => [0, 1].map((a) => volume.values0[2 + a + 10 * (3 + b + 10 * (1 + c))])))
        .reduce((s, v) => s + v, 0) / 8;
    expect(sampleTrilinear(volume, 3 / 10, 4 / 10, 2 / 4)).toBeCloseTo(expected, 5);
  });
});
