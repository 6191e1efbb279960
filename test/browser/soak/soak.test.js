// The soak run, short (issue 9): 600 frames of the sample scene while the clock is scrubbed and jumps, options
// change every 50 frames and both primitives are made anew every 200. `npm run soak` runs 10,000 frames and
// records the figures in docs/bench/soak.json (test/bench/soak/); the bounds (test/support/soak-bounds.js) are the
// same.
import { soakViolations } from "../../support/soak-bounds.js";
import { runSoakSession } from "../../support/soak-session.js";

test("600 frames: live WebGL objects, JS heap and field memory stay flat; no error", async () => {
  const result = await runSoakSession({ frames: 600, sampleEvery: 20, changeEvery: 50, remakeEvery: 200 });
  console.log(JSON.stringify({ msPerFrame: result.msPerFrame, summary: result.summary }));
  expect(result.summary.samples).toBeGreaterThanOrEqual(20);
  expect(soakViolations(result)).toEqual([]);
});
