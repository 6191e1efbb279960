// Memory stays inside the budget under motion (issue 15): the volume and particles over a global tile set while the
// camera flies globe → storm → across the antimeridian → globe over 1,000 frames, under a GPU budget just above what
// the whole globe at level 0 needs (the field plans for four time steps of each of its three variables: 5.1 MB). The
// field's GPU bytes never pass the budget, the storm is drawn at the finest level, and the live WebGL objects stay
// flat: bricks reuse atlas slots as the view moves on, and an atlas that grows or shrinks is replaced, not added.
import { openHarness } from "../../support/harness.js";
import { makeSampleTiles } from "../../support/tiles.js";

let harness;
let result;
// Two pyramid levels of 1° cells (361 × 161, 6 × 3 bricks at the finest), six pressure levels.
const BUDGET = 6_000_000;

beforeAll(async () => {
  const manifest = await makeSampleTiles("fly-through", { bbox: "-180,-80,180,80", resolution: "1" });
  harness = await openHarness();
  ({ result } = await harness.run({
    width: 64,
    height: 48,
    module: "/test/render/field/fly-through-page.js",
    exportName: "runFlyThrough",
    spec: { manifest, frames: 1000, sampleEvery: 50, budgetBytes: BUDGET },
  }));
}, 600_000);
afterAll(async () => {
  await harness?.close();
});

test("resident GPU bytes stay within the budget on every frame of the flight", () => {
  console.log(
    `fly-through: worst ${(result.worstBytes / 1e6).toFixed(2)} MB of ${(BUDGET / 1e6).toFixed(2)}; ` +
      `levels at the stops ${result.stopLevels.map((s) => s.level).join(" ")}; bytes ${result.samples.map((s) => (s.gpu / 1e6).toFixed(2)).join(" ")}`,
  );
  expect(result.errors).toEqual([]);
  expect(result.glError).toBe(0);
  expect(result.worstBytes).toBeLessThanOrEqual(BUDGET);
  // The flight did change what is resident: at its stops (globe, storm, antimeridian, globe), once loaded, the storm
  // drew the finest level and the globe level 0.
  expect(result.stopLevels.map((stop) => stop.loaded)).toEqual([true, true, true, true]);
  expect(result.stopLevels[1].level).toBe(1);
  expect(result.stopLevels[0].level).toBe(0);
  expect(result.stopLevels[3].level).toBe(0);
});

test("the live WebGL objects stay flat: the end of the flight holds what its start held", () => {
  const start = result.samples[2].live;
  const end = result.samples.at(-1).live;
  console.log(
    `fly-through: live WebGL objects at frame 100 ${JSON.stringify(start)}, at the end ${JSON.stringify(end)}`,
  );
  expect(end).toEqual(start);
  for (const sample of result.samples.slice(2)) {
    expect(sample.live.Texture).toBeLessThanOrEqual(start.Texture);
  }
});
