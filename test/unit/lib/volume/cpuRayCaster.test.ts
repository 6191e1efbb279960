import { marchRay, volumeSource, type MarchSettings } from "../../../../lib/volume/cpuRayCaster";
import { sampleNearest, sampleTrilinear, type VolumeValues } from "../../../../lib/volume/cpuSampling";
import { cartesianFromGeodetic, type Ray } from "../../../../lib/volume/shellGeometry";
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

/** A table with constant colour and constant opacity a per voxel. */
function constantTable(a: number): Uint8Array {
  return buildTransferFunction(
    [{ position: 0, color: [1, 1, 1] }],
    [{ position: 0, opacity: a }],
    new Uint8Array(TRANSFER_FUNCTION_SIZE * 4),
  );
}

function settings(overrides: Partial<MarchSettings> = {}): MarchSettings {
  return {
    interpolation: "trilinear-manual",
    hybridSpacing: 3,
    stepVoxels: 0.5,
    maximumSamples: 512,
    earlyTerminationAlpha: 1,
    valueRange: [0, 100],
    table: constantTable(0.2),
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
  test("compositing a uniform column gives 1 − (1 − a)^voxels (Eq. 2–3, corrected), whatever the step", () => {
    const tableAlpha = Math.round(0.2 * 255) / 255;
    // The column runs from level 0 to level 3: 3 voxels of the 4 texel-centred levels.
    const expected = 1 - Math.pow(1 - tableAlpha, 3);
    for (const stepVoxels of [0.1, 0.5, 1.5]) {
      marchRay(down, layout, volumeSource(volumeOf(() => 50)), settings({ stepVoxels }), rgba);
      expect(rgba[3]).toBeCloseTo(expected, 3);
      // Premultiplied white: colour equals opacity.
      expect(rgba[0]).toBeCloseTo(rgba[3], 12);
    }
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
        new Uint8Array(TRANSFER_FUNCTION_SIZE * 4),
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
