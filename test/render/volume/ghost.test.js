// The ghost of a moving eye (issue 18): the synthetic Hato at 0.25° with steps 6 hours apart (2017-08-23 00Z and 06Z,
// the eye 190 km apart), its track found in the grid (`build --track auto`), drawn halfway between at 03Z, seen from
// above. "motion" blending draws one eye where the storm is at 03Z; "linear" (paper Eq. 13) draws two half-eyes.
// Each GPU image is held to its CPU twin (lib/volume/cpuRayCaster.ts with the same blend) and fails against the twin
// of the other blend; and both are compared with the truth: the same storm synthesized at 03Z itself (a 3-hourly tile
// set drawn at its own step, no blending).
import { openHarness } from "../../support/harness.js";
import { GHOST_CAMERA, GHOST_VOLUME, meanRgbDifference } from "../../support/ghost-scene.js";
import { makeSampleTiles } from "../../support/tiles.js";

/** As the reference test's hardware-trilinear tolerance (test/render/volume/reference.test.js). */
const TOLERANCE = { mean: 0.35, over8Ratio: 0.005, max: 4 };

const STORM = { bbox: "110,18,118,25", resolution: "0.25", levels: "1000,850,500", build: ["--track", "auto"] };
const SIX_HOURLY = ["--start", "2017-08-23T00:00:00Z", "--end", "2017-08-23T06:00:00Z", "--step", "6"];
const THREE_HOURLY = ["--start", "2017-08-23T00:00:00Z", "--end", "2017-08-23T06:00:00Z", "--step", "3"];

let harness;
const results = {};

beforeAll(async () => {
  const sixHourly = await makeSampleTiles("ghost-6h", { ...STORM, times: SIX_HOURLY });
  const threeHourly = await makeSampleTiles("ghost-3h", { ...STORM, times: THREE_HOURLY });
  harness = await openHarness();
  const run = async (manifest, field, controlBlending) => {
    const { result, problems } = await harness.run({
      width: 96,
      height: 72,
      module: "/test/render/volume/reference-page.js",
      exportName: "runReference",
      spec: {
        width: 96,
        height: 72,
        time: "2017-08-23T03:00:00Z",
        camera: GHOST_CAMERA,
        manifest,
        field,
        modes: ["trilinear"],
        volume: GHOST_VOLUME,
        controlBlending,
        returnImages: true,
      },
    });
    return { ...result, problems, image: result.results.trilinear };
  };
  results.motion = await run(sixHourly, {}, "linear");
  results.linear = await run(sixHourly, { timeBlending: "linear" }, "motion");
  results.truth = await run(threeHourly, {}, "linear");
});
afterAll(async () => {
  await harness?.close();
});

test("renders halfway between the two steps with no page error or WebGL error", () => {
  for (const r of [results.motion, results.linear, results.truth]) {
    expect(r.problems).toEqual([]);
    expect(r.glError).toBe(0);
  }
  expect(results.motion.weight).toBeCloseTo(0.5, 6);
  expect(results.truth.weight).toBe(0);
  expect(results.motion.motionActive).toBe(true);
  expect(results.linear.motionActive).toBe(false);
});

test.each(["motion", "linear"])(
  '"%s": within tolerance of its CPU twin, and the twin of the other blend is not',
  (blending) => {
    const r = results[blending].image;
    expect(r.coveredRatio).toBeGreaterThan(0.3);
    expect(r.mean).toBeLessThanOrEqual(TOLERANCE.mean);
    expect(r.over8Ratio).toBeLessThanOrEqual(TOLERANCE.over8Ratio);
    expect(r.max).toBeLessThanOrEqual(TOLERANCE.max);
    expect(r.control.mean).toBeGreaterThan(4 * TOLERANCE.mean);
  },
);

test('"motion" draws the storm as it is at 03Z; "linear" draws the ghost', () => {
  const truth = results.truth.image.images.gpu;
  const motionOff = meanRgbDifference(results.motion.image.images.gpu, truth);
  const linearOff = meanRgbDifference(results.linear.image.images.gpu, truth);
  console.log(
    `ghost: mean RGB difference from the 03Z truth: motion ${motionOff.toFixed(2)}, linear ${linearOff.toFixed(2)}`,
  );
  expect(motionOff).toBeLessThan(linearOff / 2);
});
