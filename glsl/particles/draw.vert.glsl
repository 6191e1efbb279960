// Draw pass, vertex stage (Fig. 12): every six vertices are one screen-facing quad of one particle: its head (an
// oriented rectangle along the motion, Fig. 12(1)) or one piece of its trail through the points stored in the
// trail ring buffer (Fig. 12(2)), fading with the age of the points (Fig. 12(3)) and coloured by speed
// (Fig. 12(4)). Widths are in pixels: corners are offset in window space, after projection.
// Needs defined before it: TRAIL_LENGTH (stored points), SUBDIVISIONS (quads per trail segment: 1, or more
// with SMOOTH_TRAILS, which follows piecewise quadratic Bezier curves through the points, Eq. 11);
// ELLIPSOID_A, ELLIPSOID_B (semi-axes, metres, from lib/shaders/ellipsoid.ts).
// One instance per particle, of 1 + TRAIL_LENGTH * SUBDIVISIONS quads: gl_VertexID / 6 names the quad, a_corner
// = (end 0/1, side -1/+1) its corner. (An instance per quad costs per instance: on SwiftShader that was most of
// the draw, docs/performance.md.)
// Drawn by the fusion step into the shared framebuffer (lib/fusion/): with LOG_DEPTH defined it writes Cesium's
// log depth itself (czm_vertexLogDepth here, czm_writeLogDepth in the fragment stage), as no derived command runs.

in vec2 a_corner;

uniform highp sampler2D u_position;
uniform highp sampler2D u_velocity;
uniform highp sampler2D u_state;
uniform highp sampler2D u_trail;
uniform sampler2D u_colorRamp;
uniform vec2 u_speedRangeMps;
uniform float u_textureWidth;
uniform float u_textureHeight;
uniform float u_headSlot;
uniform float u_widthPx;
uniform float u_headLengthPx;
uniform float u_opacity;
// Drawn height = x * data height + y (the volume's mapping: exaggeration, then the scene's).
uniform vec2 u_heightMap;

out vec4 v_color;

const vec3 RADII_SQUARED = vec3(ELLIPSOID_A * ELLIPSOID_A, ELLIPSOID_A * ELLIPSOID_A, ELLIPSOID_B * ELLIPSOID_B);

ivec2 particleTexel;
float particleBirth;

// World (ECEF) position of a particle point: (lon deg, lat deg, data height m), on the drawn height.
vec3 toPositionWC(vec3 lonLatHeight) {
  float lon = radians(lonLatHeight.x);
  float lat = radians(lonLatHeight.y);
  vec3 normal = vec3(cos(lat) * cos(lon), cos(lat) * sin(lon), sin(lat));
  vec3 k = RADII_SQUARED * normal;
  float gamma = sqrt(dot(normal, k));
  return k / gamma + normal * (lonLatHeight.z * u_heightMap.x + u_heightMap.y);
}

// Point j of the particle's polyline: 0 = the current position, j >= 1 = the j-th newest stored point.
bool pointAt(int j, out vec3 positionWC) {
  if (j == 0) {
    positionWC = toPositionWC(texelFetch(u_position, particleTexel, 0).xyz);
    return true;
  }
  int slot = int(mod(u_headSlot - float(j - 1) + float(TRAIL_LENGTH), float(TRAIL_LENGTH)));
  vec4 point = texelFetch(u_trail, particleTexel + ivec2(0, slot * int(u_textureHeight)), 0);
  positionWC = toPositionWC(point.xyz);
  return point.w == particleBirth;
}

vec4 toClip(vec3 positionWC) {
  return czm_projection * (czm_modelViewRelativeToEye * vec4(positionWC - czm_viewerPositionWC, 1.0));
}

vec3 bezier(vec3 a, vec3 control, vec3 b, float t) {
  return mix(mix(a, control, t), mix(control, b, t), t);
}

// The trail at parameter t in [0, 1] along segment s (from point s to point s + 1).
vec3 trailAt(vec3 before, vec3 start, vec3 end, vec3 after, float t) {
#ifdef SMOOTH_TRAILS
  // Quadratic pieces from midpoint to midpoint with the stored points as control points: C1 and local.
  if (t < 0.5) {
    return bezier(0.5 * (before + start), start, 0.5 * (start + end), t + 0.5);
  }
  return bezier(0.5 * (start + end), end, 0.5 * (end + after), t - 0.5);
#else
  return mix(start, end, t);
#endif
}

vec4 offsetQuad(vec4 clipFrom, vec4 clipTo, float widthPx) {
  vec2 windowFrom = clipFrom.xy / clipFrom.w * czm_viewport.zw;
  vec2 windowTo = clipTo.xy / clipTo.w * czm_viewport.zw;
  vec2 along = windowTo - windowFrom;
  vec2 direction = dot(along, along) > 1.0e-12 ? normalize(along) : vec2(1.0, 0.0);
  vec4 clip = a_corner.x > 0.5 ? clipTo : clipFrom;
  vec2 offsetPx = vec2(-direction.y, direction.x) * a_corner.y * 0.5 * widthPx * czm_pixelRatio;
  clip.xy += offsetPx * 2.0 / czm_viewport.zw * clip.w;
  return clip;
}

const vec4 CULLED = vec4(2.0, 2.0, 2.0, 1.0);

void drawParticle() {
  int particle = gl_InstanceID;
  int piece = gl_VertexID / 6;
  particleTexel = ivec2(particle - (particle / int(u_textureWidth)) * int(u_textureWidth), particle / int(u_textureWidth));
  vec4 state = texelFetch(u_state, particleTexel, 0);
  vec4 velocity = texelFetch(u_velocity, particleTexel, 0);
  particleBirth = state.z;
  gl_Position = CULLED;
  v_color = vec4(0.0);
  if (state.w < 0.5) {
    return;
  }
  float speedFraction = clamp((velocity.w - u_speedRangeMps.x) / max(u_speedRangeMps.y - u_speedRangeMps.x, 1.0e-6), 0.0, 1.0);
  vec3 rampColor = texture(u_colorRamp, vec2(speedFraction, 0.5)).rgb;
  // Fade in over the first and out over the last tenth of the lifetime, so births and deaths do not blink.
  float lifeFade = smoothstep(0.0, 0.1, state.x / state.y) * (1.0 - smoothstep(0.9, 1.0, state.x / state.y));
  vec4 clipFrom;
  vec4 clipTo;
  float alpha = u_opacity * lifeFade;
  float widthPx = u_widthPx;
  if (piece == 0) {
    vec3 head;
    pointAt(0, head);
    vec3 normal = normalize(head);
    vec3 east = normalize(vec3(-head.y, head.x, 0.0));
    vec3 north = cross(normal, east);
    vec2 wind = velocity.xy / max(length(velocity.xy), 1.0e-6);
    clipTo = toClip(head);
    clipFrom = toClip(head - (east * wind.x + north * wind.y) * 100.0);
    if (clipFrom.w <= 0.0 || clipTo.w <= 0.0) {
      return;
    }
    vec2 along = (clipTo.xy / clipTo.w - clipFrom.xy / clipFrom.w) * czm_viewport.zw;
    // A head of u_headLengthPx pixels whatever the zoom: move its tail along the projected motion.
    vec2 direction = dot(along, along) > 1.0e-12 ? normalize(along) : vec2(1.0, 0.0);
    clipFrom = clipTo;
    clipFrom.xy -= direction * u_headLengthPx * czm_pixelRatio * 2.0 / czm_viewport.zw * clipTo.w;
    widthPx = 2.0 * u_widthPx;
  } else {
    int segment = (piece - 1) / SUBDIVISIONS;
    int sub = piece - 1 - segment * SUBDIVISIONS;
    vec3 start;
    vec3 end;
    if (!pointAt(segment, start) || !pointAt(segment + 1, end)) {
      return;
    }
    vec3 before;
    vec3 after;
    // Missing neighbours are reflected, so the curve ends exactly at the end points.
    if (segment == 0 || !pointAt(segment - 1, before)) {
      before = 2.0 * start - end;
    }
    if (segment + 1 >= TRAIL_LENGTH || !pointAt(segment + 2, after)) {
      after = 2.0 * end - start;
    }
    float t0 = float(sub) / float(SUBDIVISIONS);
    float t1 = float(sub + 1) / float(SUBDIVISIONS);
    clipFrom = toClip(trailAt(before, start, end, after, t0));
    clipTo = toClip(trailAt(before, start, end, after, t1));
    if (clipFrom.w <= 0.0 || clipTo.w <= 0.0) {
      return;
    }
    // Older points are more transparent: opacity falls linearly to 0 at the oldest stored point.
    float age = (float(segment) + (a_corner.x > 0.5 ? t1 : t0)) / float(TRAIL_LENGTH);
    alpha *= 1.0 - age;
  }
  gl_Position = offsetQuad(clipFrom, clipTo, widthPx);
  v_color = vec4(rampColor, alpha);
}

void main() {
  drawParticle();
  czm_vertexLogDepth();
}
