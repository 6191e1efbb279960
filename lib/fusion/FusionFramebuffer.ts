/**
 * The shared depth framebuffer of the paper's section 3.3, and a copy of the
 * scene's depth beside it. The particles draw into the first: attachment 0 holds
 * their premultiplied colour, attachment 1 the nearest particle's depth packed in
 * 24 bits (glsl/common/depthPacking.chunk.glsl; alpha 1 where a particle was drawn), and its DEPTH24_STENCIL8
 * attachment starts as a copy of the scene's depth, so that opaque things hide
 * the particles behind them. The second holds the scene's depth alone, where the
 * volume's rays end. Sized to the drawing buffer; remade when that changes
 * (resize, resolutionScale).
 */
import {
  clampedSampler,
  createTargetTexture,
  Framebuffer,
  PixelDatatype,
  PixelFormat,
  Texture,
} from "../cesium/renderer";
import type { Context, Framebuffer as FramebufferType, Texture as TextureType } from "../cesium/types";

/** The colour and depth textures and the framebuffer over them. */
export class FusionFramebuffer {
  private framebufferNow: FramebufferType | undefined;
  private sceneDepthNow: FramebufferType | undefined;

  /** Makes or remakes both framebuffers at the drawing buffer's size. */
  ensure(context: Context): void {
    const width = context.drawingBufferWidth;
    const height = context.drawingBufferHeight;
    const current = this.framebufferNow?.getColorTexture(0);
    if (current !== undefined && current.width === width && current.height === height) return;
    this.destroy();
    const rgba8 = () => createTargetTexture(context, width, height);
    // The format of Cesium's own scene depth, so that blitFramebuffer may copy it.
    const depthStencil = () =>
      new Texture({
        context,
        width,
        height,
        pixelFormat: PixelFormat.DEPTH_STENCIL,
        pixelDatatype: PixelDatatype.UNSIGNED_INT_24_8,
        sampler: clampedSampler(false),
        flipY: false,
      });
    this.framebufferNow = new Framebuffer({
      context,
      colorTextures: [rgba8(), rgba8()],
      depthStencilTexture: depthStencil(),
      destroyAttachments: true,
    });
    this.sceneDepthNow = new Framebuffer({ context, depthStencilTexture: depthStencil(), destroyAttachments: true });
  }

  /** The particles' framebuffer (colour, packed depth, depth test). */
  get framebuffer(): FramebufferType | undefined {
    return this.framebufferNow;
  }

  /** The framebuffer of the scene's depth alone. */
  get sceneDepthFramebuffer(): FramebufferType | undefined {
    return this.sceneDepthNow;
  }

  /** The nearest particle's depth, 24 bits in rgb, alpha 1 where one was drawn. */
  get particleDepthTexture(): TextureType | undefined {
    return this.framebufferNow?.getColorTexture(1);
  }

  /** The scene's depth (globe, 3D Tiles, opaque primitives) in the frustum's encoding. */
  get sceneDepthTexture(): TextureType | undefined {
    return this.sceneDepthNow?.depthStencilTexture;
  }

  /** The particles' premultiplied colour (undefined before the first fused frame). */
  get colorTexture(): TextureType | undefined {
    return this.framebufferNow?.getColorTexture(0);
  }

  /** Four textures and two framebuffers while alive. */
  get resourceCount(): { textures: number; framebuffers: number } {
    return this.framebufferNow === undefined ? { textures: 0, framebuffers: 0 } : { textures: 4, framebuffers: 2 };
  }

  destroy(): void {
    this.framebufferNow = this.framebufferNow?.destroy();
    this.sceneDepthNow = this.sceneDepthNow?.destroy();
  }
}
