import { compareWithGolden, DEFAULT_TOLERANCE, diffImages } from "../../support/compare.js";
import { listCases, openSession } from "../../support/render-session.js";

/** @type {Awaited<ReturnType<typeof openSession>>} */
let session;
beforeAll(async () => {
  session = await openSession();
});
afterAll(async () => {
  await session?.close();
});

const cases = listCases("globe");

describe.each(cases)("globe/$name", ({ dir, spec }) => {
  /** @type {Awaited<ReturnType<typeof session.render>>} */
  let rendered;
  beforeAll(async () => {
    rendered = await session.render(spec);
  });

  test("renders with no page, console or WebGL error", () => {
    expect(rendered.problems).toEqual([]);
  });

  test("draws the globe at the canvas size the case asks for", () => {
    expect([rendered.image.width, rendered.image.height]).toEqual([spec.width, spec.height]);
  });

  test("matches its golden image", () => {
    const result = compareWithGolden(dir, rendered.image, spec.tolerance ?? DEFAULT_TOLERANCE);
    if (!result.ok) throw new Error(result.message);
  });

  // The tolerance must still catch a real change: the same scene with the
  // camera moved by 0.5° of longitude (about 50 km, a few pixels here) fails.
  test("the tolerance catches a camera moved by 0.5°", async () => {
    const moved = await session.render({ ...spec, camera: { ...spec.camera, longitude: spec.camera.longitude + 0.5 } });
    const result = diffImages(moved.image, rendered.image, spec.tolerance ?? DEFAULT_TOLERANCE);
    expect(result.ok).toBe(false);
  });
});
