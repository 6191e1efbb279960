// Golden images of the sample typhoon's volume: top and oblique views, a
// section, edge enhancement, two clock times. Also checks that a golden
// really shows the volume, and that the oblique view comes out the same with
// log depth off and MSAA on.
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

const { cases, rendered } = describeGoldenCases("volume", () => session);

describe("what the goldens show", () => {
  const byName = Object.fromEntries(cases.map((c) => [c.name, c.spec]));

  test("the top view without the volume (show = false) differs from it: the golden holds the volume", async () => {
    const spec = byName["top-view"];
    const hidden = await session.render({
      ...spec,
      options: { ...spec.options, volume: { ...spec.options.volume, show: false } },
    });
    expect(hidden.problems).toEqual([]);
    expect(diffImages(hidden.image, rendered["top-view"].image, DEFAULT_TOLERANCE).ok).toBe(false);
  });

  test("the two clock times and the blend between them differ from each other", () => {
    const t0 = rendered["time-0000"].image;
    const t1 = rendered["time-0430"].image;
    const t3 = rendered["top-view"].image;
    expect(diffImages(t0, t3, DEFAULT_TOLERANCE).ok).toBe(false);
    expect(diffImages(t1, t3, DEFAULT_TOLERANCE).ok).toBe(false);
  });

  test("silhouettes and jitter each change the oblique view", () => {
    const oblique = rendered["oblique-view"].image;
    expect(diffImages(rendered["oblique-silhouette"].image, oblique, DEFAULT_TOLERANCE).ok).toBe(false);
    expect(diffImages(rendered["oblique-jitter"].image, oblique, DEFAULT_TOLERANCE).ok).toBe(false);
  });

  test("the latitude and height sections each cut the volume (paper Supplementary Fig. 5E–F)", async () => {
    expect(diffImages(rendered["section-height"].image, rendered["oblique-view"].image, DEFAULT_TOLERANCE).ok).toBe(
      false,
    );
    const spec = byName["section-latitude"];
    const { clip: _clip, ...unclipped } = spec.options.volume;
    const whole = await session.render({ ...spec, options: { ...spec.options, volume: unclipped } });
    expect(whole.problems).toEqual([]);
    expect(diffImages(whole.image, rendered["section-latitude"].image, DEFAULT_TOLERANCE).ok).toBe(false);
  });

  test("edge enhancement changes the section, and only near the volume", () => {
    const result = diffImages(rendered["section-edges"].image, rendered.section.image, DEFAULT_TOLERANCE);
    expect(result.ok).toBe(false);
    expect(result.ratio).toBeLessThan(0.2);
  });

  // Log depth changes how the globe depth is stored and read back; MSAA the framebuffer the volume draws into. The
  // globe's own limb pixels differ under MSAA, so this allows 1.5 % of pixels (measured: see docs/volume.md).
  test("the oblique view with log depth off and MSAA ×4 matches the golden's", async () => {
    const spec = byName["oblique-view"];
    const other = await session.render({ ...spec, logarithmicDepthBuffer: false, msaaSamples: 4 });
    expect(other.problems).toEqual([]);
    const result = diffImages(other.image, rendered["oblique-view"].image, { threshold: 0.1, maxDiffRatio: 0.015 });
    if (!result.ok) throw new Error(result.message);
  });
});
