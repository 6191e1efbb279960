// Shared by the particle draws' vertex stages (ribbon.vert.glsl, heads.vert.glsl): which particle a vertex
// belongs to, where the particle is in world and window space, and its colour. Texel layouts are the update
// pass's (update.frag.glsl).
// Needs defined before it: ELLIPSOID_A, ELLIPSOID_B (semi-axes, metres, from lib/shaders/ellipsoid.ts);
// BATCH_PARTICLES (particles per instance) and PARTICLE_VERTICES (vertices per particle), from ParticleDraw.ts.
// A draw is instanced by batches of particles, not by particle, as SwiftShader has a fixed cost per instance
// (docs/performance.md). a_batchVertex is the vertex's index within its batch (particle * PARTICLE_VERTICES +
// vertex).

in float a_batchVertex;

uniform highp sampler2D u_position;
uniform highp sampler2D u_velocity;
uniform highp sampler2D u_state;
uniform sampler2D u_colorRamp;
uniform vec2 u_speedRangeMps;
uniform float u_textureWidth;
uniform float u_particleCount;
uniform float u_opacity;
// Drawn height = x * data height + y (the volume's mapping: exaggeration, then the scene's).
uniform vec2 u_heightMap;

// Outside the clip volume: a vertex placed here draws nothing (all of a primitive's vertices must be, or none).
const vec4 CULLED = vec4(2.0, 2.0, 2.0, 1.0);

const vec3 RADII_SQUARED = vec3(ELLIPSOID_A * ELLIPSOID_A, ELLIPSOID_A * ELLIPSOID_A, ELLIPSOID_B * ELLIPSOID_B);

// This vertex's particle, or -1 past the last one (the last batch is not full); `vertex` its index within the
// particle's vertices.
int particleOfVertex(out int vertex) {
  int local = int(a_batchVertex);
  int inBatch = local / PARTICLE_VERTICES;
  vertex = local - inBatch * PARTICLE_VERTICES;
  int particle = gl_InstanceID * BATCH_PARTICLES + inBatch;
  return particle < int(u_particleCount) ? particle : -1;
}

// The particle's texel in the state textures (one per particle, row by row).
ivec2 particleTexelOf(int particle) {
  int width = int(u_textureWidth);
  int row = particle / width;
  return ivec2(particle - row * width, row);
}

// World (ECEF) position of a particle point: (lon deg, lat deg, data height m), on the drawn height.
vec3 toPositionWC(vec3 lonLatHeight) {
  float lon = radians(lonLatHeight.x);
  float lat = radians(lonLatHeight.y);
  vec3 normal = vec3(cos(lat) * cos(lon), cos(lat) * sin(lon), sin(lat));
  vec3 k = RADII_SQUARED * normal;
  float gamma = sqrt(dot(normal, k));
  return k / gamma + normal * (lonLatHeight.z * u_heightMap.x + u_heightMap.y);
}

// Relative to the eye, so that float32 keeps metre precision near the camera.
vec4 toClip(vec3 positionWC) {
  return czm_modelViewProjectionRelativeToEye * vec4(positionWC - czm_viewerPositionWC, 1.0);
}

// Window pixels of a clip position in front of the camera.
vec2 toWindowPx(vec4 clip) {
  return clip.xy / clip.w * 0.5 * czm_viewport.zw;
}

// Moves a clip position by `offsetPx` window pixels (widths and lengths in pixels whatever the zoom).
vec4 offsetByPx(vec4 clip, vec2 offsetPx) {
  clip.xy += offsetPx * czm_pixelRatio * 2.0 / czm_viewport.zw * clip.w;
  return clip;
}

// The unit window-space direction the particle at `headWC` moves in (its horizontal wind), (1, 0) when it
// does not move or is behind the camera.
vec2 windowDirectionOfWind(vec3 headWC, vec4 headClip, vec2 windEN) {
  vec3 normal = normalize(headWC);
  vec3 east = normalize(vec3(-headWC.y, headWC.x, 0.0));
  vec3 north = cross(normal, east);
  vec2 wind = windEN / max(length(windEN), 1.0e-6);
  vec4 aheadClip = toClip(headWC + (east * wind.x + north * wind.y) * 100.0);
  if (headClip.w <= 0.0 || aheadClip.w <= 0.0) {
    return vec2(1.0, 0.0);
  }
  vec2 along = toWindowPx(aheadClip) - toWindowPx(headClip);
  return dot(along, along) > 1.0e-12 ? normalize(along) : vec2(1.0, 0.0);
}

// Colour by speed (the ramp) and opacity with the life fade: in over the first and out over the last tenth of
// the lifetime, so births and deaths do not blink. State: (age s, lifetime s, birth, alive).
vec4 particleColor(vec4 state, float speedMps) {
  float speedFraction = clamp((speedMps - u_speedRangeMps.x) / max(u_speedRangeMps.y - u_speedRangeMps.x, 1.0e-6), 0.0, 1.0);
  vec3 rampColor = texture(u_colorRamp, vec2(speedFraction, 0.5)).rgb;
  float life = state.x / state.y;
  float lifeFade = smoothstep(0.0, 0.1, life) * (1.0 - smoothstep(0.9, 1.0, life));
  return vec4(rampColor, u_opacity * lifeFade);
}
