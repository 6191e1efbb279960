// Wind at a point and time from the field's two bracketing steps (Eq. 13), each read through its bricks' page table
// (glsl/common/bricks.chunk.glsl, before this chunk), with the metric
// conversion of wind (m/s) into degrees per second. Shared by the three integrators and the update pass.
// Needs defined before it: HEIGHT_COUNT (levels in field.grid.heights); EARTH_RADIUS_M (metres) and
// MINIMUM_COS_LATITUDE (the pole guard, cos 89 degrees), from lib/particles/integrators.ts, so the GPU and its
// CPU twin share them; VERTICAL_MOTION to integrate w; STORM_MOTION (after glsl/common/stormMotion.chunk.glsl, in
// degrees) to read each step where the storm track shifts the point to.
// Texture x runs west -> east over the level's cells, y south -> north, z over the irregular heights, so a
// height becomes z through the u_heightsM lookup. NaN texels are missing data.

// Each component's brick atlas and page table per step, and the level's columns and rows.
uniform highp sampler3D u_u0;
uniform highp sampler3D u_u1;
uniform highp sampler3D u_v0;
uniform highp sampler3D u_v1;
uniform highp sampler2D u_uPages0;
uniform highp sampler2D u_uPages1;
uniform highp sampler2D u_vPages0;
uniform highp sampler2D u_vPages1;
#ifdef VERTICAL_MOTION
uniform highp sampler3D u_w0;
uniform highp sampler3D u_w1;
uniform highp sampler2D u_wPages0;
uniform highp sampler2D u_wPages1;
#endif
uniform vec2 u_levelSize;
// west, south, east, north: outer cell edges of the level, degrees; east may exceed 180.
uniform vec4 u_boundsDeg;
// 1.0 when the domain spans all longitudes.
uniform float u_periodic;
uniform float u_heightsM[HEIGHT_COUNT];

// NaN compares false with everything; written this way so no compiler folds an isnan() away.
bool isMissing(float x) {
  return !(abs(x) < 1.0e30);
}

float wrapLongitude(float lonDeg) {
  return u_boundsDeg.x + mod(lonDeg - u_boundsDeg.x, 360.0);
}

// Texture z of a height, or -1.0 outside [lowest, highest level].
float heightToZ(float heightM) {
  if (HEIGHT_COUNT == 1) {
    return abs(heightM - u_heightsM[0]) <= 1.0e-3 ? 0.5 : -1.0;
  }
  if (heightM < u_heightsM[0] - 1.0e-3 || heightM > u_heightsM[HEIGHT_COUNT - 1] + 1.0e-3) {
    return -1.0;
  }
  float k = 0.0;
  for (int i = 0; i < HEIGHT_COUNT - 1; i++) {
    float h0 = u_heightsM[i];
    float h1 = u_heightsM[i + 1];
    if (heightM <= h1 || i == HEIGHT_COUNT - 2) {
      k = float(i) + clamp((heightM - h0) / (h1 - h0), 0.0, 1.0);
      break;
    }
  }
  return (k + 0.5) / float(HEIGHT_COUNT);
}

// True with the domain's texture coordinate of p (lon, lat, height) in uvw.
bool domainCoordinate(vec3 p, out vec3 uvw) {
  float lon = wrapLongitude(p.x);
  float width = u_boundsDeg.z - u_boundsDeg.x;
  uvw = vec3((lon - u_boundsDeg.x) / width, (p.y - u_boundsDeg.y) / (u_boundsDeg.w - u_boundsDeg.y), heightToZ(p.z));
  bool lonInside = u_periodic > 0.5 || lon <= u_boundsDeg.z;
  return lonInside && p.y >= u_boundsDeg.y && p.y <= u_boundsDeg.w && uvw.z >= 0.0;
}

// Wind (u, v, w) in m/s at p and time weight (0 = earlier step, 1 = later); false where missing or outside (p, or
// with STORM_MOTION where p reads either step).
bool windAt(vec3 p, float weight, out vec3 windMps) {
  vec3 uvw0;
  vec3 uvw1;
  windMps = vec3(0.0);
  if (!domainCoordinate(p, uvw0)) {
    return false;
  }
  uvw1 = uvw0;
#ifdef STORM_MOTION
  vec4 shifted = stormMotionPositions(vec2(wrapLongitude(p.x), p.y), weight);
  if (!domainCoordinate(vec3(shifted.xy, p.z), uvw0) || !domainCoordinate(vec3(shifted.zw, p.z), uvw1)) {
    return false;
  }
#endif
  float u0 = brickTexture(u_u0, u_uPages0, uvw0, u_levelSize);
  float v0 = brickTexture(u_v0, u_vPages0, uvw0, u_levelSize);
  windMps.x = u0 + (brickTexture(u_u1, u_uPages1, uvw1, u_levelSize) - u0) * weight;
  windMps.y = v0 + (brickTexture(u_v1, u_vPages1, uvw1, u_levelSize) - v0) * weight;
#ifdef VERTICAL_MOTION
  float w0 = brickTexture(u_w0, u_wPages0, uvw0, u_levelSize);
  windMps.z = w0 + (brickTexture(u_w1, u_wPages1, uvw1, u_levelSize) - w0) * weight;
#endif
  return !(isMissing(windMps.x) || isMissing(windMps.y) || isMissing(windMps.z));
}

// cos of a latitude in radians, |x| <= pi/2, to float32 precision (Taylor series to x^12, error < 1e-8).
// GLSL leaves the precision of cos() unspecified, and SwiftShader's is off by ~1.5e-4 relative: a systematic
// speed error that moved particles 0.0025 degrees too far over 16 degrees of longitude in the tests.
float cosLatitude(float x) {
  float x2 = x * x;
  float series = 1.0 / 479001600.0;
  series = 1.0 / 3628800.0 - x2 * series;
  series = 1.0 / 40320.0 - x2 * series;
  series = 1.0 / 720.0 - x2 * series;
  series = 1.0 / 24.0 - x2 * series;
  series = 0.5 - x2 * series;
  return 1.0 - x2 * series;
}

// d(lon, lat, height)/dt in degrees, degrees and metres per second.
vec3 degreesPerSecond(vec3 p, vec3 windMps) {
  float cosLat = max(cosLatitude(clamp(radians(p.y), -1.5707963, 1.5707963)), MINIMUM_COS_LATITUDE);
  vec3 rate = vec3(degrees(windMps.x / (EARTH_RADIUS_M * cosLat)), degrees(windMps.y / EARTH_RADIUS_M), 0.0);
#ifdef VERTICAL_MOTION
  rate.z = windMps.z;
#endif
  return rate;
}
