// "Model no more than a scene needs" (issue 4): the level the field draws follows the screen-space error of its
// bricks (lib/field/brickSelection.ts), and the ray march's sample count follows that level's voxels along the ray,
// so the samples per ray fall as the camera moves away, and a finer level added to the data set changes nothing for
// a distant view.
import type { Manifest } from "../../../../lib/data/manifestTypes";
import { Cartesian3 } from "cesium";
import { brickGridOf } from "../../../../lib/field/brickLayout";
import { createBrickMarks, selectBricks } from "../../../../lib/field/brickSelection";
import { marchRay, type MarchSettings } from "../../../../lib/volume/cpuRayCaster";
import { cartesianFromGeodetic, type Ray } from "../../../../lib/volume/shellGeometry";
import { buildTransferFunction } from "../../../../lib/volume/transferFunction";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";
import { VOLUME_DEFAULTS } from "../../../../lib/volume/volumeOptions";
import { createLayout, updateLayout } from "../../../../lib/volume/volumeLayout";

const D = Math.PI / 180;
const heights = [0, 2000, 4000, 6000, 8000, 10000, 12000, 14000];
const bounds = { west: 105, south: 10, east: 130, north: 30, minimumHeightM: 0, maximumHeightM: 14000 };

/** A pyramid over the 25° × 20° domain, coarsest first as in the tile format: the last level has the finest cells. */
function pyramid(finestStepDeg: number, levels: number): Manifest {
  const level = (l: number) => {
    const step = finestStepDeg * 2 ** (levels - 1 - l);
    return {
      longitude: { start: 105 + step / 2, step, count: Math.round(25 / step) },
      latitude: { start: 10 + step / 2, step, count: Math.round(20 / step) },
      factor: 2 ** (levels - 1 - l),
    };
  };
  const levelList = Array.from({ length: levels }, (_, l) => level(l));
  return { grid: { latitude: levelList[levels - 1].latitude }, tiles: { levels: levelList } } as unknown as Manifest;
}

const settings: MarchSettings = {
  interpolation: "trilinear",
  hybridSpacing: 3,
  stepVoxels: VOLUME_DEFAULTS.stepVoxels,
  maximumSamples: 4096,
  earlyTerminationAlpha: 1,
  valueRange: [0, 1],
  table: buildTransferFunction(
    [{ position: 0, color: [1, 1, 1] }],
    [{ position: 0, opacity: 0.01 }],
    new Uint16Array(TRANSFER_FUNCTION_SIZE * 4),
  ),
  opacityLengthM: 100_000,
  sampleOffset: 0.5,
};

/** Samples the march takes along one oblique ray across the storm when the camera is `distanceM` from it. */
function samplesAt(manifest: Manifest, distanceM: number): { level: number; samples: number } {
  // The camera straight above the domain's centre, a 60° frustum 240 px high.
  const grids = manifest.tiles.levels.map(brickGridOf);
  const view = {
    cameraPosition: Cartesian3.fromDegrees(117.5, 20, distanceM),
    pixelsAngle: (2 * Math.tan(30 * D)) / 240,
    metresPerPixel: 1,
    heightRangeM: [0, heights[heights.length - 1]] as [number, number],
  };
  const level = selectBricks(grids, view, 16, createBrickMarks(grids), createBrickMarks(grids)).finestLevel;
  const meta = manifest.tiles.levels[level];
  const layout = createLayout();
  updateLayout(layout, bounds, [meta.longitude.count, meta.latitude.count, heights.length], heights, {}, 30, 1, 0);
  // From 200 km up over the western edge down across the domain to its eastern floor.
  const from = cartesianFromGeodetic(104 * D, 20 * D, 400_000, [0, 0, 0]);
  const to = cartesianFromGeodetic(131 * D, 20 * D, 0, [0, 0, 0]);
  const d = to.map((v, i) => v - from[i]);
  const length = Math.hypot(...d);
  const ray: Ray = { origin: from, direction: [d[0] / length, d[1] / length, d[2] / length] };
  const source = { value: () => 0.5 };
  return { level, samples: marchRay(ray, layout, source, settings, new Float64Array(4)) };
}

test("samples per ray fall as the camera moves away, with the level the bricks' screen-space error picks", () => {
  const manifest = pyramid(0.25, 4);
  const near = samplesAt(manifest, 300_000);
  const middle = samplesAt(manifest, 1_500_000);
  const far = samplesAt(manifest, 8_000_000);
  console.log(
    `levels ${near.level}/${middle.level}/${far.level}: samples ${near.samples}/${middle.samples}/${far.samples}`,
  );
  expect(near.level).toBeGreaterThan(middle.level);
  expect(middle.level).toBeGreaterThan(far.level);
  expect(near.samples).toBeGreaterThan(middle.samples);
  expect(middle.samples).toBeGreaterThan(far.samples);
  // The ray runs mostly across cells: each level up halves the cells it crosses, roughly halving the samples.
  const perLevel = (near.samples / far.samples) ** (1 / (near.level - far.level));
  expect(perLevel).toBeGreaterThan(1.6);
  expect(perLevel).toBeLessThan(2.1);
});

test("a finer level in the data set changes nothing for a distant view", () => {
  const coarse = pyramid(0.5, 3);
  const fine = pyramid(0.125, 5);
  expect(samplesAt(fine, 8_000_000).samples).toBe(samplesAt(coarse, 8_000_000).samples);
});
