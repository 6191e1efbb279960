// Render states come from Cesium's cache, which counts references per description: every state the library takes
// must leave the cache as it found it once released, or each primitive made and destroyed leaks an entry.
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { BlendingState } from "cesium";
import { ContextLimits, releaseRenderState, RenderState, renderStateFromCache } from "../../../../lib/cesium/renderer";

/** Cesium's cache, reached through its test hook (RenderState is private in Cesium.d.ts). */
const cacheSize = () =>
  Object.keys((RenderState as unknown as { getCache(): Record<string, unknown> }).getCache()).length;

// Render states are validated against the context's line-width limits, which no context has set in Node.
const limits = ContextLimits as unknown as Record<string, number>;
let saved: number[];
beforeAll(() => {
  saved = [limits._minimumAliasedLineWidth, limits._maximumAliasedLineWidth];
  limits._minimumAliasedLineWidth = 1;
  limits._maximumAliasedLineWidth = 1;
});
afterAll(() => {
  limits._minimumAliasedLineWidth = saved[0];
  limits._maximumAliasedLineWidth = saved[1];
});

test("states taken and released, shared or not, leave Cesium's cache as it was", () => {
  const before = cacheSize();
  const blend = () => ({ depthTest: { enabled: false }, blending: BlendingState.PRE_MULTIPLIED_ALPHA_BLEND });
  // Two owners with equal descriptions share one state; a third owner has its own.
  const first = renderStateFromCache(blend());
  const second = renderStateFromCache(blend());
  const other = renderStateFromCache({ depthTest: { enabled: true }, depthMask: true });
  expect(second).toBe(first);
  expect(cacheSize()).toBeGreaterThan(before);
  releaseRenderState(first);
  expect(cacheSize()).toBeGreaterThan(before); // the second owner still holds it
  releaseRenderState(second);
  releaseRenderState(other);
  expect(cacheSize()).toBe(before);
});

test("releasing a state the adapter did not make is a caller bug, named", () => {
  const foreign = RenderState.fromCache({ depthMask: false });
  expect(() => releaseRenderState(foreign)).toThrow(
    "releaseRenderState: the state was not made by renderStateFromCache.",
  );
});

test("no module outside lib/cesium/ takes a render state from Cesium's cache directly", () => {
  const lib = join(process.cwd(), "lib");
  const offenders = (readdirSync(lib, { recursive: true }) as string[])
    .filter((file) => file.endsWith(".ts") && !file.startsWith("cesium"))
    .filter((file) => readFileSync(join(lib, file), "utf8").includes("RenderState.fromCache"));
  expect(offenders).toEqual([]);
});
