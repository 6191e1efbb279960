// The volume inside Cesium's frame: what it draws when hidden, off screen and in
// pick passes, pick(), the legend, resolution changes, and that 100 create /
// destroy cycles leave no WebGL object behind.
import { openHarness } from "../../support/harness.js";
import { makeSampleTiles } from "../../support/tiles.js";

let result;
let problems;
beforeAll(async () => {
  const manifest = await makeSampleTiles("sample");
  const harness = await openHarness();
  try {
    ({ result, problems } = await harness.run({
      width: 96,
      height: 72,
      module: "/test/render/volume/lifecycle-page.js",
      exportName: "runLifecycle",
      spec: {
        width: 96,
        height: 72,
        time: "2017-08-23T03:00:00Z",
        camera: { longitude: 114, latitude: 21, height: 2.5e6 },
        manifest,
        cycles: 100,
        volume: {
          valueRange: [0, 40],
          maximumSamples: 32,
          opacityStops: [
            { position: 0, opacity: 0.1 },
            { position: 1, opacity: 0.5 },
          ],
          pickOpacity: 0.2,
        },
      },
    }));
  } finally {
    await harness.close();
  }
});

test("no page, console or WebGL error", () => {
  expect(problems).toEqual([]);
  expect(result.glError).toBe(0);
});

test("hidden it draws nothing; shown, one full-screen pass; with edges, two", () => {
  expect(result.drawsHidden).toBe(0);
  expect(result.drawsShown).toBe(1);
  expect(result.drawsEdges).toBe(2);
});

test("off screen it draws nothing, and pick passes draw nothing of it", () => {
  expect(result.drawsOffScreen).toBe(0);
  expect(result.pickPassExtraDraws).toBe(0);
});

test("pick() finds the storm under the centre with the field's value there, and nothing outside the domain", () => {
  const p = result.pickCentre;
  expect(p).toBeDefined();
  expect(Math.abs(p.longitude - 114)).toBeLessThan(3);
  expect(Math.abs(p.latitude - 21)).toBeLessThan(3);
  expect(p.height).toBeGreaterThan(0);
  expect(p.height).toBeLessThan(12_000);
  expect(p.value).toBeGreaterThan(0);
  expect(p.value).toBeCloseTo(result.sampleAtPick, 3);
  expect(result.pickOutside).toBeNull();
});

test("the legend draws blue at the low end, red at the high end, and labels", () => {
  const [r0, , b0] = result.legendLeft;
  const [r1, , b1] = result.legendRight;
  expect(b0).toBeGreaterThan(200);
  expect(r0).toBeLessThan(50);
  expect(r1).toBeGreaterThan(200);
  expect(b1).toBeLessThan(50);
  expect(result.legendLabelPixels).toBeGreaterThan(20);
});

test("resolutionScale 0.5 halves the drawing buffer the passes draw into", () => {
  expect(result.halfBuffer).toEqual([48, 36]);
});

test("100 create/destroy cycles leave no texture, framebuffer, program or buffer behind", () => {
  expect(result.destroyed).toBe(true);
  // Cesium itself frees one program of its own during the first cycles (a decrease, not a leak): allow fewer,
  // never more, and after that the count is exactly steady.
  for (const kind of Object.keys(result.liveBefore))
    expect(result.liveAfter[kind]).toBeLessThanOrEqual(result.liveBefore[kind]);
  expect(result.liveAfterMore).toEqual(result.liveAfter);
});
