/** Raw WebGL where Cesium has no API: context loss, float read-back, and the scene depth copied for fusion. */
import type { Context, Framebuffer, PassState, Texture } from "./types";

/** True once the WebGL context is lost (then every GL call is a no-op and shaders fail to link). */
export function isContextLost(context: Context): boolean {
  // Test doubles of the context carry no _gl.
  return context._gl?.isContextLost() ?? false;
}

/**
 * Reads an RGBA32F 2D texture back to the CPU with `gl.readPixels`, row 0 first, 4 floats per texel.
 * Performance: stalls the GPU pipeline; for tests and debugging, not per frame.
 */
export function readFloatTexture(context: Context, texture: Texture, result: Float32Array): Float32Array {
  const gl = context._gl as WebGL2RenderingContext;
  const framebuffer = gl.createFramebuffer();
  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  const glTexture = (texture as unknown as { _texture: WebGLTexture })._texture;
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, glTexture, 0);
  gl.readPixels(0, 0, texture.width, texture.height, gl.RGBA, gl.FLOAT, result);
  gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
  gl.deleteFramebuffer(framebuffer);
  return result;
}

/**
 * Copies the depth buffer the scene is drawing into (the canvas, or Cesium's scene framebuffer, multisampled or
 * not) into `target`'s DEPTH24_STENCIL8 attachment with `blitFramebuffer`; an MSAA source is resolved on the way.
 * Restores the framebuffer binding Cesium believes current and the scissor test, since Cesium caches both.
 */
export function copySceneDepth(context: Context, passState: PassState, target: Framebuffer): void {
  const gl = context._gl as WebGL2RenderingContext;
  const handle = (framebuffer: Framebuffer | undefined) =>
    framebuffer === undefined ? null : (framebuffer as unknown as { _framebuffer: WebGLFramebuffer })._framebuffer;
  const width = context.drawingBufferWidth;
  const height = context.drawingBufferHeight;
  const scissor = gl.isEnabled(gl.SCISSOR_TEST);
  if (scissor) gl.disable(gl.SCISSOR_TEST);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, handle(passState.framebuffer));
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, handle(target));
  gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.DEPTH_BUFFER_BIT, gl.NEAREST);
  const current = (context as unknown as { _currentFramebuffer: Framebuffer | undefined })._currentFramebuffer;
  gl.bindFramebuffer(gl.FRAMEBUFFER, handle(current));
  if (scissor) gl.enable(gl.SCISSOR_TEST);
}
