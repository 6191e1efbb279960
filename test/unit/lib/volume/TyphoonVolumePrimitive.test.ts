import { jest } from "@jest/globals";
import { DeveloperError, JulianDate, SceneMode } from "cesium";
import { TyphoonField } from "../../../../lib/field/TyphoonField";
import { WEBGL2_REQUIRED_MESSAGE } from "../../../../lib/cesium/capabilities";
import { TyphoonVolumePrimitive } from "../../../../lib/volume/TyphoonVolumePrimitive";
import { VOLUME_DEFAULTS, VOLUME_OPTIONS } from "../../../../lib/volume/volumeOptions";
import { sameShaderKey as sameKey } from "../../../../lib/shaders/shaderKey";
import { raymarchDefines } from "../../../../lib/volume/volumeShaders";
import type { FrameState } from "../../../../lib/cesium/types";
import { goodManifest, response } from "../support/tileSet";

async function makeField(): Promise<TyphoonField> {
  return TyphoonField.fromUrl("https://example.test/set/manifest.json", {
    fetch: async (url) =>
      url.endsWith("manifest.json") ? response(200, JSON.stringify(goodManifest())) : response(404),
  });
}

/** A frame state with nothing behind it: enough to see what update() does before it touches the GPU. */
function frameState(
  overrides: { webgl2?: boolean; render?: boolean; pick?: boolean; mode?: SceneMode } = {},
): FrameState {
  return {
    context: { webgl2: overrides.webgl2 ?? true, drawingBufferWidth: 96, drawingBufferHeight: 72 },
    commandList: [],
    passes: { render: overrides.render ?? true, pick: overrides.pick ?? false, depth: false },
    time: JulianDate.fromIso8601("2017-08-22T01:00:00Z"),
    mode: overrides.mode ?? SceneMode.SCENE3D,
    verticalExaggeration: 1,
    verticalExaggerationRelativeHeight: 0,
  } as unknown as FrameState;
}

let field: TyphoonField;
beforeAll(async () => {
  field = await makeField();
});

describe("TyphoonVolumePrimitive options", () => {
  test("defaults come from VOLUME_DEFAULTS and the value range from the variable", () => {
    const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
    expect(volume.interpolation).toBe(VOLUME_DEFAULTS.interpolation);
    expect(volume.hybridSpacing).toBe(3);
    expect(volume.stepVoxels).toBe(VOLUME_DEFAULTS.stepVoxels);
    expect(volume.valueRange).toEqual([-20, 40]);
    expect(volume.show).toBe(true);
  });

  test.each([
    [{ variable: "speed" }, /variable must be one of the field's "u", got "speed"/],
    [
      { interpolation: "cubic" },
      /interpolation must be one of "nearest", "trilinear", "trilinear-manual", "hybrid", got "cubic"/,
    ],
    [{ hybridSpacing: 0 }, /hybridSpacing must be an integer in \[1, 64\], got 0/],
    [{ stepVoxels: -1 }, /stepVoxels must be a number/],
    [{ maximumSamples: 2.5 }, /maximumSamples must be an integer/],
    [{ earlyTerminationAlpha: 0 }, /earlyTerminationAlpha must be a number in \(0, 1\], got 0/],
    // The height mapping's one range, shared with the particles (lib/geometry/drawnHeight.ts).
    [{ heightExaggeration: 0 }, /heightExaggeration must be a number in \[0.001, 10000\], got 0/],
    [{ pickOpacity: 1 }, /pickOpacity must be a number in \(0, 1\), got 1/],
    [{ show: "yes" }, /show must be true or false, got "yes"/],
    [{ valueRange: [5, 1] }, /valueRange must be \[min, max\] with finite min < max, got \[5,1\]/],
    [{ clip: { south: 30, north: 10 } }, /clip.north must be ≥ clip.south \(30\), got 10/],
    [{ clip: { top: 3 } }, /clip.top/],
    [{ colorStops: [{ position: 0, color: "nope" }] }, /colorStops\[0\]\.color/],
    [{ edges: { threshold: -1 } }, /edges.threshold/],
    [{ silhouette: { exponent: 0 } }, /silhouette.exponent/],
  ])("%j is a DeveloperError naming the option", (options, message) => {
    expect(() => new TyphoonVolumePrimitive({ field, variable: "u", ...(options as object) })).toThrow(DeveloperError);
    expect(() => new TyphoonVolumePrimitive({ field, variable: "u", ...(options as object) })).toThrow(message);
  });

  test("setters check their value too and keep the old one on error", () => {
    const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
    expect(() => (volume.interpolation = "linear" as "nearest")).toThrow(/interpolation/);
    expect(volume.interpolation).toBe("trilinear");
    volume.interpolation = "nearest";
    expect(volume.interpolation).toBe("nearest");
    expect(() => (volume.clip = { minimumHeightM: 5000, maximumHeightM: 1000 })).toThrow(/clip.maximumHeightM/);
    volume.edges = { enabled: true };
    expect(volume.edges).toEqual({ ...VOLUME_DEFAULTS.edges, enabled: true });
  });

  test("every option is a property read from one resolved object, checked against VOLUME_OPTIONS", () => {
    const volume = new TyphoonVolumePrimitive({ field, variable: "u", pickOpacity: 0.5, stepVoxels: 2 });
    // The two whose default is read off the field are checked below.
    for (const name of Object.keys(VOLUME_OPTIONS).filter((n) => n !== "valueRange" && n !== "opacityLengthM")) {
      const given = name === "pickOpacity" ? 0.5 : name === "stepVoxels" ? 2 : VOLUME_DEFAULTS[name as "show"];
      expect(volume[name as keyof TyphoonVolumePrimitive]).toEqual(name === "variable" ? "u" : given);
    }
    volume.pickOpacity = 0.2;
    expect(volume.pickOpacity).toBe(0.2);
    volume.silhouette = { strength: 0.1 };
    expect(volume.silhouette).toEqual({ ...VOLUME_DEFAULTS.silhouette, strength: 0.1 });
    expect(() => (volume.silhouette = { exponent: 100 })).toThrow(
      /silhouette.exponent must be a number in \[0.1, 64\]/,
    );
    expect(volume.silhouette.strength).toBe(0.1);
  });

  test("opacityLengthM defaults to one latitude cell of the finest level, and undefined sets that back", () => {
    const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
    const cellM = (field.grid.latitude.step * Math.PI * 6378137) / 180;
    expect(volume.opacityLengthM).toBeCloseTo(cellM, 6);
    volume.opacityLengthM = 5000;
    expect(volume.opacityLengthM).toBe(5000);
    expect(() => (volume.opacityLengthM = 0)).toThrow(/opacityLengthM must be a number in \[1, 10000000\]/);
    volume.opacityLengthM = undefined;
    expect(volume.opacityLengthM).toBeCloseTo(cellM, 6);
    expect(new TyphoonVolumePrimitive({ field, variable: "u", opacityLengthM: 250 }).opacityLengthM).toBe(250);
  });

  test("earlyTerminationAlpha 1 (never early) is allowed", () => {
    expect(new TyphoonVolumePrimitive({ field, variable: "u", earlyTerminationAlpha: 1 }).earlyTerminationAlpha).toBe(
      1,
    );
  });

  test("a missing field is a DeveloperError", () => {
    expect(() => new TyphoonVolumePrimitive({} as never)).toThrow(/options.field must be a TyphoonField/);
  });

  test("the transfer-function table follows its stops at run time", () => {
    const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
    // Half-float bits: 0x3c00 is 1.
    expect(volume.transferFunctionTable[2]).toBe(0x3c00); // blue at the low end
    volume.colorStops = [{ position: 0, color: "red" }];
    expect(Array.from(volume.transferFunctionTable.subarray(0, 3))).toEqual([0x3c00, 0, 0]);
  });
});

describe("TyphoonVolumePrimitive.update", () => {
  test("without WebGL2 it throws the WebGL2 message", () => {
    const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
    expect(() => volume.update(frameState({ webgl2: false }))).toThrow(WEBGL2_REQUIRED_MESSAGE);
  });

  test("hidden, or in a pick pass, it does nothing: no field request, no command", () => {
    const spy = jest.spyOn(field, "getVolumeTextures");
    const volume = new TyphoonVolumePrimitive({ field, variable: "u", show: false });
    const hidden = frameState();
    volume.update(hidden);
    volume.show = true;
    const pick = frameState({ render: false, pick: true });
    volume.update(pick);
    expect(spy).not.toHaveBeenCalled();
    expect(hidden.commandList.length + pick.commandList.length).toBe(0);
    spy.mockRestore();
  });

  test("before the first textures arrive it pushes no command, and pick() answers undefined", () => {
    const spy = jest.spyOn(field, "getVolumeTextures").mockReturnValue(undefined);
    const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
    const state = frameState();
    volume.update(state);
    expect(spy).toHaveBeenCalledTimes(1);
    expect(state.commandList).toEqual([]);
    expect(volume.pick({ x: 10, y: 10 } as never)).toBeUndefined();
    spy.mockRestore();
  });

  test("2D and Columbus view take the 3D path; a morph pushes nothing, asks the field nothing, never throws and says so once", () => {
    const spy = jest.spyOn(field, "getVolumeTextures");
    const warn = jest.spyOn(console, "warn").mockImplementation(() => undefined);
    try {
      const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
      // A context without WebGL2 would throw in 3D: during a morph nothing reaches the capability check.
      for (let frame = 0; frame < 3; frame++) {
        const state = frameState({ mode: SceneMode.MORPHING, webgl2: false });
        expect(() => volume.update(state)).not.toThrow();
        expect(state.commandList).toEqual([]);
      }
      expect(spy).not.toHaveBeenCalled();
      // In 2D and Columbus view the frame goes on as in 3D: here the context check refuses the context.
      for (const mode of [SceneMode.SCENE2D, SceneMode.COLUMBUS_VIEW]) {
        expect(() => volume.update(frameState({ mode, webgl2: false }))).toThrow(WEBGL2_REQUIRED_MESSAGE);
      }
      expect(warn).toHaveBeenCalledTimes(1);
      expect(String(warn.mock.calls[0][0])).toMatch(/TyphoonVolumePrimitive: not drawn during a scene-mode morph/);
    } finally {
      warn.mockRestore();
      spy.mockRestore();
    }
  });

  test("destroy() is idempotent and final: update(), setters and pick() throw after it, as Cesium's objects do", () => {
    const volume = new TyphoonVolumePrimitive({ field, variable: "u" });
    expect(volume.destroy()).toBeUndefined();
    expect(volume.isDestroyed()).toBe(true);
    expect(volume.destroy()).toBeUndefined();
    expect(() => volume.update(frameState())).toThrow(DeveloperError);
    expect(() => volume.update(frameState())).toThrow("TyphoonVolumePrimitive.update: this primitive was destroyed.");
    expect(() => (volume.stepVoxels = 1)).toThrow(/stepVoxels: this primitive was destroyed/);
    expect(() => volume.pick({ x: 1, y: 1 } as never)).toThrow(/pick: this primitive was destroyed/);
  });
});

describe("shader key", () => {
  test("the mode, silhouettes and log depth change the defines; the enum codes come from TypeScript", () => {
    const base = {
      interpolation: "hybrid" as const,
      silhouette: false,
      logDepth: false,
      fusion: "off" as const,
      stormMotion: false,
      emptySpace: false,
    };
    const defines = raymarchDefines(base);
    expect(defines).toContain("INTERPOLATION INTERPOLATION_HYBRID");
    expect(defines).toContain("INTERPOLATION_TRILINEAR_MANUAL 2");
    expect(defines).not.toContain("LOG_DEPTH_READ_ONLY");
    expect(raymarchDefines({ ...base, logDepth: true, silhouette: true })).toEqual(
      expect.arrayContaining(["LOG_DEPTH_READ_ONLY", "SILHOUETTE"]),
    );
    const modes = ["nearest", "trilinear", "trilinear-manual", "hybrid"] as const;
    for (const a of modes)
      for (const b of modes)
        expect(sameKey({ ...base, interpolation: a }, { ...base, interpolation: b })).toBe(a === b);
    expect(sameKey(base, { ...base, logDepth: true })).toBe(false);
    expect(sameKey(base, { ...base, fusion: "fused" })).toBe(false);
    expect(raymarchDefines(base)).not.toContain("FUSION");
    expect(raymarchDefines({ ...base, fusion: "fused" })).toContain("FUSION");
    expect(raymarchDefines({ ...base, fusion: "fused" })).not.toContain("FUSION_EDGES");
    expect(raymarchDefines({ ...base, fusion: "fused-edges" })).toEqual(
      expect.arrayContaining(["FUSION", "FUSION_EDGES"]),
    );
    expect(new Set(modes.map((interpolation) => raymarchDefines({ ...base, interpolation }).join("\n"))).size).toBe(4);
    expect(sameKey(base, { ...base, stormMotion: true })).toBe(false);
    expect(raymarchDefines(base)).not.toContain("STORM_MOTION");
    expect(raymarchDefines({ ...base, stormMotion: true })).toContain("STORM_MOTION");
    expect(sameKey(base, { ...base, emptySpace: true })).toBe(false);
    expect(raymarchDefines(base)).not.toContain("EMPTY_SPACE");
    expect(raymarchDefines({ ...base, emptySpace: true })).toEqual(
      expect.arrayContaining(["EMPTY_SPACE", "CELL_TEXELS vec3(8.0, 8.0, 4.0)"]),
    );
  });
});
