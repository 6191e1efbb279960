// `npm run snapshot`: the demo rendered headless into a PNG, with the time and camera from the command line.
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { PNG } from "pngjs";
import { parseSnapshotArgs, snapshot, DEFAULT_CAMERA } from "../../../examples/snapshot.js";
import { diffImages } from "../../support/compare.js";

let dir;
beforeAll(() => {
  dir = mkdtempSync(path.join(os.tmpdir(), "cesium-typhoon-snapshot-"));
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

test("the command line is checked, each mistake named", () => {
  expect(parseSnapshotArgs(["--out", "a.png"])).toMatchObject({ camera: DEFAULT_CAMERA, width: 640, height: 480 });
  expect(
    parseSnapshotArgs(["--out", "a.png", "--camera", "113.5,22,300000,10,-40", "--size", "320x240"]),
  ).toMatchObject({
    camera: { longitude: 113.5, latitude: 22, height: 300000, heading: 10, pitch: -40 },
    width: 320,
    height: 240,
  });
  expect(() => parseSnapshotArgs([])).toThrow("--out FILE.png is required");
  expect(() => parseSnapshotArgs(["--out", "a.jpg"])).toThrow("must end in .png");
  expect(() => parseSnapshotArgs(["--out", "a.png", "--time", "yesterday"])).toThrow("--time yesterday is not an ISO");
  expect(() => parseSnapshotArgs(["--out", "a.png", "--camera", "1,2"])).toThrow("--camera 1,2 must be");
  expect(() => parseSnapshotArgs(["--out", "a.png", "--camera", "1,95,1000"])).toThrow("|lat| ≤ 90");
  expect(() => parseSnapshotArgs(["--out", "a.png", "--size", "10x10"])).toThrow("--size 10x10");
  expect(() => parseSnapshotArgs(["--out", "a.png", "--frames", "3"])).toThrow("unknown option --frames");
  expect(() => parseSnapshotArgs(["--out", "a.png", "--particles", "-3"])).toThrow("--particles -3 must be");
});

test("two times of the storm give two PNGs of the asked size that differ where the storm moved", async () => {
  const shot = async (name, time) => {
    const out = path.join(dir, name);
    const result = await snapshot({
      ...parseSnapshotArgs(["--out", out, "--time", time, "--size", "200x150", "--particles", "512"]),
      settleFrames: 6,
    });
    expect(result.problems).toEqual([]);
    return PNG.sync.read(readFileSync(out));
  };
  const early = await shot("early.png", "2017-08-22T06:00:00Z");
  const landfall = await shot("landfall.png", "2017-08-23T06:00:00Z");
  expect([early.width, early.height]).toEqual([200, 150]);
  // The storm moved some 400 km between the two: a large part of the picture changed.
  expect(diffImages(landfall, early, { threshold: 0.1, maxDiffRatio: 0 }).ratio).toBeGreaterThan(0.01);
});
