// Where a particle point is in world space, in every scene mode: shared by the ribbon's placement pass
// (place.frag.glsl) and the heads draw (heads.vert.glsl). Points are (lon deg, lat deg, data height m).
// Needs defined before it: ELLIPSOID_A, ELLIPSOID_B (semi-axes, metres, from lib/shaders/ellipsoid.ts).

// Drawn height = x * data height + y (the volume's mapping: exaggeration, then the scene's).
uniform vec2 u_heightMap;
// Cesium's scene modes through one path, as its own primitives do (czm_columbusViewMorph): czm_morphTime is 1 in
// 3D, 0 in 2D and Columbus view, and in between during a morph, where a point is the mix of its globe and map
// positions. The map's world coordinates are (height, easting, northing) of the scene's map projection.
// (Web Mercator flag, the projection's semi-major axis in metres), from frameState.mapProjection.
uniform vec2 u_mapProjection;

const vec3 RADII_SQUARED = vec3(ELLIPSOID_A * ELLIPSOID_A, ELLIPSOID_A * ELLIPSOID_A, ELLIPSOID_B * ELLIPSOID_B);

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

// The longitude, degrees, a particle's points are unwrapped around on the map: its head's. Set before any of the
// particle's points is placed. A trail across the antimeridian stays continuous and runs past the map's edge; in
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

// World position of a particle point on the drawn height.
vec3 toPositionWC(vec3 lonLatHeight) {
  float heightM = lonLatHeight.z * u_heightMap.x + u_heightMap.y;
  if (czm_morphTime == 1.0) {
    return toGlobeWC(lonLatHeight.xy, heightM);
  }
  vec3 map = toMapWC(lonLatHeight.xy, heightM);
  return czm_morphTime == 0.0 ? map : mix(map, toGlobeWC(lonLatHeight.xy, heightM), czm_morphTime);
}

// A world point a little ahead of the particle at `lonLatHeight` (world `headWC`) along its horizontal wind (east
// and north m/s), whose window position gives the direction the head points in. On the globe 100 m ahead along
// the local east and north; on the map (or in a morph) 0.01 degree ahead in longitude and latitude, as the map's
// east and north are those.
vec3 aheadOfWind(vec3 lonLatHeight, vec3 headWC, vec2 windEN) {
  vec2 wind = windEN / max(length(windEN), 1.0e-6);
  if (czm_morphTime == 1.0) {
    vec3 normal = normalize(headWC);
    vec3 east = normalize(vec3(-headWC.y, headWC.x, 0.0));
    vec3 north = cross(normal, east);
    return headWC + (east * wind.x + north * wind.y) * 100.0;
  }
  float eastScale = 1.0 / max(cos(radians(lonLatHeight.y)), 0.01);
  return toPositionWC(lonLatHeight + vec3(wind.x * eastScale, wind.y, 0.0) * 0.01);
}
