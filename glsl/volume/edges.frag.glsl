// Edge pass: composites the ray-march pass's offscreen image over the scene and
// enhances its edges with the paper's Sobel operator (Eq. 4-7) on the image's
// opacity, i.e. where the volume meets the data-free region. Writes premultiplied RGBA.
//
// Fused (FUSION), the image holds volume and particles composited and the edges are
// found on the volume's own opacity (u_volumeOpacity, the ray march's attachment 1).
//
// Expects: uniforms u_image (the ray-march target, premultiplied RGBA8), u_edge
// (threshold, strength), u_edgeColor (rgb); optional FUSION.

uniform sampler2D u_image;
uniform vec2 u_edge;
uniform vec3 u_edgeColor;
#ifdef FUSION
uniform sampler2D u_volumeOpacity;
#endif

float opacityAt(ivec2 p, ivec2 size) {
#ifdef FUSION
    return texelFetch(u_volumeOpacity, clamp(p, ivec2(0), size - 1), 0).r;
#else
    return texelFetch(u_image, clamp(p, ivec2(0), size - 1), 0).a;
#endif
}

void main() {
    ivec2 size = textureSize(u_image, 0);
    ivec2 p = ivec2(gl_FragCoord.xy - czm_viewport.xy);
    vec4 color = texelFetch(u_image, p, 0);
    // Eq. 5 neighbourhood, P1..P9 row by row from the top.
    float p1 = opacityAt(p + ivec2(-1, 1), size);
    float p2 = opacityAt(p + ivec2(0, 1), size);
    float p3 = opacityAt(p + ivec2(1, 1), size);
    float p4 = opacityAt(p + ivec2(-1, 0), size);
    float p6 = opacityAt(p + ivec2(1, 0), size);
    float p7 = opacityAt(p + ivec2(-1, -1), size);
    float p8 = opacityAt(p + ivec2(0, -1), size);
    float p9 = opacityAt(p + ivec2(1, -1), size);
    // Eq. 4 and 6.
    float gx = (p3 + 2.0 * p6 + p9) - (p1 + 2.0 * p4 + p7);
    float gy = (p7 + 2.0 * p8 + p9) - (p1 + 2.0 * p2 + p3);
    // Eq. 7.
    float g = sqrt(gx * gx + gy * gy);
    if (g > u_edge.x) {
        // Move the pixel towards the edge colour, at least as opaque as the strength asks.
        float alpha = max(color.a, u_edge.y);
        vec3 straight = color.a > 0.0 ? color.rgb / color.a : u_edgeColor;
        color = vec4(mix(straight, u_edgeColor, u_edge.y) * alpha, alpha);
    }
    out_FragColor = color;
}
