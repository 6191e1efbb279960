// The volume's GPU side without a GPU: the render states it takes from Cesium's cache are released by destroy().
import { BoundingSphere } from "cesium";
import { ContextLimits, RenderState } from "../../../../lib/cesium/renderer";
import type { FrameState } from "../../../../lib/cesium/types";
import { VolumeRenderer } from "../../../../lib/volume/VolumeRenderer";
import { VolumeUniforms } from "../../../../lib/volume/volumeUniforms";

/** Cesium's cache, reached through its test hook (RenderState is private in Cesium.d.ts). */
const cache = () => (RenderState as unknown as { getCache(): Record<string, unknown> }).getCache();

/** Enough of a context for one unfused frame without edges: programs come from a stand-in shader cache. */
function frameState(): FrameState {
  const program = { destroy: () => undefined };
  return {
    context: {
      shaderCache: { getShaderProgram: () => program },
      getViewportQuadVertexArray: () => ({}),
    },
    commandList: [],
  } as unknown as FrameState;
}

test("destroy() releases both cached render states: the cache holds none of them afterwards", () => {
  // Render states are validated against the context's line-width limits, which no context has set in Node.
  const limits = ContextLimits as unknown as Record<string, number>;
  const saved = [limits._minimumAliasedLineWidth, limits._maximumAliasedLineWidth];
  limits._minimumAliasedLineWidth = 1;
  limits._maximumAliasedLineWidth = 1;
  try {
    const before = Object.keys(cache()).length;
    const renderer = new VolumeRenderer({}, new VolumeUniforms(), new BoundingSphere());
    const key = {
      interpolation: "trilinear" as const,
      silhouette: false,
      logDepth: false,
      fusion: "off" as const,
      stormMotion: false,
      emptySpace: false,
    };
    const state = frameState();
    renderer.queue(state, key, false, undefined, new BoundingSphere());
    renderer.queue(state, key, false, undefined, new BoundingSphere());
    expect(state.commandList).toHaveLength(2);
    expect(renderer.counts().renderStates).toBe(2);
    expect(Object.keys(cache()).length).toBeGreaterThan(before);
    renderer.destroy();
    expect(renderer.counts()).toEqual({ textures: 0, framebuffers: 0, programs: 0, renderStates: 0 });
    expect(Object.keys(cache()).length).toBe(before);
  } finally {
    limits._minimumAliasedLineWidth = saved[0];
    limits._maximumAliasedLineWidth = saved[1];
  }
});
