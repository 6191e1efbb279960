import { BoundingSphere, Cartesian3, DeveloperError, JulianDate, SceneMode } from "cesium";
import type { DrawCommand, FrameState } from "../../../../lib/cesium/types";
import { FUSION_PASS } from "../../../../lib/cesium/commands";
import { drawnHeightMap, DEFAULT_HEIGHT_EXAGGERATION } from "../../../../lib/geometry/drawnHeight";
import { ParticleVolumeFusion } from "../../../../lib/fusion/ParticleVolumeFusion";
import { TyphoonField } from "../../../../lib/field/TyphoonField";
import { WindParticlePrimitive } from "../../../../lib/particles/WindParticlePrimitive";
import { PARTICLE_DEFAULTS } from "../../../../lib/particles/particleOptions";
import { TyphoonVolumePrimitive } from "../../../../lib/volume/TyphoonVolumePrimitive";
import { VOLUME_DEFAULTS } from "../../../../lib/volume/volumeOptions";
import { goodManifest, response } from "../support/tileSet";

function frameState(frameNumber: number, context: object = {}): FrameState {
  return {
    context,
    commandList: [],
    frameNumber,
    passes: { render: true, pick: false, depth: false },
    time: JulianDate.fromIso8601("2017-08-22T01:00:00Z"),
    mode: SceneMode.SCENE3D,
  } as unknown as FrameState;
}

const sphere = (x: number, radius: number) => new BoundingSphere(new Cartesian3(x, 0, 0), radius);
const draw = {} as DrawCommand;

describe("ParticleVolumeFusion", () => {
  test("one step per frame in the pass after the opaque one, over the union of the layers' bounds", () => {
    const fusion = new ParticleVolumeFusion();
    const frame = frameState(7);
    fusion.submitParticles(frame, draw, sphere(0, 1));
    fusion.submitVolume(frame, { commands: [], particleWeight: 1 }, sphere(10, 1));
    fusion.submitParticles(frame, draw, sphere(-10, 1));
    expect(frame.commandList).toHaveLength(1);
    const step = frame.commandList[0] as unknown as { pass: number; boundingVolume: BoundingSphere };
    expect(step.pass).toBe(FUSION_PASS);
    // Cesium executes it in every frustum it overlaps, each compositing its own slab of the rays.
    expect((step as unknown as { executeInClosestFrustum: boolean }).executeInClosestFrustum).toBe(false);
    expect(step.boundingVolume.radius).toBeGreaterThanOrEqual(11);
    expect(step.boundingVolume.center.x).toBeCloseTo(0, 6);
    // A new frame starts over: one step again, bounds of the new frame only.
    const next = frameState(8);
    fusion.submitParticles(next, draw, sphere(100, 2));
    expect(next.commandList).toHaveLength(1);
    expect(step.boundingVolume.center.x).toBeCloseTo(100, 6);
    expect(step.boundingVolume.radius).toBeCloseTo(2, 6);
  });

  test("a second update in the same frame number with a fresh command list gets the step again", () => {
    const fusion = new ParticleVolumeFusion();
    const first = frameState(3);
    fusion.submitParticles(first, draw, sphere(0, 1));
    const again = frameState(3);
    fusion.submitParticles(again, draw, sphere(0, 1));
    expect(again.commandList).toHaveLength(1);
  });

  test("primitives in one context share one group by default; another context gets its own", () => {
    const a = {};
    const b = {};
    const shared = ParticleVolumeFusion.forContext(a as never);
    expect(ParticleVolumeFusion.forContext(a as never)).toBe(shared);
    expect(ParticleVolumeFusion.forContext(b as never)).not.toBe(shared);
  });

  test("no GPU resources before the first drawn frame or after the last user leaves", () => {
    const fusion = new ParticleVolumeFusion();
    expect(fusion.counts()).toEqual({ textures: 0, framebuffers: 0, programs: 0 });
    fusion.retain();
    fusion.retain();
    fusion.release();
    fusion.release();
    fusion.release();
    expect(fusion.counts()).toEqual({ textures: 0, framebuffers: 0, programs: 0 });
    expect(fusion.particleColorTexture).toBeUndefined();
    expect(fusion.particleDepthTexture).toBeUndefined();
    expect(fusion.sceneDepthTexture).toBeUndefined();
  });
});

describe("one height mapping for both layers", () => {
  test("the defaults agree, and the scene's exaggeration applies after the layer's", () => {
    expect(VOLUME_DEFAULTS.heightExaggeration).toBe(DEFAULT_HEIGHT_EXAGGERATION);
    expect(PARTICLE_DEFAULTS.heightExaggeration).toBe(DEFAULT_HEIGHT_EXAGGERATION);
    expect(drawnHeightMap(30, 1, 0, { x: 0, y: 0 })).toEqual({ x: 30, y: 0 });
    // Cesium: drawn = (h − relative) · ve + relative.
    const map = drawnHeightMap(30, 2, 1000, { x: 0, y: 0 });
    expect(map.x * 500 + map.y).toBe((30 * 500 - 1000) * 2 + 1000);
  });
});

describe("fusion options", () => {
  let field: TyphoonField;
  beforeAll(async () => {
    const manifest = goodManifest() as Record<string, any>; // eslint-disable-line @typescript-eslint/no-explicit-any
    const u = manifest.variables.u;
    manifest.variables = { u, v: { ...u, role: "v" } };
    field = await TyphoonField.fromUrl("https://example.test/set/manifest.json", {
      fetch: async () => response(200, JSON.stringify(manifest)),
    });
  });

  test("the volume fuses by default with λ 0; both change at run time and are checked", () => {
    const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
    expect(volume.fusion).toBe(true);
    expect(volume.fusionLambda).toBe(0);
    volume.fusion = false;
    volume.fusionLambda = 1;
    expect(volume.fusion).toBe(false);
    expect(volume.fusionLambda).toBe(1);
    expect(() => (volume.fusionLambda = 1.5)).toThrow(/fusionLambda must be a number in \[0, 1\], got 1.5/);
    expect(() => new TyphoonVolumePrimitive({ field, variable: "u", fusion: "yes" as never })).toThrow(
      /fusion must be/,
    );
  });

  test("a fusionGroup that is not a ParticleVolumeFusion is refused by both primitives", () => {
    expect(() => new TyphoonVolumePrimitive({ field, variable: "u", fusionGroup: {} as never })).toThrow(
      DeveloperError,
    );
    expect(() => new TyphoonVolumePrimitive({ field, variable: "u", fusionGroup: {} as never })).toThrow(
      /fusionGroup must be a ParticleVolumeFusion/,
    );
    expect(() => new WindParticlePrimitive({ field, fusionGroup: {} as never })).toThrow(
      /fusionGroup must be a ParticleVolumeFusion/,
    );
    const group = new ParticleVolumeFusion();
    expect(() => new WindParticlePrimitive({ field, fusionGroup: group })).not.toThrow();
  });
});
