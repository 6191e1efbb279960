// @ts-check
// npm run docs:pictures: renders the pictures in docs/images/ with the snapshot tool (the demo page, headless),
// and copies in the render tests' goldens the docs show, so no picture in the docs is made by hand and the
// published package holds every picture its docs link to. Each picture names its time and camera here.
import { copyFileSync, mkdirSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { snapshot } from "../../../examples/snapshot.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const IMAGES = path.join(ROOT, "docs/images");
const FUSION_CASES = path.join(ROOT, "test/render/fusion/cases");

/** Goldens of the fusion cases (test/render/fusion/cases/, 320×240), shown in README.md and docs/fusion.md. */
const GOLDENS = ["fused-oblique", "unfused-oblique", "combined-top", "combined-side-east"];

/** @type {{ name: string, time: string, camera: import("../../../examples/snapshot.js").Camera }[]} */
export const PICTURES = [
  {
    name: "hato-oblique.png",
    time: "2017-08-23T00:00:00Z",
    camera: { longitude: 114, latitude: 12.5, height: 1_600_000, heading: 0, pitch: -50 },
  },
  {
    name: "hato-landfall-top.png",
    time: "2017-08-23T04:00:00Z",
    camera: { longitude: 113.4, latitude: 21.9, height: 2_400_000, heading: 0, pitch: -90 },
  },
  {
    name: "hato-eyewall-grazing.png",
    time: "2017-08-22T12:00:00Z",
    camera: { longitude: 117.3, latitude: 18.3, height: 150_000, heading: 0, pitch: -15 },
  },
];

mkdirSync(IMAGES, { recursive: true });
for (const name of GOLDENS) {
  copyFileSync(path.join(FUSION_CASES, name, "expected.png"), path.join(IMAGES, `fusion-${name}.png`));
  console.log(`docs:pictures: copied the golden of fusion/${name}`);
}
for (const picture of PICTURES) {
  const result = await snapshot({
    out: path.join(IMAGES, picture.name),
    time: picture.time,
    camera: picture.camera,
    width: 640,
    height: 400,
    particles: undefined,
    settleFrames: 40,
  });
  for (const problem of result.problems) console.warn(`docs:pictures: ${picture.name}: ${problem}`);
  console.log(`docs:pictures: wrote ${path.relative(process.cwd(), result.out)}`);
}
