// Value lookups in the two time steps' level textures, blended in time (Eq. 13),
// in each interpolation mode. Missing data is NaN and stays NaN.
// Texture coordinates uvw are the level texture's: x west -> east, y south -> north, z over the height levels.
//
// Expects nothing defined before it.

// The earlier and the later time step's level texture, the weight of the later one, and their size in texels.
uniform sampler3D u_volume0;
uniform sampler3D u_volume1;
uniform float u_timeWeight;
uniform vec3 u_volumeSize;

float volumeBlend(float v0, float v1) {
    return v0 + (v1 - v0) * u_timeWeight;
}

// "nearest": the texel that contains the point.
float sampleNearest(vec3 uvw) {
    ivec3 size = ivec3(u_volumeSize);
    ivec3 index = clamp(ivec3(floor(uvw * u_volumeSize)), ivec3(0), size - 1);
    return volumeBlend(texelFetch(u_volume0, index, 0).r, texelFetch(u_volume1, index, 0).r);
}

// "trilinear": the GPU's filtering (8-bit fractional weights on most hardware).
float sampleHardware(vec3 uvw) {
    return volumeBlend(texture(u_volume0, uvw).r, texture(u_volume1, uvw).r);
}

// "trilinear-manual": 8 texelFetch per step with the correct trilinear weights
// (the paper's Eq. 1 as printed drops factors).
float sampleManual(vec3 uvw) {
    vec3 p = uvw * u_volumeSize - 0.5;
    vec3 p0 = floor(p);
    vec3 f = p - p0;
    ivec3 hi = ivec3(u_volumeSize) - 1;
    ivec3 i0 = clamp(ivec3(p0), ivec3(0), hi);
    ivec3 i1 = clamp(ivec3(p0) + 1, ivec3(0), hi);
    float s0 = 0.0;
    float s1 = 0.0;
    for (int c = 0; c < 2; c++) {
        float wz = c == 0 ? 1.0 - f.z : f.z;
        int k = c == 0 ? i0.z : i1.z;
        for (int b = 0; b < 2; b++) {
            float wy = b == 0 ? 1.0 - f.y : f.y;
            int j = b == 0 ? i0.y : i1.y;
            for (int a = 0; a < 2; a++) {
                float w = (a == 0 ? 1.0 - f.x : f.x) * wy * wz;
                ivec3 index = ivec3(a == 0 ? i0.x : i1.x, j, k);
                s0 += w * texelFetch(u_volume0, index, 0).r;
                s1 += w * texelFetch(u_volume1, index, 0).r;
            }
        }
    }
    return volumeBlend(s0, s1);
}
