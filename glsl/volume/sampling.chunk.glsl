// Value lookups in the two time steps' levels, blended in time (Eq. 13), in each interpolation mode; with
// STORM_MOTION each step is read where the storm track shifts the point to (glsl/common/stormMotion.chunk.glsl, in
// the level texture's coordinates). Missing data (NaN texels, bricks not on the GPU) stays missing.
// Texture coordinates uvw are the level's: x west -> east, y south -> north, z over the height levels; each step is
// read through its page table (glsl/common/bricks.chunk.glsl).
//
// Expects before it glsl/common/bricks.chunk.glsl and, with STORM_MOTION, glsl/common/stormMotion.chunk.glsl.

// The earlier and the later time step's brick atlas and page table, the weight of the later one, and the level's
// size in texels.
uniform highp sampler3D u_volume0;
uniform highp sampler3D u_volume1;
uniform highp sampler2D u_pages0;
uniform highp sampler2D u_pages1;
uniform float u_timeWeight;
uniform vec3 u_volumeSize;

float volumeBlend(float v0, float v1) {
    return v0 + (v1 - v0) * u_timeWeight;
}

// Where uvw reads the earlier step (uvw0) and the later (uvw1).
void stepCoordinates(vec3 uvw, out vec3 uvw0, out vec3 uvw1) {
#ifdef STORM_MOTION
    vec4 shifted = stormMotionPositions(uvw.xy, u_timeWeight);
    uvw0 = vec3(shifted.xy, uvw.z);
    uvw1 = vec3(shifted.zw, uvw.z);
#else
    uvw0 = uvw;
    uvw1 = uvw;
#endif
}

// "nearest": the texel that contains the point.
float nearestTexel(highp sampler3D atlas, highp sampler2D pages, vec3 uvw) {
    vec3 inside = clamp(floor(uvw * u_volumeSize), vec3(0.0), u_volumeSize - 1.0) + 0.5;
    vec2 atlasTexel;
    if (!atlasTexelOf(pages, inside.xy, u_volumeSize.xy, atlasTexel)) return brickMissing();
    return texelFetch(atlas, ivec3(ivec2(floor(atlasTexel)), int(inside.z)), 0).r;
}

float sampleNearest(vec3 uvw) {
    vec3 uvw0;
    vec3 uvw1;
    stepCoordinates(uvw, uvw0, uvw1);
    return volumeBlend(nearestTexel(u_volume0, u_pages0, uvw0), nearestTexel(u_volume1, u_pages1, uvw1));
}

// "trilinear": the GPU's filtering (8-bit fractional weights on most hardware).
float sampleHardware(vec3 uvw) {
    vec3 uvw0;
    vec3 uvw1;
    stepCoordinates(uvw, uvw0, uvw1);
    return volumeBlend(
        brickTexture(u_volume0, u_pages0, uvw0, u_volumeSize.xy),
        brickTexture(u_volume1, u_pages1, uvw1, u_volumeSize.xy));
}

// "trilinear-manual": 8 texelFetch with the correct trilinear weights (the paper's Eq. 1 as printed drops factors).
// Along x and y the brick's border holds the neighbours (and the clamped edge); along z the heights are clamped.
float trilinearTexels(highp sampler3D atlas, highp sampler2D pages, vec3 uvw) {
    vec2 atlasTexel;
    if (!atlasTexelOf(pages, uvw.xy * u_volumeSize.xy, u_volumeSize.xy, atlasTexel)) return brickMissing();
    vec3 p = vec3(atlasTexel, uvw.z * u_volumeSize.z) - 0.5;
    vec3 p0 = floor(p);
    vec3 f = p - p0;
    int top = int(u_volumeSize.z) - 1;
    ivec3 i0 = ivec3(ivec2(p0.xy), clamp(int(p0.z), 0, top));
    ivec3 i1 = ivec3(ivec2(p0.xy) + 1, clamp(int(p0.z) + 1, 0, top));
    float sum = 0.0;
    for (int c = 0; c < 2; c++) {
        float wz = c == 0 ? 1.0 - f.z : f.z;
        int k = c == 0 ? i0.z : i1.z;
        for (int b = 0; b < 2; b++) {
            float wy = b == 0 ? 1.0 - f.y : f.y;
            int j = b == 0 ? i0.y : i1.y;
            for (int a = 0; a < 2; a++) {
                float w = (a == 0 ? 1.0 - f.x : f.x) * wy * wz;
                sum += w * texelFetch(atlas, ivec3(a == 0 ? i0.x : i1.x, j, k), 0).r;
            }
        }
    }
    return sum;
}

float sampleManual(vec3 uvw) {
    vec3 uvw0;
    vec3 uvw1;
    stepCoordinates(uvw, uvw0, uvw1);
    return volumeBlend(trilinearTexels(u_volume0, u_pages0, uvw0), trilinearTexels(u_volume1, u_pages1, uvw1));
}
