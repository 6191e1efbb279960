/**
 * The one full-screen vertex shader (glsl/common/fullscreen.vert.glsl) and its attribute locations, as Cesium's
 * `context.getViewportQuadVertexArray()` binds them. Used by every full-screen pass: the volume's ray march and
 * edges, the particles' update, trail and placement passes, the fusion step's present pass.
 */
import fullscreenVertex from "../../glsl/common/fullscreen.vert.glsl";

/** The vertex stage of every full-screen pass. */
export const FULLSCREEN_VERTEX_SHADER: string = fullscreenVertex;

/** Attribute locations of {@link FULLSCREEN_VERTEX_SHADER}. */
export const FULLSCREEN_ATTRIBUTES = Object.freeze({ position: 0 });
