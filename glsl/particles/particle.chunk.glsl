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

// Cesium's scene modes through one path, as its own primitives do (czm_columbusViewMorph): czm_morphTime is 1 in
// 3D, 0 in 2D and Columbus view, and in between during a morph, where a point is the mix of its globe and map
// positions. The map's world coordinates are (height, easting, northing) of the scene's map projection.
// (Web Mercator flag, the projection's semi-major axis in metres), from frameState.mapProjection.
uniform vec2 u_mapProjection;

// Web Mercator's latitude limit, degrees (the square map): points beyond it are not drawn.
const float MERCATOR_LIMIT_DEG = 85.05112877980659;

// The globe (ECEF) position of (lon deg, lat deg) at a drawn height.
vec3 toGlobeWC(vec2 lonLat, float heightM) {
  float lon = radians(lonLat.x);
  float lat = radians(lonLat.y);
  vec3 normal = vec3(cos(lat) * cos(lon), cos(lat) * sin(lon), sin(lat));
  vec3 k = RADII_SQUARED * normal;
  float gamma = sqrt(dot(normal, k));
  return k / gamma + normal * heightM;
}

// Longitude wrapped into [-180, 180).
float wrappedLongitude(float lonDeg) {
  return lonDeg - 360.0 * floor((lonDeg + 180.0) / 360.0);
}

// The longitude, degrees, a particle's points are unwrapped around on the map: its head's. Set by the vertex stage
// before it places any point. A trail across the antimeridian stays continuous and runs past the map's edge; in
// 2D, Cesium draws the map's edge region twice (a viewport on each side), so each side shows its part.
float mapReferenceLongitude = 0.0;

// The map (2D / Columbus view) position of (lon deg, lat deg) at a drawn height; latitudes beyond Web Mercator's
// limit are clamped onto the map's edge (heads there are not drawn, see onMap).
vec3 toMapWC(vec2 lonLat, float heightM) {
  float a = u_mapProjection.y;
  float reference = wrappedLongitude(mapReferenceLongitude);
  float lon = reference + wrappedLongitude(lonLat.x - reference);
  float lat = radians(clamp(lonLat.y, -MERCATOR_LIMIT_DEG, MERCATOR_LIMIT_DEG));
  float northing = u_mapProjection.x > 0.5 ? a * log(tan(0.25 * czm_pi + 0.5 * lat)) : a * radians(lonLat.y);
  return vec3(heightM, a * radians(lon), northing);
}

// Whether a particle (its head) is drawn in this mode: on a Web Mercator map only within its latitudes.
bool onMap(vec2 lonLat) {
  return czm_morphTime == 1.0 || u_mapProjection.x < 0.5 || abs(lonLat.y) <= MERCATOR_LIMIT_DEG;
}

// World position of a particle point: (lon deg, lat deg, data height m), on the drawn height.
vec3 toPositionWC(vec3 lonLatHeight) {
  float heightM = lonLatHeight.z * u_heightMap.x + u_heightMap.y;
  if (czm_morphTime == 1.0) {
    return toGlobeWC(lonLatHeight.xy, heightM);
  }
  vec3 map = toMapWC(lonLatHeight.xy, heightM);
  return czm_morphTime == 0.0 ? map : mix(map, toGlobeWC(lonLatHeight.xy, heightM), czm_morphTime);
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

// The unit window-space direction the particle at `lonLatHeight` (world `headWC`, clip `headClip`) moves in (its
// horizontal wind, east and north m/s), (1, 0) when it does not move or is behind the camera. On the globe a point
// 100 m ahead along the local east and north; on the map (or in a morph) one 0.01 degree ahead in longitude and
// latitude, as the map's east and north are those.
vec2 windowDirectionOfWind(vec3 lonLatHeight, vec3 headWC, vec4 headClip, vec2 windEN) {
  vec2 wind = windEN / max(length(windEN), 1.0e-6);
  vec3 aheadWC;
  if (czm_morphTime == 1.0) {
    vec3 normal = normalize(headWC);
    vec3 east = normalize(vec3(-headWC.y, headWC.x, 0.0));
    vec3 north = cross(normal, east);
    aheadWC = headWC + (east * wind.x + north * wind.y) * 100.0;
  } else {
    float eastScale = 1.0 / max(cos(radians(lonLatHeight.y)), 0.01);
    aheadWC = toPositionWC(lonLatHeight + vec3(wind.x * eastScale, wind.y, 0.0) * 0.01);
  }
  vec4 aheadClip = toClip(aheadWC);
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
