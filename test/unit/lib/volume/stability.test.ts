// Where the volume's methods fail (issue 8's stability studies), measured on the CPU twin of the ray caster
// (lib/volume/cpuRayCaster.ts), which test/render/volume/reference.test.js holds to the GPU image in every mode:
// the hybrid interpolation clipping a narrow eyewall peak as its spacing s grows, a step too long for a thin
// transfer-function band, and long rays through air whose opacity per opacity length is below 1/255 (which an 8-bit
// table could not hold: 0.866 against 0.642 exact before the table became half floats).
import { marchRay, volumeSource, type MarchSettings } from "../../../../lib/volume/cpuRayCaster";
import type { VolumeValues } from "../../../../lib/volume/cpuSampling";
import { cartesianFromGeodetic, type Ray } from "../../../../lib/volume/shellGeometry";
import { buildTransferFunction } from "../../../../lib/volume/transferFunction";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";
import { createLayout, updateLayout } from "../../../../lib/volume/volumeLayout";

const D = Math.PI / 180;
const heights = [0, 1000, 2000, 3000];

/** A volume along the equator whose value depends on the longitude voxel i only. */
function column(nx: number, f: (i: number) => number): { values: VolumeValues; size: [number, number, number] } {
  const size: [number, number, number] = [nx, 4, 4];
  const data = new Float32Array(nx * 16);
  for (let k = 0; k < 4; k++)
    for (let j = 0; j < 4; j++) for (let i = 0; i < nx; i++) data[i + nx * (j + 4 * k)] = f(i);
  return { values: { values0: data, values1: data, weight: 0, size }, size };
}

/** A ray along the equator, eastward, at 1.5 km data height (×100), through the whole box of `degrees`. */
function eastward(degrees: number, nx: number) {
  const layout = createLayout();
  const bounds = { west: 100, south: -1, east: 100 + degrees, north: 1, minimumHeightM: 0, maximumHeightM: 3000 };
  updateLayout(layout, bounds, [nx, 4, 4], heights, {}, 100, 1, 0);
  const from = cartesianFromGeodetic(99 * D, 0, 150_000, [0, 0, 0]);
  const to = cartesianFromGeodetic((101 + degrees) * D, 0, 150_000, [0, 0, 0]);
  const d = to.map((v, i) => v - from[i]);
  const length = Math.hypot(...d);
  const ray: Ray = { origin: from, direction: [d[0] / length, d[1] / length, d[2] / length] };
  return { layout, ray };
}

function table(stops: { position: number; opacity: number }[]): Uint16Array {
  return buildTransferFunction([{ position: 0, color: [1, 1, 1] }], stops, new Uint16Array(TRANSFER_FUNCTION_SIZE * 4));
}

/** About one voxel of the 64-voxel columns along the ray (16° / 64 at the equator, 150 km up). */
const OPACITY_LENGTH_M = 28_500;

function settings(overrides: Partial<MarchSettings>): MarchSettings {
  return {
    interpolation: "trilinear-manual",
    hybridSpacing: 3,
    stepVoxels: 0.5,
    maximumSamples: 4096,
    earlyTerminationAlpha: 1,
    valueRange: [0, 100],
    table: table([{ position: 0, opacity: 0 }]),
    opacityLengthM: OPACITY_LENGTH_M,
    sampleOffset: 0.5,
    ...overrides,
  };
}

const rgba = new Float64Array(4);

describe("hybrid interpolation clips a narrow eyewall peak as s grows", () => {
  // A wind peak of 60 m/s over 10 m/s, 1.5 voxels wide (an eyewall of ~40 km on a 0.25° grid).
  const nx = 64;
  const { values } = column(nx, (i) => 10 + 50 * Math.exp(-(((i - 31.3) / 1.5) ** 2)));
  const { layout, ray } = eastward(16, nx);
  const peakSeen = (interpolation: MarchSettings["interpolation"], hybridSpacing: number, sampleOffset: number) => {
    let peak = -Infinity;
    marchRay(
      ray,
      layout,
      volumeSource(values),
      settings({ interpolation, hybridSpacing, sampleOffset }),
      rgba,
      (_t, v) => {
        peak = Math.max(peak, v);
        return true;
      },
    );
    return peak;
  };
  // Worst case over where the samples fall (the anchors' phase against the peak).
  const offsets = [0.05, 0.25, 0.5, 0.75, 0.95];
  const worstClip = (s: number) =>
    Math.max(...offsets.map((o) => peakSeen("trilinear-manual", 1, o) - peakSeen("hybrid", s, o)));

  test("the peak is kept up to s = 4 and clipped from s = 5 on; s = 1 is trilinear", () => {
    const clip = [1, 2, 3, 4, 5, 6].map(worstClip);
    console.log(`peak clipped by hybrid s = 1…6 (m/s of a 50 m/s peak): ${clip.map((c) => c.toFixed(2)).join(", ")}`);
    expect(clip[0]).toBeCloseTo(0, 9);
    // Up to s = 4 (anchors 2 voxels apart, wider than the peak's half-width) within 10 % of the peak; from s = 5
    // the anchors straddle the peak and the line between them cuts off a quarter to a half of it.
    for (const s of [2, 3, 4]) expect(clip[s - 1]).toBeLessThan(5);
    expect(clip[4]).toBeGreaterThan(10);
    expect(clip[5]).toBeGreaterThan(clip[4]);
  });
});

describe("a step too long skips a thin band of the transfer function", () => {
  // Speed rising 0 → 100 m/s over 64 voxels; opacity only between 70 and 72 m/s (1.3 voxels of the ray).
  const nx = 64;
  const { values } = column(nx, (i) => (100 * i) / (nx - 1));
  const { layout, ray } = eastward(16, nx);
  const band = table([
    { position: 0, opacity: 0 },
    { position: 0.699, opacity: 0 },
    { position: 0.7, opacity: 0.5 },
    { position: 0.72, opacity: 0.5 },
    { position: 0.721, opacity: 0 },
    { position: 1, opacity: 0 },
  ]);
  const alpha = (stepVoxels: number, sampleOffset: number) => {
    marchRay(ray, layout, volumeSource(values), settings({ stepVoxels, sampleOffset, table: band }), rgba);
    return rgba[3];
  };
  const reference = alpha(1 / 32, 0.5);
  const offsets = [0.05, 0.25, 0.5, 0.75, 0.95];

  test("steps of a quarter voxel see it from every phase; 4-voxel steps miss it from some", () => {
    const fine = offsets.map((o) => alpha(0.25, o));
    const coarse = offsets.map((o) => alpha(4, o));
    console.log(
      `thin band: reference α ${reference.toFixed(3)}; step 0.25: ${fine.map((a) => a.toFixed(3)).join(", ")}; ` +
        `step 4: ${coarse.map((a) => a.toFixed(3)).join(", ")}`,
    );
    expect(reference).toBeGreaterThan(0.3);
    for (const a of fine) expect(Math.abs(a - reference)).toBeLessThan(0.15 * reference);
    expect(Math.min(...coarse)).toBeLessThan(0.1 * reference);
  });
});

describe("long rays through faint air: opacities below 1/255 per opacity length", () => {
  // 0.2 % opacity per opacity length (an 8-bit table held multiples of 1/255 = 0.39 %, and doubled it); the ray
  // crosses 512 voxels, and about as many opacity lengths.
  const perLength = 0.002;
  const nx = 512;
  const { values } = column(nx, () => 50);
  const { layout, ray } = eastward(16, nx);
  const faint = table([{ position: 0, opacity: perLength }]);
  const lengthM = (16 * Math.PI * (6378137 + 150_000)) / 180 / nx;

  test("the accumulated opacity of a 512-length ray matches the exact 1 − (1 − a)^lengths within 0.01", () => {
    const ts: number[] = [];
    marchRay(ray, layout, volumeSource(values), settings({ table: faint, opacityLengthM: lengthM }), rgba, (t) => {
      ts.push(t);
      return true;
    });
    const dt = ts[1] - ts[0];
    const lengths = (ts.length * dt) / lengthM;
    const exact = 1 - (1 - perLength) ** lengths;
    console.log(
      `faint air over ${lengths.toFixed(1)} opacity lengths: α ${rgba[3].toFixed(4)} against ${exact.toFixed(4)} exact`,
    );
    expect(lengths).toBeGreaterThan(400);
    expect(exact).toBeGreaterThan(0.5);
    expect(Math.abs(rgba[3] - exact)).toBeLessThan(0.01);
  });
});
