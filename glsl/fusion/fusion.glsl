// Fusion chunk of the volume's ray-march and edge passes (paper section 3.3, Eq. 12): where the shared
// framebuffer says the nearest particle or opaque surface is, which part of each ray the frustum being drawn
// owns, and the final blend of the volume in front of a particle over that particle.
// Expects, before it: LOG_DEPTH_READ_ONLY with log depth (czm_windowToEyeCoordinates then undoes it).

// The particles' premultiplied colour and the nearest depth of scene and particles (this frustum's encoding).
uniform sampler2D u_particleColor;
uniform highp sampler2D u_fusionDepth;
// (lambda of Eq. 12, weight of the particle colour: 1 for the first fused volume, 0 for the others).
uniform vec2 u_fusion;

// Distance along the ray to the nearest particle or opaque surface; 1e30 where there is none.
float fusionDistance(vec3 originEC, vec3 directionEC) {
    float depth = texelFetch(u_fusionDepth, ivec2(gl_FragCoord.xy), 0).r;
    if (!(depth < 1.0)) return 1.0e30;
    vec4 surfaceEC = czm_windowToEyeCoordinates(gl_FragCoord.xy, depth);
    surfaceEC /= surfaceEC.w;
    return dot(surfaceEC.xyz - originEC, directionEC);
}

// The part of the ray between this frustum's near and far planes: Cesium draws the frusta back to front, so
// each composites its own slab of the ray over the farther ones and the slabs add up to the whole ray.
vec2 frustumInterval(vec3 originEC, vec3 directionEC) {
    if (directionEC.z > -1.0e-9) return vec2(0.0, 1.0e30);
    float tNear = (-czm_currentFrustum.x - originEC.z) / directionEC.z;
    float tFar = (-czm_currentFrustum.y - originEC.z) / directionEC.z;
    return vec2(tNear, tFar);
}

vec4 particleColor() {
    return texelFetch(u_particleColor, ivec2(gl_FragCoord.xy), 0) * u_fusion.y;
}

// Eq. 12 in premultiplied form: C_f = C_s + [1 - alpha (1 - lambda)] C over the particle, and the scene behind a
// partly covering particle is seen through the volume as usual. Blended with (ONE, ONE_MINUS_SRC_ALPHA).
vec4 fuse(vec4 volume, vec4 particle) {
    float particleWeight = 1.0 - volume.a * (1.0 - u_fusion.x);
    return vec4(volume.rgb + particleWeight * particle.rgb, 1.0 - (1.0 - volume.a) * (1.0 - particle.a));
}
