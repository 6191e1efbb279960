// Faults in a live scene (issue 9, browser side): tiles failing in every way, a lost WebGL context, clocks outside
// the data's times, backwards and jumping. The page side is page.js. Nothing here races the clock: the good tiles
// reach the faulty field from memory, and the tile that hangs is held by the test server until the field's own
// timeout gives up on it.
import { readdirSync } from "node:fs";
import path from "node:path";
import { openHarness } from "../../support/harness.js";
import { REPO_ROOT } from "../../support/server.js";
import { makeSampleTiles } from "../../support/tiles.js";

/** The tile that hangs: w at time index 2 (every level and tile of it). */
const HUNG_TILE = /\/w\/2\/\d+\/\d+_\d+\.png$/;

let harness;
let manifestUrl;
/** Every tile but the hung one, relative to the manifest: the page serves them to the fields from memory. */
let tilePaths;
beforeAll(async () => {
  manifestUrl = await makeSampleTiles("fine", { resolution: "0.5" });
  const tilesDir = path.join(REPO_ROOT, path.dirname(manifestUrl));
  tilePaths = readdirSync(tilesDir, { recursive: true })
    .map((file) => String(file).split(path.sep).join("/"))
    .filter((file) => file.endsWith(".png") && !HUNG_TILE.test(`/${file}`));
  harness = await openHarness();
  harness.server.hold(HUNG_TILE);
});
afterAll(async () => {
  await harness?.close();
});

async function inPage(name) {
  const { result, problems } = await harness.run({
    width: 160,
    height: 120,
    module: "/test/browser/live-faults/page.js",
    exportName: name,
    spec: { manifestUrl, tilePaths },
  });
  return { ...result, problems };
}

test("tiles that 404, arrive corrupted, have the wrong size or hang are retried, reported once each, and the last good data stays on screen", async () => {
  const result = await inPage("runTileFailures");
  console.log(
    JSON.stringify({ phases: result.phases, reports: result.reports.map((r) => r.message), problems: result.problems }),
  );
  // A connection dropped twice, then delivered: retried with backoff, shown, never reported.
  expect(result.firstPair).toBe(true);
  expect(result.speedOneRequests).toBe(3);
  expect(result.reportsAboutRecovered).toBe(0);
  // Each variable's failing tile is reported once, after all 4 tries, naming the tile and the cause.
  const byTile = Object.fromEntries(result.reports.map((r) => [r.url, r]));
  expect(Object.keys(byTile).sort()).toEqual(["speed/2/0/0_0.png", "u/2/0/0_0.png", "v/2/0/0_0.png", "w/2/0/0_0.png"]);
  expect(result.reports).toHaveLength(4);
  for (const report of result.reports) {
    expect(report.kind).toBe("tile");
    expect(report.attempts).toBe(4);
  }
  expect(byTile["speed/2/0/0_0.png"].message).toMatch(/HTTP 404/);
  expect(byTile["w/2/0/0_0.png"].message).toMatch(/did not arrive within 300 ms/);
  expect(byTile["u/2/0/0_0.png"].message).not.toMatch(/HTTP/);
  expect(byTile["v/2/0/0_0.png"].message).not.toMatch(/HTTP/);
  // Each try of the hung tile reached the server and was held there, unanswered, until the field aborted it; those
  // aborted requests are the only requests that failed.
  const held = harness.server.held();
  expect(held.length).toBeGreaterThanOrEqual(4);
  expect(held.filter((url) => !HUNG_TILE.test(url))).toEqual([]);
  const aborted = (problem) => problem.startsWith("request failed: ") && HUNG_TILE.test(problem.split(" ")[2]);
  expect(result.problems.filter(aborted).length).toBeGreaterThanOrEqual(4);
  expect(result.problems.filter((problem) => !aborted(problem))).toEqual([]);
  // The field keeps the last complete pair (steps 0 and 1) and shows step 1 at full weight: the image equals a
  // clean field's at 03:00.
  expect(result.shownTimes).toEqual([0, 1, 1]);
  expect(result.cleanShown).toBe(true);
  expect(result.difference.differing).toBe(0);
  expect(result.particlesKeptStepping).toBe(true);
  // No unhandled rejection, no exception out of update() (Cesium would report it as a render error).
  expect(result.trouble).toEqual({ unhandledRejections: [], renderErrors: [] });
  expect(result.glError).toBe(0);
});

test("a lost WebGL context: the primitives stop issuing commands without throwing, and the field says so once", async () => {
  const result = await inPage("runContextLoss");
  console.log(JSON.stringify({ ...result, problems: result.problems.length }));
  expect(result.drawing).toBe(true);
  expect(result.contextLost).toBe(true);
  expect(result.thrown).toEqual([]);
  expect(result.stepsAfterLoss).toBe(0);
  expect(result.reports).toHaveLength(1);
  expect(result.reports[0].kind).toBe("context-lost");
  expect(result.reports[0].message).toMatch(/WebGL context was lost/);
  expect(result.ourRenderErrors).toEqual([]);
  expect(result.unhandledRejections).toEqual([]);
});

test("clock before the first and after the last step: clamp shows the end step, hide shows nothing; backwards and a jump are safe", async () => {
  const result = await inPage("runTimeEdges");
  console.log(JSON.stringify({ clamp: result.clamp, hide: result.hide, backwards: result.backwards }));
  // The volume is really there at the first step.
  expect(result.clamp.firstVsBare.differing).toBeGreaterThan(100);
  expect(result.clamp.beforeVsFirst.differing).toBe(0);
  expect(result.clamp.afterVsLast.differing).toBe(0);
  expect(result.hide.beforeVsBare.differing).toBe(0);
  expect(result.hide.afterVsBare.differing).toBe(0);
  // Backwards: one step per frame, every frame; after the jump every particle is alive.
  const { steps, aliveAfterJump, count } = result.backwards;
  for (let i = 1; i < steps.length; i++) expect(steps[i]).toBe(steps[i - 1] + 1);
  expect(aliveAfterJump).toBe(count);
  expect(result.trouble).toEqual({ unhandledRejections: [], renderErrors: [] });
  expect(result.problems).toEqual([]);
  expect(result.glError).toBe(0);
});
