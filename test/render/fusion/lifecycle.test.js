// The fusion group's life cycle (issue 6, GPU hygiene): update order does not change the image, an explicit group
// frees its framebuffers and program with the last primitive that uses it, its framebuffer follows the drawing
// buffer (resolutionScale), and create / destroy cycles of both primitives leave the live WebGL objects level.
// Also logs the frame time fused and unfused (a figure for docs/fusion.md, not an assertion).
import { openHarness } from "../../support/harness.js";
import { SLAB_MANIFEST_URL, writeSlabTiles } from "../../support/tiles.js";

let harness;
beforeAll(async () => {
  await writeSlabTiles();
  harness = await openHarness();
});
afterAll(async () => {
  await harness?.close();
});

test("order, ownership and leaks of the shared depth framebuffer", async () => {
  const { result, problems } = await harness.run({
    width: 160,
    height: 120,
    module: "/test/render/fusion/probe-page.js",
    exportName: "runLifecycle",
    spec: { width: 160, height: 120, manifestUrl: SLAB_MANIFEST_URL, cycles: 20 },
  });
  expect(problems).toEqual([]);
  expect(result.errors).toEqual([]);
  expect(result.glError).toBe(0);
  // Volume first or particles first in scene.primitives: the same pixels, to the byte.
  expect(result.pixels).toBe(160 * 120 * 4);
  expect(result.differing).toBe(0);
  // Colour, packed depth and depth-test textures with their framebuffer, and the scene-depth copy with its own,
  // while either primitive lives; the present program only once particles draw without a volume.
  expect(result.groupCounts.bothAlive).toEqual({ textures: 4, framebuffers: 2, programs: 0 });
  expect(result.groupCounts.particlesAlive).toEqual({ textures: 4, framebuffers: 2, programs: 1 });
  expect(result.sizes.full).toEqual(result.sizes.drawingBuffer);
  expect(result.sizes.half).toEqual(result.sizes.halfDrawingBuffer);
  expect(result.sizes.half[0]).toBeLessThan(result.sizes.full[0]);
  console.log(
    `frame time, median of 12 at 160×120 (SwiftShader): fused ${result.frameMs.fused.toFixed(1)} ms, ` +
      `unfused ${result.frameMs.unfused.toFixed(1)} ms`,
  );
  expect(result.groupCounts.noneAlive).toEqual({ textures: 0, framebuffers: 0, programs: 0 });
  // The counter sees the cycles' objects (each cycle makes its framebuffer, textures and programs anew)...
  expect(result.created.Framebuffer).toBeGreaterThanOrEqual(result.liveAfter.length);
  expect(result.created.Texture).toBeGreaterThanOrEqual(2 * result.liveAfter.length);
  // ...and none of them outlives its cycle.
  const settled = result.liveAfter.slice(5);
  for (const kind of ["Texture", "Framebuffer", "Buffer", "VertexArray", "Renderbuffer"]) {
    expect([kind, ...new Set(settled.map((live) => live[kind]))]).toEqual([kind, result.liveAfter[5][kind]]);
  }
  expect(Math.max(...settled.map((live) => live.Program))).toBeLessThanOrEqual(result.liveAfter[5].Program);
  console.log(
    `live WebGL objects after cycle 5 and ${result.liveAfter.length - 1}: ${JSON.stringify([result.liveAfter[5], result.liveAfter.at(-1)])}`,
  );
});
