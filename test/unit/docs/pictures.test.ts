// The pictures in docs/images/ are made by `npm run docs:pictures` (test/bench/docs-pictures/run.js), never by
// hand: the fusion goldens are copied in, so that the published docs hold them, and must stay the goldens' current
// bytes.
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";

const root = process.cwd();
const FUSION_GOLDENS = ["fused-oblique", "unfused-oblique", "combined-top", "combined-side-east"];
const SNAPSHOTS = ["hato-oblique.png", "hato-landfall-top.png", "hato-eyewall-grazing.png"];

test.each(FUSION_GOLDENS)("docs/images/fusion-%s.png is that render test's current golden", (name) => {
  const copy = readFileSync(join(root, "docs/images", `fusion-${name}.png`));
  const golden = readFileSync(join(root, "test/render/fusion/cases", name, "expected.png"));
  expect([name, copy.equals(golden) ? "current" : "stale: run npm run docs:pictures"]).toEqual([name, "current"]);
});

test("the demo's snapshots the docs show exist", () => {
  expect(SNAPSHOTS.filter((name) => !existsSync(join(root, "docs/images", name)))).toEqual([]);
});
