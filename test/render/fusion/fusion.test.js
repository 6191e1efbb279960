// Golden images of the fused sample typhoon (paper Supplementary Fig. 7A–C and 8A–B): fused from the south, the
// same view unfused, and the combined top and side views. Also checks that fusion and λ change the oblique view;
// the probes (probes.test.js) measure what they change it to.
import { DEFAULT_TOLERANCE, diffImages } from "../../support/compare.js";
import { describeGoldenCases } from "../../support/golden-suite.js";
import { openSession } from "../../support/render-session.js";
import { makeSampleTiles } from "../../support/tiles.js";

/** @type {Awaited<ReturnType<typeof openSession>>} */
let session;
beforeAll(async () => {
  await makeSampleTiles("fine", { resolution: "0.5" });
  session = await openSession();
});
afterAll(async () => {
  await session?.close();
});

const { cases, rendered } = describeGoldenCases("fusion", () => session);

describe("what the goldens show", () => {
  const byName = Object.fromEntries(cases.map((c) => [c.name, c.spec]));

  test("fusion on and off differ (particles behind the eyewall are hidden only when fused)", () => {
    const result = diffImages(rendered["fused-oblique"].image, rendered["unfused-oblique"].image, DEFAULT_TOLERANCE);
    console.log(`fused vs unfused oblique: ${result.message}`);
    expect(result.ok).toBe(false);
  });

  test("λ = 1 changes the fused view (particles behind the volume keep their full colour)", async () => {
    const spec = byName["fused-oblique"];
    const lambda1 = await session.render({
      ...spec,
      options: { ...spec.options, volume: { ...spec.options.volume, fusionLambda: 1 } },
    });
    expect(lambda1.problems).toEqual([]);
    const strict = { threshold: 0.1, maxDiffRatio: 1 };
    const toFused = diffImages(lambda1.image, rendered["fused-oblique"].image, strict).diffPixels;
    console.log(`λ = 1: ${toFused} pixels differ from the fused view (λ = 0)`);
    expect(toFused).toBeGreaterThan(100);
  });
});
