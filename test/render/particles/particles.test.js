// Golden images of WindParticlePrimitive over the sample typhoon (fixed seed, time and frames), from above and
// obliquely, with straight and Bézier-smoothed trails, in 2D (Geographic and Web Mercator) and Columbus view; plus
// log depth off and MSAA against the same goldens.
import { readFileSync, rmSync } from "node:fs";
import { PNG } from "pngjs";
import path from "node:path";
import { DEFAULT_TOLERANCE, diffImages } from "../../support/compare.js";
import { describeGoldenCases } from "../../support/golden-suite.js";
import { openSession } from "../../support/render-session.js";
import { REPO_ROOT } from "../../support/server.js";
import { writeParticleSampleTiles } from "../../support/tiles.js";

const WORK = path.join(REPO_ROOT, ".tmp/render-particles-typhoon");

/** @type {Awaited<ReturnType<typeof openSession>>} */
let session;
beforeAll(async () => {
  await writeParticleSampleTiles(WORK);
  session = await openSession();
});
afterAll(async () => {
  await session?.close();
  rmSync(WORK, { recursive: true, force: true });
});

const { cases } = describeGoldenCases("particles", () => session);

// The particles must be what the goldens show: the same scene with show = false differs from the golden.
test("with show = false the top view loses what its golden shows", async () => {
  const top = cases.find((c) => c.name === "typhoon-top");
  const hidden = await session.render({
    ...top.spec,
    options: { ...top.spec.options, particles: { ...top.spec.options.particles, show: false } },
  });
  expect(hidden.problems).toEqual([]);
  const golden = PNG.sync.read(readFileSync(path.join(top.dir, "expected.png")));
  const result = diffImages(hidden.image, golden, top.spec.tolerance ?? DEFAULT_TOLERANCE);
  expect(result.ok).toBe(false);
  expect(result.ratio).toBeGreaterThan(0.05);
});

const oblique = cases.find((c) => c.name === "typhoon-oblique");
/** The oblique golden, read (never written) by the variants below. */
const obliqueGolden = () => PNG.sync.read(readFileSync(path.join(oblique.dir, "expected.png")));

test("with log depth off the oblique view matches the same golden (log depth on)", async () => {
  const rendered = await session.render({ ...oblique.spec, logarithmicDepthBuffer: false });
  expect(rendered.problems).toEqual([]);
  const result = diffImages(rendered.image, obliqueGolden(), { threshold: 0.1, maxDiffRatio: 0.01 });
  if (!result.ok) throw new Error(result.message);
});

test("with MSAA ×4 the oblique view renders without error and stays close to the golden", async () => {
  const rendered = await session.render({ ...oblique.spec, msaaSamples: 4 });
  expect(rendered.problems).toEqual([]);
  const result = diffImages(rendered.image, obliqueGolden(), { threshold: 0.2, maxDiffRatio: 0.03 });
  if (!result.ok) throw new Error(result.message);
});

test("Bézier smoothing changes the trails: the smoothed and straight top-view goldens differ", () => {
  // Seen from above the trails are long and curved around the eye; smoothing moved 0.47 % of the pixels past
  // the colour threshold when these goldens were made (the oblique view, with shorter trails on screen: 0.11 %).
  const read = (name) => PNG.sync.read(readFileSync(path.join(cases.find((c) => c.name === name).dir, "expected.png")));
  const result = diffImages(read("typhoon-top-smooth"), read("typhoon-top"), DEFAULT_TOLERANCE);
  expect(result.ok).toBe(false);
});

test("the map projection shows: the Web Mercator and Geographic 2D goldens differ, and 2D differs from 3D", () => {
  // Particles drawn through the wrong projection (or the globe's positions in 2D) would match the other golden.
  const read = (name) => PNG.sync.read(readFileSync(path.join(cases.find((c) => c.name === name).dir, "expected.png")));
  const projections = diffImages(read("typhoon-2d-mercator"), read("typhoon-2d"), DEFAULT_TOLERANCE);
  console.log(`2D Web Mercator vs Geographic: ${projections.message}`);
  expect(projections.ok).toBe(false);
  expect(diffImages(read("typhoon-2d"), read("typhoon-top"), DEFAULT_TOLERANCE).ok).toBe(false);
});

test("zoomed out, the ribbon draws every 4th stored point and looks as the ribbon of every point does", async () => {
  // From 5,000 km a stored segment (150 s at the field's fastest 53 m/s: 8 km) is 0.48 px: trailDetailPx 3
  // draws every 4th of the 16 points (segments under 2 px), a fifth of the strip's vertices. The trails' shape on
  // screen must not change: against the same scene drawing every point, few of the pixels the particles draw
  // differ: 1.6 % when this test was written, where drawing the first 4 points only (trails a quarter as long)
  // differs in 4.5 %.
  const top = cases.find((c) => c.name === "typhoon-top");
  const far = {
    ...top.spec,
    camera: { ...top.spec.camera, height: 5_000_000 },
    options: {
      ...top.spec.options,
      particles: { ...top.spec.options.particles, particleCount: 2000, trailIntervalS: 150, speedFactor: 4500 },
    },
  };
  const withParticles = (particles) => ({
    ...far,
    options: { ...far.options, particles: { ...far.options.particles, ...particles } },
  });
  const strided = await session.render(far);
  const every = await session.render(withParticles({ trailDetailPx: 0 }));
  const hidden = await session.render(withParticles({ show: false }));
  for (const r of [strided, every, hidden]) expect(r.problems).toEqual([]);
  expect(strided.report.drawnPointStride).toBe(4);
  expect(every.report.drawnPointStride).toBe(1);
  const drawn = diffImages(hidden.image, every.image, DEFAULT_TOLERANCE).diffPixels;
  const changed = diffImages(strided.image, every.image, DEFAULT_TOLERANCE).diffPixels;
  console.log(`every 4th point against every point, from 5,000 km: ${changed} of the ${drawn} pixels drawn differ`);
  expect(drawn).toBeGreaterThan(1000);
  expect(changed / drawn).toBeLessThan(0.03);
});
