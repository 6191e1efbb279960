/**
 * The commands Cesium runs for the library: draws once per frame before the frustum loop (particles), and one
 * step per frustum after the opaque pass that runs the fused draws in a fixed order (fusion).
 */
import type * as Cesium from "cesium";
import { privateCesium } from "./renderer";
import type { Context, DrawCommand, FusionStep, OncePerFrameCommand, PassState } from "./types";

/**
 * A command that Cesium runs once per frame, before the frustum loop (it sits in the COMPUTE pass), and that
 * executes ordinary DrawCommands with their own framebuffers. ComputeCommand cannot do this: the ComputeEngine
 * makes a single-target framebuffer per command and clears it, so multiple render targets and partial viewports
 * are impossible through it. Cesium calls `execute(computeEngine)` on every COMPUTE-pass command; the engine
 * holds the context the draws need.
 */
export function createOncePerFrameCommand(owner: unknown): OncePerFrameCommand {
  return {
    pass: privateCesium.Pass.COMPUTE,
    draws: [],
    owner,
    execute(computeEngine: unknown): void {
      const context = (computeEngine as { _context: unknown })._context;
      for (const draw of this.draws) (draw as unknown as { execute(context: unknown): void }).execute(context);
    },
  };
}

/**
 * The pass the fused layers draw in: the first one after Pass.OPAQUE that Cesium executes plainly (sorted by
 * bounding-volume centre, no derived OIT or log-depth commands for a ClearCommand). Cesium executes it in every
 * frustum after the opaque primitives, so the depth buffer then holds the globe, 3D Tiles, models and entities.
 */
export const FUSION_PASS: number = privateCesium.Pass.GAUSSIAN_SPLATS;

/**
 * A command that Cesium executes in {@link FUSION_PASS} of every frustum its bounding sphere overlaps and that
 * calls `run(context, passState)`. It is a ClearCommand so that Scene.executeCommand calls its `execute` at once
 * (no derived commands); inside, the caller executes its DrawCommands in the order fusion needs, which the
 * pass's sort by distance could not promise for commands of two primitives.
 */
export function createFusionStep(
  owner: unknown,
  boundingVolume: Cesium.BoundingSphere,
  run: (context: Context, passState: PassState) => void,
): FusionStep {
  const ClearCommandClass = privateCesium.ClearCommand as unknown as new () => FusionStep & {
    execute(context: Context, passState: PassState): void;
  };
  const step = new ClearCommandClass();
  step.pass = FUSION_PASS;
  step.owner = owner;
  step.boundingVolume = boundingVolume;
  step.cull = true;
  step.occlude = true;
  // Every frustum: each one composites the part of the rays inside it (see glsl/fusion/fusion.chunk.glsl).
  step.executeInClosestFrustum = false;
  step.execute = run;
  return step;
}

/** Executes a DrawCommand now, with its own framebuffer or the pass's (no derived commands). */
export function executeDraw(command: DrawCommand, context: Context, passState: PassState): void {
  (command as unknown as { execute(context: Context, passState: PassState): void }).execute(context, passState);
}
