// The primitive's contract without a GPU: clear errors for a field without wind, bad options, no WebGL2 and no
// float render targets; options past the GPU's texture size reported, not thrown; nothing done in pick passes or
// while hidden; every scene mode takes the 3D path; destroy() is final.
import { jest } from "@jest/globals";
import { DeveloperError, JulianDate, RuntimeError, SceneMode } from "cesium";
import { ContextLimits } from "../../../../lib/cesium/renderer";
import type { FrameState } from "../../../../lib/cesium/types";
import type { TyphoonFieldError } from "../../../../lib/field/fieldTypes";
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
  expect(() => particles.setOptions({ trailLength: 100 })).toThrow(/trailLength must be an integer in \[1, 64\]/);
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

test("options past the GPU's texture size draw nothing, throw nothing, and are reported once on errorEvent", async () => {
  const field = await fieldWith(["u", "v"]);
  const errors: TyphoonFieldError[] = [];
  field.errorEvent.addEventListener((error) => errors.push(error));
  const limits = ContextLimits as unknown as { _maximumTextureSize: number };
  const saved = limits._maximumTextureSize;
  limits._maximumTextureSize = 16384;
  try {
    // A million particles: 1,024 rows a block, so a 64-point trail needs 65,536 rows and a ribbon of 14 points 17,408.
    const particles = new WindParticlePrimitive({ field, particleCount: 1 << 20, trailLength: 64 });
    const context = { webgl2: true, colorBufferFloat: true };
    const getVolumeTextures = jest.spyOn(field, "getVolumeTextures");
    for (let frame = 0; frame < 3; frame++) {
      const fs = frameState(context);
      expect(() => particles.update(fs)).not.toThrow();
      expect(fs.commandList).toEqual([]);
    }
    expect(getVolumeTextures).not.toHaveBeenCalled();
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatchObject({ kind: "gpu-limit", primitive: "WindParticlePrimitive" });
    expect(errors[0].message).toMatch(/1048576 particles with trailLength 64 need a 1024 × 65536 trail texture/);
    // 14 points fit the trail texture but not the ribbon's placement: a new problem, reported once.
    particles.setOptions({ trailLength: 14 });
    particles.update(frameState(context));
    particles.update(frameState(context));
    expect(errors).toHaveLength(2);
    expect(errors[1].message).toMatch(
      /ribbon's 17 blocks .* use fewer particles, a shorter trail or trailStyle "head"/,
    );
    // Heads alone need no placement: the particles go on to ask the field for their wind.
    particles.setOptions({ trailStyle: "head" });
    expect(() => particles.update(frameState(context))).not.toThrow();
    expect(getVolumeTextures).toHaveBeenCalled();
    // This test's context has no 3D textures (maximum size 0), so no level of the field fits: the field reports
    // that once, and update() still throws nothing.
    expect(() => particles.update(frameState(context))).not.toThrow();
    expect(errors.slice(2)).toEqual([expect.objectContaining({ kind: "gpu-limit", primitive: "TyphoonField" })]);
    expect(errors[2].message).toMatch(/even level 0's bricks in view do not fit/);
  } finally {
    limits._maximumTextureSize = saved;
  }
});
