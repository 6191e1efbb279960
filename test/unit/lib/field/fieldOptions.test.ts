// The field's options: one table, resolved before any fetch, messages naming `options.<name>`; and the level
// choice's pixel size, which must never reach the brick choice as NaN (it threw out of update() in 2D: issue 16).
import { DeveloperError } from "cesium";
import { FIELD_DEFAULTS, FIELD_OPTIONS, resolveFieldOptions } from "../../../../lib/field/fieldOptions";
import { metresPerPixelOf } from "../../../../lib/field/viewMetrics";

test("FIELD_DEFAULTS is read off FIELD_OPTIONS and an empty options object resolves to it", () => {
  const resolved = resolveFieldOptions({});
  for (const [name, spec] of Object.entries(FIELD_OPTIONS)) {
    expect(resolved[name as keyof typeof resolved]).toBe(spec.default);
    expect(FIELD_DEFAULTS[name as keyof typeof FIELD_DEFAULTS]).toBe(spec.default);
  }
  expect(FIELD_DEFAULTS).toMatchObject({
    gpuMemoryBudgetBytes: 256 * 1024 * 1024,
    timeMode: "clamp",
    pyramidsPerVariable: 4,
  });
  expect(resolveFieldOptions({ tileTimeoutMs: 5, fetch: async () => ({}) as never })).toMatchObject({
    tileTimeoutMs: 5,
  });
});

test.each([
  [{ tileTimeoutMs: 0 }, "TyphoonField.fromUrl: options.tileTimeoutMs must be a number > 0, got 0."],
  [{ gpuMemoryBudgetBytes: "1" }, 'options.gpuMemoryBudgetBytes must be a number > 0, got "1"'],
  [{ decodeWorkers: 17 }, "options.decodeWorkers must be an integer in [0, 16], got 17"],
  [{ decodeWorkerMinimumBytes: -1 }, "options.decodeWorkerMinimumBytes must be a number ≥ 0, got -1"],
  [{ timeMode: "loop" }, 'options.timeMode must be one of "clamp", "hide", got "loop"'],
  [{ preferFloatTextures: 1 }, "options.preferFloatTextures must be true or false, got 1"],
  [{ tileTimeOut: 5 }, "options.tileTimeOut must be a known option, got 5"],
])("%j is a DeveloperError naming the option", (options, message) => {
  expect(() => resolveFieldOptions(options as never)).toThrow(DeveloperError);
  expect(() => resolveFieldOptions(options as never)).toThrow(message);
});

describe("metresPerPixelOf never hands the level choice NaN", () => {
  const context = { drawingBufferWidth: 100, drawingBufferHeight: 50 };
  const camera = (frustum: object, height: number) => ({ frustum, positionCartographic: { height } }) as never;

  test("a perspective camera gives its pixel size at the top of the data", () => {
    expect(metresPerPixelOf({ context, camera: camera({ fovy: Math.PI / 2 }, 10100) }, 100)).toBeCloseTo(400);
  });

  test("2D's off-centre orthographic frustum gives its width over the canvas's", () => {
    expect(metresPerPixelOf({ context, camera: camera({ left: -5e5, right: 5e5 }, NaN) }, 100)).toBeCloseTo(1e4);
  });

  test.each([
    ["a NaN height (a 2D or morphing camera)", { fovy: 1 }, NaN],
    ["a NaN field of view", { fovy: NaN }, 1000],
    ["an orthographic width of NaN", { width: NaN }, 1000],
    ["an orthographic width of 0", { width: 0 }, 1000],
    ["an off-centre frustum (2D) with no extent", { left: NaN, right: 1 }, 1000],
  ])("%s: undefined, so the finest level that fits is used", (_name, frustum, height) => {
    expect(metresPerPixelOf({ context, camera: camera(frustum, height) }, 100)).toBeUndefined();
  });
});
