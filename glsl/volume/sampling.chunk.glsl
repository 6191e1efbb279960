// Value lookups in the two time steps' level textures, blended in time (Eq. 13), in each interpolation mode;
// with STORM_MOTION each step is read where the storm track shifts the point to (glsl/common/stormMotion.chunk.glsl,
// in the level texture's coordinates). Missing data is NaN and stays NaN.
// Texture coordinates uvw are the level texture's: x west -> east, y south -> north, z over the height levels.
//
// Expects before it, with STORM_MOTION, glsl/common/stormMotion.chunk.glsl.

// The earlier and the later time step's level texture, the weight of the later one, and their size in texels.
uniform sampler3D u_volume0;
uniform sampler3D u_volume1;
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
float nearestTexel(sampler3D volume, vec3 uvw) {
    ivec3 size = ivec3(u_volumeSize);
    return texelFetch(volume, clamp(ivec3(floor(uvw * u_volumeSize)), ivec3(0), size - 1), 0).r;
}

float sampleNearest(vec3 uvw) {
    vec3 uvw0;
    vec3 uvw1;
    stepCoordinates(uvw, uvw0, uvw1);
    return volumeBlend(nearestTexel(u_volume0, uvw0), nearestTexel(u_volume1, uvw1));
}

// "trilinear": the GPU's filtering (8-bit fractional weights on most hardware).
float sampleHardware(vec3 uvw) {
    vec3 uvw0;
    vec3 uvw1;
    stepCoordinates(uvw, uvw0, uvw1);
    return volumeBlend(texture(u_volume0, uvw0).r, texture(u_volume1, uvw1).r);
}

// "trilinear-manual": 8 texelFetch with the correct trilinear weights (the paper's Eq. 1 as printed drops factors).
float trilinearTexels(sampler3D volume, vec3 uvw) {
    vec3 p = uvw * u_volumeSize - 0.5;
    vec3 p0 = floor(p);
    vec3 f = p - p0;
    ivec3 hi = ivec3(u_volumeSize) - 1;
    ivec3 i0 = clamp(ivec3(p0), ivec3(0), hi);
    ivec3 i1 = clamp(ivec3(p0) + 1, ivec3(0), hi);
    float sum = 0.0;
    for (int c = 0; c < 2; c++) {
        float wz = c == 0 ? 1.0 - f.z : f.z;
        int k = c == 0 ? i0.z : i1.z;
        for (int b = 0; b < 2; b++) {
            float wy = b == 0 ? 1.0 - f.y : f.y;
            int j = b == 0 ? i0.y : i1.y;
            for (int a = 0; a < 2; a++) {
                float w = (a == 0 ? 1.0 - f.x : f.x) * wy * wz;
                sum += w * texelFetch(volume, ivec3(a == 0 ? i0.x : i1.x, j, k), 0).r;
            }
        }
    }
    return sum;
}

float sampleManual(vec3 uvw) {
    vec3 uvw0;
    vec3 uvw1;
    stepCoordinates(uvw, uvw0, uvw1);
    return volumeBlend(trilinearTexels(u_volume0, uvw0), trilinearTexels(u_volume1, uvw1));
}
