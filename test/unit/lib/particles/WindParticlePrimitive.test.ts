// The primitive's contract without a GPU: clear errors for a field without wind, bad options, no WebGL2 and no
// float render targets; nothing done in pick passes or while hidden; every scene mode takes the 3D path; destroy()
// is final.
import { jest } from "@jest/globals";
import { DeveloperError, JulianDate, RuntimeError, SceneMode } from "cesium";
import type { FrameState } from "../../../../lib/cesium/types";
import { TyphoonField } from "../../../../lib/field/TyphoonField";
import { WindParticlePrimitive } from "../../../../lib/particles/WindParticlePrimitive";
import { goodManifest, response } from "../support/tileSet";

async function fieldWith(variables: string[]): Promise<TyphoonField> {
  const manifest = goodManifest() as Record<string, any>; // eslint-disable-line @typescript-eslint/no-explicit-any
  const u = manifest.variables.u;
  manifest.variables = Object.fromEntries(variables.map((name) => [name, { ...u, role: name }]));
  const fetch = async () => response(200, JSON.stringify(manifest));
  return TyphoonField.fromUrl("https://example.test/set/manifest.json", { fetch });
}

function frameState(
  context: object,
  passes: object = { render: true, pick: false, depth: false },
  mode: SceneMode = SceneMode.SCENE3D,
): FrameState {
  return {
    context,
    passes,
    mode,
    commandList: [],
    time: JulianDate.fromIso8601("2017-08-22T01:00:00Z"),
    frameNumber: 1,
    afterRender: [],
  } as unknown as FrameState;
}

test("a field without u and v is refused, naming what it has", async () => {
  const field = await fieldWith(["u", "speed"]);
  expect(() => new WindParticlePrimitive({ field })).toThrow(DeveloperError);
  expect(() => new WindParticlePrimitive({ field })).toThrow(/roles "u" and "v".*it has u \(u\), speed \(speed\)/);
  expect(() => new WindParticlePrimitive({} as never)).toThrow(/options.field must be a TyphoonField/);
});

test("invalid options are refused in the constructor and in setOptions, naming the option", async () => {
  const field = await fieldWith(["u", "v"]);
  expect(() => new WindParticlePrimitive({ field, integrator: "rk5" as never })).toThrow(/integrator must be/);
  expect(() => new WindParticlePrimitive({ field, levels: [3] })).toThrow(/levels must be .* in \[0, 2\]/);
  const particles = new WindParticlePrimitive({ field, particleCount: 64 });
  expect(() => particles.setOptions({ trailLength: 100 })).toThrow(/trailLength must be an integer in \[2, 64\]/);
  // A refused setOptions changes nothing.
  expect(() => particles.setOptions({ widthPx: 3, particleCount: -1 })).toThrow(/particleCount/);
  expect(particles.options.widthPx).toBe(1.5);
  particles.setOptions({ widthPx: 3, integrator: "rk4" });
  expect(particles.options).toMatchObject({ widthPx: 3, integrator: "rk4", particleCount: 64 });
});

test("without WebGL2, or without float render targets, the first render frame says so", async () => {
  const field = await fieldWith(["u", "v"]);
  const particles = new WindParticlePrimitive({ field });
  expect(() => particles.update(frameState({ webgl2: false }))).toThrow(/needs WebGL2/);
  expect(() => particles.update(frameState({ webgl2: true, colorBufferFloat: false }))).toThrow(RuntimeError);
  expect(() => particles.update(frameState({ webgl2: true, colorBufferFloat: false }))).toThrow(
    /EXT_color_buffer_float/,
  );
});

test("pick passes and a hidden primitive do nothing (no commands, no field access)", async () => {
  const field = await fieldWith(["u", "v"]);
  const particles = new WindParticlePrimitive({ field });
  const pick = frameState({ webgl2: false }, { render: false, pick: true, depth: false });
  particles.update(pick);
  expect(pick.commandList).toEqual([]);
  particles.show = false;
  const hidden = frameState({ webgl2: false });
  particles.update(hidden);
  expect(hidden.commandList).toEqual([]);
  expect(particles.stepCount).toBe(0);
});

test("destroy() is final and idempotent", async () => {
  const field = await fieldWith(["u", "v"]);
  const particles = new WindParticlePrimitive({ field });
  expect(particles.destroy()).toBeUndefined();
  expect(particles.isDestroyed()).toBe(true);
  expect(particles.destroy()).toBeUndefined();
  expect(() => particles.update(frameState({ webgl2: true }))).toThrow(/was destroyed/);
  expect(() => particles.setOptions({ widthPx: 2 })).toThrow(/was destroyed/);
});

test("2D, Columbus view and a morph take the 3D path: the context is checked as in 3D, and nothing warns", async () => {
  const field = await fieldWith(["u", "v"]);
  const warn = jest.spyOn(console, "warn").mockImplementation(() => undefined);
  try {
    for (const mode of [SceneMode.SCENE2D, SceneMode.COLUMBUS_VIEW, SceneMode.MORPHING]) {
      const particles = new WindParticlePrimitive({ field });
      // A context without WebGL2 is refused on the first frame in every mode: the mode skips nothing.
      expect(() => particles.update(frameState({ webgl2: false }, undefined, mode))).toThrow(/needs WebGL2/);
    }
    expect(warn).not.toHaveBeenCalled();
  } finally {
    warn.mockRestore();
  }
});
