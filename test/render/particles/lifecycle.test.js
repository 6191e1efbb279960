// The particle life cycle in a real browser over the sample typhoon: density stays even over a long run,
// destroy() frees every WebGL object over 100 create/destroy cycles, run-time option changes rebuild only what
// depends on them, and the particles stay on screen while u and v change time steps apart.
import { rmSync } from "node:fs";
import path from "node:path";
import { openHarness } from "../../support/harness.js";
import { REPO_ROOT } from "../../support/server.js";
import { writeParticleSampleTiles } from "../../support/tiles.js";

const WORK = path.join(REPO_ROOT, ".tmp/render-particles-lifecycle");

let harness;
beforeAll(async () => {
  await writeParticleSampleTiles(WORK);
  harness = await openHarness();
});
afterAll(async () => {
  await harness?.close();
  rmSync(WORK, { recursive: true, force: true });
});

async function inPage(name, spec) {
  const manifestUrl = `${harness.server.url}/.tmp/render-particles-lifecycle/tiles/manifest.json`;
  const { result, problems } = await harness.run({
    width: 160,
    height: 120,
    module: "/test/render/particles/lifecycle-page.js",
    exportName: name,
    spec: { ...spec, manifestUrl },
  });
  return { ...result, problems };
}

test("density stays even: after 2000 steps every one of 4 × 4 domain cells holds 0.7–1.3× its area's share", async () => {
  const result = await inPage("runDensity", { steps: 2000, count: 8192 });
  expect(result.problems).toEqual([]);
  expect(result.glError).toBe(0);
  expect(result.steps).toBeGreaterThanOrEqual(2000);
  const spread = (ratios) => Math.max(...ratios.map((r) => Math.abs(r - 1)));
  console.log(
    `density: alive ${result.first.alive} → ${result.last.alive} of 8192 (${result.msPerFrame.toFixed(0)} ms/frame); worst cell ${spread(result.first.ratios).toFixed(3)} → ${spread(result.last.ratios).toFixed(3)} from even`,
  );
  // No thinning out: (almost) every particle is alive at the end, as at the start.
  expect(result.last.alive).toBeGreaterThan(0.99 * 8192);
  // 8192 particles in 16 cells: about 512 each, Poisson noise ±4.4 %; 30 % catches real clumping or emptying.
  expect(spread(result.first.ratios)).toBeLessThan(0.3);
  expect(spread(result.last.ratios)).toBeLessThan(0.3);
});

test("in a view of part of the domain the particles stay on screen after 1000 frames, evenly spread", async () => {
  const count = 2048;
  const result = await inPage("runScreenDensity", { frames: 1000, count });
  // The same run without shedding crowded particles (densityRelaxationS 0): they gather where the air converges.
  const gathered = await inPage("runScreenDensity", { frames: 1000, count, options: { densityRelaxationS: 0 } });
  for (const run of [result, gathered]) {
    expect(run.problems).toEqual([]);
    expect(run.glError).toBe(0);
    expect(run.steps).toBeGreaterThanOrEqual(1000);
    expect(run.last.alive).toBeGreaterThan(0.99 * count);
  }
  const describe = ({ first, last }) => {
    const mean = last.onScreen / last.counts.length;
    return {
      onScreen: last.onScreen,
      cv: last.cv,
      sparsest: Math.min(...last.counts) / mean,
      densest: Math.max(...last.counts) / mean,
      text:
        `on screen ${first.onScreen} → ${last.onScreen} of ${count}; coefficient of variation over 4 × 4 cells ` +
        `${first.cv.toFixed(3)} → ${last.cv.toFixed(3)}; cells ${(Math.min(...last.counts) / mean).toFixed(2)}–` +
        `${(Math.max(...last.counts) / mean).toFixed(2)} × the mean; counts at the end ${last.counts.join(" ")}`,
    };
  };
  const even = describe(result);
  const off = describe(gathered);
  console.log(`screen density: ${even.text}\nwithout densityRelaxationS: ${off.text}`);
  // Particles that leave the view respawn in it: 2011 of 2048 were on screen at the end, 1962 without that
  // respawn (the rest lie in the view's longitude-latitude rectangle, beyond the screen's corners).
  expect(even.onScreen).toBeGreaterThan(0.97 * count);
  // Even: the coefficient of variation was 0.14 (Poisson noise alone, 128 a cell: 0.09; at the start 0.10), every
  // cell within 0.84–1.40 of the mean. Without shedding the eye's cell held 2.5 times the mean (the surface inflow
  // converges there; 0.42), so these bounds fail there.
  expect(even.cv).toBeLessThan(0.2);
  expect(even.sparsest).toBeGreaterThan(0.7);
  expect(even.densest).toBeLessThan(1.6);
  expect(off.cv).toBeGreaterThan(0.3);
  // Slow winds do not empty the screen even then: the sparsest cell (weak outer winds) held 0.71 of the mean.
  expect(off.sparsest).toBeGreaterThan(0.5);
});

test("100 create/render/destroy cycles leave no WebGL object behind", async () => {
  const result = await inPage("runCycles", { cycles: 100 });
  expect(result.problems).toEqual([]);
  expect(result.glError).toBe(0);
  expect(result.destroyedAll).toBe(true);
  // A leak grows with the cycles. Textures, framebuffers, buffers and vertex arrays stay exactly level from
  // cycle 10 on; programs may only fall (Cesium creates and frees a few of its own globe shaders lazily: the
  // counts went 9 … 8 with brief dips, never up).
  const settled = result.liveAfter.slice(10);
  for (const kind of ["Texture", "Framebuffer", "Buffer", "VertexArray", "Renderbuffer"]) {
    expect([kind, ...new Set(settled.map((live) => live[kind]))]).toEqual([kind, result.liveAfter[10][kind]]);
  }
  expect(Math.max(...settled.map((live) => live.Program))).toBeLessThanOrEqual(result.liveAfter[10].Program);
  console.log(
    `live WebGL objects after cycle 10 and 99: ${JSON.stringify([result.liveAfter[10], result.liveAfter[99]])}`,
  );
});

test("run-time option changes rebuild only what depends on them", async () => {
  const changes = [
    { widthPx: 3 },
    { speedFactor: 500 },
    { lifetimeRangeS: [3600, 7200] },
    {
      colorRamp: [
        { speedMps: 0, color: "white" },
        { speedMps: 30, color: "red" },
      ],
    },
    { levels: [1, 2] },
    { integrator: "euler" },
    { densityRelaxationS: 0 },
    { smoothTrails: true },
    { trailStyle: "head" },
    { trailStyle: "ribbon" },
    { trailLength: 24 },
    { particleCount: 512 },
  ];
  const result = await inPage("runOptionChanges", { changes });
  expect(result.problems).toEqual([]);
  expect(result.glError).toBe(0);
  const byName = Object.fromEntries(result.results.map((r) => [r.change, r]));
  for (const name of ["widthPx", "speedFactor", "lifetimeRangeS", "colorRamp", "levels"]) {
    expect([name, byName[name].programs, byName[name].textures]).toEqual([name, 0, 0]);
  }
  // One shader each; new textures only where the state's size changes (6 state, 1 trail and the ribbon's 1
  // placement texture).
  expect([byName.integrator.programs, byName.integrator.textures]).toEqual([1, 0]);
  // Shedding crowded particles off: the update shader without it; the density pass's target is kept.
  expect([byName.densityRelaxationS.programs, byName.densityRelaxationS.textures]).toEqual([1, 0]);
  expect([byName.smoothTrails.programs, byName.smoothTrails.textures]).toEqual([1, 0]);
  // Heads alone and back: one new shader, then the ribbon's again (cached); the state and trail textures are
  // kept, and the ribbon's placement texture, freed for heads, is made again.
  const styles = result.results.filter((r) => r.change === "trailStyle");
  expect(styles.map((r) => [r.programs, r.textures])).toEqual([
    [1, 0],
    [0, 1],
  ]);
  expect(byName.trailLength.textures).toBe(8);
  expect(byName.particleCount.textures).toBe(8);
  expect(byName.particleCount.count).toBe(512);
  // The simulation kept running through every change, and all particles are alive after each.
  for (const r of result.results) {
    expect(r.steps).toBe(2);
    expect(r.alive).toBe(r.count);
  }
  expect(result.hiddenSteps).toBe(0);
});

test("in requestRenderMode the particles ask for frames while the field loads and while they move, only then", async () => {
  const result = await inPage("runRequestRender", {});
  expect(result.problems).toEqual([]);
  expect(result.started).toBe(true);
  // Moving (speedFactor > 0): every frame asked for the next; paused (speedFactor 0) or the option off: none.
  expect(result.requested).toEqual([true, false, false]);
  expect(result.stepsWithoutAsking[0]).toBe(5);
  expect(result.stepsWithoutAsking[2]).toBe(0);
});

test("while u and v are at different time steps the particles stay on screen, unmoved, and then move on", async () => {
  const result = await inPage("runPairSwitch", {});
  expect(result.problems).toEqual([]);
  expect(result.lit).toBeGreaterThan(100);
  // Each held frame is the frame before, pixel for pixel: drawn where they were, not stepped with a torn wind.
  expect(result.heldFramesSame).toEqual([true, true, true]);
  expect(result.stepsWhileHeld).toBe(0);
  // Then on: the first frame after starts from rest (the held time is not jumped over), the next two step.
  expect(result.stepsAfter).toBe(2);
});
