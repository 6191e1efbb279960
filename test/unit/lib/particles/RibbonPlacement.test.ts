// The ribbon's placement pass without a GPU: how its texture's blocks are laid out (and the error past the GPU's
// maximum texture size), and when the pass runs: only when something it reads changed.
import { Cartesian2, Cartesian3 } from "cesium";
import { placementDefines, placementLayout, RibbonPlacement } from "../../../../lib/particles/RibbonPlacement";

test("the blocks stack in y: the trail's points, the head's ahead point and the colour", () => {
  // 4,096 particles (64 × 64), trail 12: 15 blocks, 960 texels high.
  expect(placementLayout(64, 64, 12, 16384)).toEqual({ trailLength: 12, blocks: 15, width: 64, height: 960 });
  // A million particles (1,024 × 1,024) reach 16,384 texels with 13 points.
  expect(placementLayout(1024, 1024, 13, 16384).height).toBe(16384);
});

test("a placement no texture holds is refused, naming what to change", () => {
  expect(() => placementLayout(1024, 1024, 14, 16384)).toThrow(
    /ribbon's 17 blocks of 1024 × 1024 texels \(trailLength 14 \+ 3\).*17408 texels high.*maximum texture size 16384.*trailStyle "head"/,
  );
});

test("the layout's defines name the blocks after the trail's points", () => {
  expect(placementDefines(12)).toEqual(["TRAIL_LENGTH 12", "AHEAD_BLOCK 13", "COLOR_BLOCK 14"]);
});

test("the pass runs when an input changed and not again until one does", () => {
  const inputs = {
    heightMap: new Cartesian2(30, 0),
    mapProjection: new Cartesian2(0, 6378137),
    speedRangeMps: new Cartesian2(0, 60),
    opacity: 0.9,
    headSlot: 3,
  };
  const placement = new RibbonPlacement(
    {},
    inputs,
    () => undefined,
    () => undefined,
  );
  placement.setOrigin(new Cartesian3(-2.4e6, 5.4e6, 2.4e6));
  const frame = { stateVersion: 7, morphTime: 1, rampVersion: 1 };
  const runs = () =>
    placement.commandIfStale(inputs, frame.stateVersion, frame.morphTime, frame.rampVersion) !== undefined;
  expect(runs()).toBe(true);
  // The camera is not an input: a frame with the same state, heights, mode and colours places nothing.
  expect(runs()).toBe(false);
  const changes: [string, () => void][] = [
    ["a step or an upload (the state's version)", () => frame.stateVersion++],
    ["the morph", () => (frame.morphTime = 0.5)],
    ["the colour ramp", () => frame.rampVersion++],
    ["the height exaggeration", () => (inputs.heightMap.x = 10)],
    ["the map projection", () => (inputs.mapProjection.x = 1)],
    ["the speed range", () => (inputs.speedRangeMps.y = 70)],
    ["the opacity", () => (inputs.opacity = 0.5)],
    ["the trail's head slot", () => (inputs.headSlot = 4)],
    ["the origin", () => placement.setOrigin(new Cartesian3(1, 2, 3))],
  ];
  for (const [what, change] of changes) {
    change();
    expect([what, runs(), runs()]).toEqual([what, true, false]);
  }
  // The origin's two float32 halves add up to it exactly.
  const { originHigh: high, originLow: low } = placement;
  expect([high.x + low.x, high.y + low.y, high.z + low.z]).toEqual([1, 2, 3]);
  // New textures: the next frame places again.
  placement.invalidate();
  expect(runs()).toBe(true);
  placement.destroy();
});
