// Ribbon draw, vertex stage (Fig. 12): each particle is one triangle strip of PARTICLE_VERTICES vertices, drawn
// as indexed triangles (k, k + 1, k + 2), BATCH_PARTICLES particles an instance (ParticleDraw.ts). Vertex 0 is
// the head's tip, u_headLengthPx ahead of the particle along its motion (Fig. 12(1)); then two vertices (the
// ribbon's sides) per strip point, from the particle's position through the points stored in the trail ring
// buffer (Fig. 12(2)), so the first triangle is the head, 2 * u_widthPx wide at its base, and the rest the
// trail, u_widthPx wide, fading with the age of its points (Fig. 12(3)), coloured by speed (Fig. 12(4)). Widths
// are in pixels: the sides are offset in window space, after projection, across the trail's window direction.
// Every position comes placed in world space by the placement pass (place.frag.glsl): a vertex fetches two or
// four points and its particle's colour, and converts nothing.
// Needs defined before it: TRAIL_LENGTH (stored points), POINT_STRIDE and DRAWN_SEGMENTS (the trail's level of
// detail, lib/particles/trailDetail.ts: drawn segment s joins the stored points s * POINT_STRIDE and
// (s + 1) * POINT_STRIDE, the last one ending at the oldest point; DRAWN_SEGMENTS of them), SUBDIVISIONS (strip
// points per drawn segment: 1, or more with SMOOTH_TRAILS, which follows piecewise quadratic Bezier curves through
// the points, Eq. 11); and the chunks placement.chunk.glsl and particle.chunk.glsl.
// Strip point i: 0 is the particle, i >= 1 lies on drawn segment s = (i - 1) / SUBDIVISIONS at
// t = i / SUBDIVISIONS - s in (0, 1]. Points not drawn (of an earlier life of the particle, or of a particle not
// drawn) end the strip: the first such point collapses onto the last drawn one and the rest onto one point outside
// the clip volume, so their triangles have no area.
// Drawn by the fusion step into the shared framebuffer (lib/fusion/): with LOG_DEPTH defined it writes Cesium's
// log depth itself (czm_vertexLogDepth here, czm_writeLogDepth in the fragment stage), as no derived command runs.

uniform highp sampler2D u_placed;
uniform float u_textureHeight;
uniform float u_widthPx;
uniform float u_headLengthPx;
// The placement's origin (u_origin of place.frag.glsl) in two float32 halves (lib/geometry/encodedPosition.ts).
uniform vec3 u_originHigh;
uniform vec3 u_originLow;

out vec4 v_color;

ivec2 particleTexel;
// The placement's origin relative to the eye, exact to float32 however far both are from the Earth's centre
// (czm_translateRelativeToEye's sum).
vec3 originFromEye;

vec4 placedPoint(int block) {
  return texelFetch(u_placed, placedTexel(particleTexel, block, int(u_textureHeight)), 0);
}

// Point k of the drawn polyline: 0 the particle, k >= 1 stored point k * POINT_STRIDE (the oldest at most).
vec4 polylinePoint(int k) {
  return placedPoint(min(k * POINT_STRIDE, TRAIL_LENGTH));
}

vec4 clipOfPlaced(vec3 placed) {
  return czm_modelViewProjectionRelativeToEye * vec4(placed + originFromEye, 1.0);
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

const int POINT_DRAWN = 0;
const int POINT_COLLAPSED = 1;
const int POINT_CULLED = 2;

// Strip point `strip` (`at`) and a point just ahead of it along the motion (`forward`, for the direction):
// POINT_DRAWN; POINT_COLLAPSED for the first strip point of a segment that ends at a point not drawn but starts at
// a drawn one (`at` is then that start, the last drawn point); POINT_CULLED for the rest.
int stripPoint(int strip, out vec3 at, out vec3 forward) {
  if (strip == 0) {
    vec4 head = placedPoint(0);
    at = head.xyz;
    forward = placedPoint(AHEAD_BLOCK).xyz;
    return head.w > 0.5 ? POINT_DRAWN : POINT_CULLED;
  }
  int segment = (strip - 1) / SUBDIVISIONS;
  vec4 start = polylinePoint(segment);
  vec4 end = polylinePoint(segment + 1);
  bool startDrawn = start.w > 0.5;
  if (!startDrawn || end.w < 0.5) {
    at = start.xyz;
    forward = at;
    return startDrawn && strip - 1 == segment * SUBDIVISIONS ? POINT_COLLAPSED : POINT_CULLED;
  }
#ifdef SMOOTH_TRAILS
  // Missing neighbours are reflected, so the curve ends exactly at the end points.
  vec4 before = segment == 0 ? vec4(0.0) : polylinePoint(segment - 1);
  vec3 beforeAt = before.w > 0.5 ? before.xyz : 2.0 * start.xyz - end.xyz;
  vec4 after = segment + 1 >= DRAWN_SEGMENTS ? vec4(0.0) : polylinePoint(segment + 2);
  vec3 afterAt = after.w > 0.5 ? after.xyz : 2.0 * end.xyz - start.xyz;
  float t = float(strip - segment * SUBDIVISIONS) / float(SUBDIVISIONS);
  at = curveAt(beforeAt, start.xyz, end.xyz, afterAt, t);
  forward = curveAt(beforeAt, start.xyz, end.xyz, afterAt, t - 1.0 / float(SUBDIVISIONS));
#else
  at = end.xyz;
  forward = start.xyz;
#endif
  return POINT_DRAWN;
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
  originFromEye = (u_originHigh - czm_encodedCameraPositionMCHigh) + (u_originLow - czm_encodedCameraPositionMCLow);
  int strip = vertex == 0 ? 0 : (vertex - 1) / 2;
  vec3 at;
  vec3 forward;
  int status = stripPoint(strip, at, forward);
  if (status != POINT_DRAWN) {
    gl_Position = status == POINT_COLLAPSED ? clipOfPlaced(at) : CULLED;
    return;
  }
  vec4 atClip = clipOfPlaced(at);
  vec2 direction = windowDirection(atClip, clipOfPlaced(forward));
  if (vertex == 0) {
    gl_Position = offsetByPx(atClip, direction * u_headLengthPx);
  } else {
    float side = vertex - 1 - 2 * strip == 0 ? -1.0 : 1.0;
    gl_Position = sideOf(atClip, direction, side, strip == 0 ? 2.0 * u_widthPx : u_widthPx);
  }
  // Older points are more transparent: opacity falls linearly to 0 at the oldest stored point.
  vec4 color = placedPoint(COLOR_BLOCK);
  float age = float(strip) / float(DRAWN_SEGMENTS * SUBDIVISIONS);
  v_color = vec4(color.rgb, color.a * (1.0 - age));
}

void main() {
  drawRibbon();
  czm_vertexLogDepth();
}
