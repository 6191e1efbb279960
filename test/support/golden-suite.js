// The golden-image cases of one feature folder as a jest suite: each case renders once and must come out clean
// and match its expected.png within its tolerance. Returns the cases and their renders for further checks.
import { compareWithGolden, DEFAULT_TOLERANCE } from "./compare.js";
import { listCases } from "./render-session.js";

/**
 * @param {string} feature folder under test/render holding cases/<case>/scene.json
 * @param {() => { render(spec: any): Promise<any> }} session the open session (read when the cases run)
 */
export function describeGoldenCases(feature, session) {
  const cases = listCases(feature);
  /** @type {Record<string, any>} */
  const rendered = {};
  describe.each(cases)(`${feature}/$name`, ({ name, dir, spec }) => {
    beforeAll(async () => {
      rendered[name] = await session().render(spec);
    });

    test("renders with no page, console or WebGL error", () => {
      expect(rendered[name].problems).toEqual([]);
    });

    test("matches its golden image", () => {
      const result = compareWithGolden(dir, rendered[name].image, spec.tolerance ?? DEFAULT_TOLERANCE);
      if (!result.ok) throw new Error(result.message);
    });
  });
  return { cases, rendered };
}
