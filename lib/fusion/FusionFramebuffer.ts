/**
 * The shared depth framebuffer of the paper's section 3.3: an RGBA8 colour
 * attachment holding the particles' premultiplied colour and a DEPTH24_STENCIL8
 * attachment holding the nearest of the scene's depth and the particles' depth.
 * Sized to the drawing buffer; remade when that changes (resize, resolutionScale).
 */
import {
  Framebuffer,
  PixelDatatype,
  PixelFormat,
  Sampler,
  Texture,
  TextureMagnificationFilter,
  TextureMinificationFilter,
  TextureWrap,
  type Context,
  type Framebuffer as FramebufferType,
  type Texture as TextureType,
} from "../cesium/private";

const nearest = () =>
  new Sampler({
    wrapS: TextureWrap.CLAMP_TO_EDGE,
    wrapT: TextureWrap.CLAMP_TO_EDGE,
    minificationFilter: TextureMinificationFilter.NEAREST,
    magnificationFilter: TextureMagnificationFilter.NEAREST,
  });

/** The colour and depth textures and the framebuffer over them. */
export class FusionFramebuffer {
  private framebufferNow: FramebufferType | undefined;

  /** The framebuffer, sized to the drawing buffer (made or remade here). */
  ensure(context: Context): FramebufferType {
    const width = context.drawingBufferWidth;
    const height = context.drawingBufferHeight;
    const current = this.framebufferNow;
    if (current !== undefined) {
      const color = current.getColorTexture(0);
      if (color.width === width && color.height === height) return current;
      current.destroy();
    }
    const colorTexture = new Texture({
      context,
      width,
      height,
      pixelFormat: PixelFormat.RGBA,
      pixelDatatype: PixelDatatype.UNSIGNED_BYTE,
      sampler: nearest(),
      flipY: false,
    });
    // The format of Cesium's own scene depth, so that blitFramebuffer may copy it.
    const depthStencilTexture = new Texture({
      context,
      width,
      height,
      pixelFormat: PixelFormat.DEPTH_STENCIL,
      pixelDatatype: PixelDatatype.UNSIGNED_INT_24_8,
      sampler: nearest(),
      flipY: false,
    });
    this.framebufferNow = new Framebuffer({
      context,
      colorTextures: [colorTexture],
      depthStencilTexture,
      destroyAttachments: true,
    });
    return this.framebufferNow;
  }

  get framebuffer(): FramebufferType | undefined {
    return this.framebufferNow;
  }

  /** The particles' premultiplied colour (undefined before the first fused frame). */
  get colorTexture(): TextureType | undefined {
    return this.framebufferNow?.getColorTexture(0);
  }

  /** The nearest depth of scene and particles, in the depth encoding of the frustum being drawn. */
  get depthTexture(): TextureType | undefined {
    return this.framebufferNow?.depthStencilTexture;
  }

  /** Two textures and one framebuffer while alive. */
  get resourceCount(): { textures: number; framebuffers: number } {
    return this.framebufferNow === undefined ? { textures: 0, framebuffers: 0 } : { textures: 2, framebuffers: 1 };
  }

  destroy(): void {
    this.framebufferNow = this.framebufferNow?.destroy();
  }
}
