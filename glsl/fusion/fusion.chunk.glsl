// Fusion chunk of the volume's ray-march pass (paper section 3.3, Eq. 12): where the scene and the nearest
// particle are along each ray, which part of the ray the frustum being drawn owns, and how the particle is
// composited in where the ray reaches it.
// Expects, before it: LOG_DEPTH_READ_ONLY with log depth (czm_windowToEyeCoordinates then undoes it), and the
// chunk glsl/common/depthPacking.chunk.glsl.

// The particles' premultiplied colour, the nearest particle's depth (packDepth24 in rgb, alpha 1 where one was
// drawn, by glsl/particles/draw.frag.glsl) and the scene's depth, all in this frustum's encoding.
uniform sampler2D u_particleColor;
uniform sampler2D u_particleDepth;
uniform highp sampler2D u_sceneDepth;
// (lambda of Eq. 12, weight of the particle colour: 1 for the first fused volume, 0 for the others).
uniform vec2 u_fusion;

const float NO_DISTANCE = 1.0e30;

float distanceAtDepth(float depth, vec3 originEC, vec3 directionEC) {
    vec4 pointEC = czm_windowToEyeCoordinates(gl_FragCoord.xy, depth);
    pointEC /= pointEC.w;
    return dot(pointEC.xyz - originEC, directionEC);
}

// Distance along the ray to the nearest opaque surface (globe, 3D Tiles, models, entities).
float sceneDistance(vec3 originEC, vec3 directionEC) {
    float depth = texelFetch(u_sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
    return depth < 1.0 ? distanceAtDepth(depth, originEC, directionEC) : NO_DISTANCE;
}

// Distance along the ray to the nearest particle; NO_DISTANCE where none was drawn.
float particleDistance(vec3 originEC, vec3 directionEC) {
    vec4 texel = texelFetch(u_particleDepth, ivec2(gl_FragCoord.xy), 0);
    if (texel.a < 0.5) return NO_DISTANCE;
    return distanceAtDepth(unpackDepth24(texel), originEC, directionEC);
}

// The part of the ray between this frustum's near and far planes: Cesium draws the frusta back to front, so
// each composites its own slab of the ray over the farther ones and the slabs add up to the whole ray.
vec2 frustumInterval(vec3 originEC, vec3 directionEC) {
    if (directionEC.z > -1.0e-9) return vec2(0.0, NO_DISTANCE);
    float tNear = (-czm_currentFrustum.x - originEC.z) / directionEC.z;
    float tFar = (-czm_currentFrustum.y - originEC.z) / directionEC.z;
    return vec2(tNear, tFar);
}

vec4 particleColor() {
    return texelFetch(u_particleColor, ivec2(gl_FragCoord.xy), 0) * u_fusion.y;
}

// Composites the particle behind what the ray has gathered so far (front to back, premultiplied): Eq. 12,
// C_f = C_s + [1 - alpha (1 - lambda)] C, and the volume behind a translucent particle still shows through it.
vec4 compositeParticle(vec4 gathered, vec4 particle) {
    float particleWeight = 1.0 - gathered.a * (1.0 - u_fusion.x);
    return vec4(gathered.rgb + particleWeight * particle.rgb, 1.0 - (1.0 - gathered.a) * (1.0 - particle.a));
}
