// Ribbon draw, vertex stage (Fig. 12): each particle is one triangle strip of PARTICLE_VERTICES vertices, drawn
// as indexed triangles (k, k + 1, k + 2), BATCH_PARTICLES particles an instance (ParticleDraw.ts). Vertex 0 is
// the head's tip, u_headLengthPx ahead of the particle along its motion (Fig. 12(1)); then two vertices (the
// ribbon's sides) per point of the trail, from the particle's position through the points stored in the trail
// ring buffer (Fig. 12(2)), so the first triangle is the head, 2 * u_widthPx wide at its base, and the rest the
// trail, u_widthPx wide, fading with the age of its points (Fig. 12(3)), coloured by speed (Fig. 12(4)). Widths
// are in pixels: the sides are offset in window space, after projection, across the trail's window direction.
// Needs defined before it: TRAIL_LENGTH (stored points), SUBDIVISIONS (strip points per trail segment: 1, or
// more with SMOOTH_TRAILS, which follows piecewise quadratic Bezier curves through the points, Eq. 11); and the
// chunk particle.chunk.glsl. Trail texel: (lon deg, lat deg, data height m, birth step), TRAIL_LENGTH blocks of
// the particle texture's size stacked in y (trail.frag.glsl).
// Strip point i: 0 is the particle, i >= 1 lies on segment s = (i - 1) / SUBDIVISIONS (from polyline point s to
// s + 1; polyline point 0 is the particle, k >= 1 the k-th newest stored point) at t = i / SUBDIVISIONS - s in
// (0, 1]. Points of an earlier life of the particle (another birth) end the strip: the first such point collapses
// onto the last good one and the rest onto one point outside the clip volume, so their triangles have no area.
// Drawn by the fusion step into the shared framebuffer (lib/fusion/): with LOG_DEPTH defined it writes Cesium's
// log depth itself (czm_vertexLogDepth here, czm_writeLogDepth in the fragment stage), as no derived command runs.

uniform highp sampler2D u_trail;
uniform float u_textureHeight;
uniform float u_headSlot;
uniform float u_widthPx;
uniform float u_headLengthPx;

out vec4 v_color;

ivec2 particleTexel;
float particleBirth;

// Polyline point k as stored: 0 = the particle's position, k >= 1 = the k-th newest stored point; (lon deg, lat
// deg, data height m, birth step), the birth of the particle's current life for k = 0. Converted to positions only
// where drawn: most points of a young particle are of another life, and end the strip at the price of a fetch.
vec4 polylineTexel(int k) {
  if (k == 0) {
    return vec4(texelFetch(u_position, particleTexel, 0).xyz, particleBirth);
  }
  int slot = int(mod(u_headSlot - float(k - 1) + float(TRAIL_LENGTH), float(TRAIL_LENGTH)));
  return texelFetch(u_trail, particleTexel + ivec2(0, slot * int(u_textureHeight)), 0);
}

#ifdef SMOOTH_TRAILS
vec3 bezier(vec3 a, vec3 control, vec3 b, float t) {
  return mix(mix(a, control, t), mix(control, b, t), t);
}

// The curve at t in [0, 1] along a segment from `start` to `end`: quadratic pieces from midpoint to midpoint with
// the stored points as control points (C1 and local).
vec3 curveAt(vec3 before, vec3 start, vec3 end, vec3 after, float t) {
  if (t < 0.5) {
    return bezier(0.5 * (before + start), start, 0.5 * (start + end), t + 0.5);
  }
  return bezier(0.5 * (start + end), end, 0.5 * (end + after), t - 0.5);
}
#endif

const int POINT_GOOD = 0;
const int POINT_AFTER_GOOD = 1;
const int POINT_BAD = 2;

// Strip point i >= 1 (`atWC`) and the one before it on the same segment (`previousWC`, for the direction):
// POINT_GOOD; POINT_AFTER_GOOD for the first strip point of a segment that ends at a point of another life but
// starts at a good one (`atWC` is then that start, the last good point); POINT_BAD for the rest of another life.
int trailPoint(int i, out vec3 previousWC, out vec3 atWC) {
  int segment = (i - 1) / SUBDIVISIONS;
  vec4 startTexel = polylineTexel(segment);
  vec4 endTexel = polylineTexel(segment + 1);
  bool startGood = startTexel.w == particleBirth;
  if (!startGood || endTexel.w != particleBirth) {
    if (startGood && i - 1 == segment * SUBDIVISIONS) {
      // The last good point, where the strip's first point past it collapses.
      atWC = toPositionWC(startTexel.xyz);
      previousWC = atWC;
      return POINT_AFTER_GOOD;
    }
    return POINT_BAD;
  }
  vec3 start = toPositionWC(startTexel.xyz);
  vec3 end = toPositionWC(endTexel.xyz);
#ifdef SMOOTH_TRAILS
  // Missing neighbours are reflected, so the curve ends exactly at the end points.
  vec4 beforeTexel = segment == 0 ? vec4(0.0) : polylineTexel(segment - 1);
  vec3 before = segment > 0 && beforeTexel.w == particleBirth ? toPositionWC(beforeTexel.xyz) : 2.0 * start - end;
  vec4 afterTexel = segment + 1 >= TRAIL_LENGTH ? vec4(0.0) : polylineTexel(segment + 2);
  vec3 after = segment + 1 < TRAIL_LENGTH && afterTexel.w == particleBirth ? toPositionWC(afterTexel.xyz) : 2.0 * end - start;
  float t = float(i - segment * SUBDIVISIONS) / float(SUBDIVISIONS);
  atWC = curveAt(before, start, end, after, t);
  previousWC = curveAt(before, start, end, after, t - 1.0 / float(SUBDIVISIONS));
#else
  previousWC = start;
  atWC = end;
#endif
  return POINT_GOOD;
}

// Offset across a window direction by `side` (-1 or +1) times half `widthPx`; in place behind the camera, where
// window space has no meaning (the clipper cuts the strip at the near plane).
vec4 sideOf(vec4 clip, vec2 direction, float side, float widthPx) {
  if (clip.w <= 0.0) {
    return clip;
  }
  return offsetByPx(clip, vec2(-direction.y, direction.x) * side * 0.5 * widthPx);
}

void drawRibbon() {
  int vertex;
  int particle = particleOfVertex(vertex);
  gl_Position = CULLED;
  v_color = vec4(0.0);
  if (particle < 0) {
    return;
  }
  particleTexel = particleTexelOf(particle);
  vec4 state = texelFetch(u_state, particleTexel, 0);
  particleBirth = state.z;
  vec3 head = polylineTexel(0).xyz;
  if (state.w < 0.5 || !onMap(head.xy)) {
    return;
  }
  mapReferenceLongitude = head.x;
  int point = (vertex - 1) / 2;
  float side = vertex - 1 - 2 * point == 0 ? -1.0 : 1.0;
  if (vertex == 0 || point == 0) {
    // The head: its tip ahead of the particle, its base at the particle, across the motion.
    vec4 velocity = texelFetch(u_velocity, particleTexel, 0);
    vec4 color = particleColor(state, velocity.w);
    vec3 headWC = toPositionWC(head);
    vec4 headClip = toClip(headWC);
    vec2 direction = windowDirectionOfWind(head, headWC, headClip, velocity.xy);
    gl_Position = vertex == 0 ? offsetByPx(headClip, direction * u_headLengthPx) : sideOf(headClip, direction, side, 2.0 * u_widthPx);
    v_color = color;
    return;
  }
  vec3 previousWC;
  vec3 atWC;
  int status = trailPoint(point, previousWC, atWC);
  if (status != POINT_GOOD) {
    // The first point past the last good one collapses onto it; later ones go outside the clip volume.
    gl_Position = status == POINT_AFTER_GOOD ? toClip(atWC) : CULLED;
    return;
  }
  vec4 velocity = texelFetch(u_velocity, particleTexel, 0);
  vec4 color = particleColor(state, velocity.w);
  vec4 atClip = toClip(atWC);
  vec4 previousClip = toClip(previousWC);
  // Forwards along the motion, as the head's direction, so that the sides do not swap.
  vec2 along = previousClip.w > 0.0 && atClip.w > 0.0 ? toWindowPx(previousClip) - toWindowPx(atClip) : vec2(0.0);
  vec2 direction = dot(along, along) > 1.0e-12 ? normalize(along) : vec2(1.0, 0.0);
  gl_Position = sideOf(atClip, direction, side, u_widthPx);
  // Older points are more transparent: opacity falls linearly to 0 at the oldest stored point.
  float age = float(point) / float(TRAIL_LENGTH * SUBDIVISIONS);
  v_color = vec4(color.rgb, color.a * (1.0 - age));
}

void main() {
  drawRibbon();
  czm_vertexLogDepth();
}
