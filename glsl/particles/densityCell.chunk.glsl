// The cells of the particle density grid, shared by the density pass (density.vert.glsl) and the update pass
// (update.frag.glsl): DENSITY_CELLS × DENSITY_CELLS over a rectangle (west, south, east, north degrees; east - west
// <= 360, longitudes taken modulo 360), equal in area: columns by longitude, rows by sin(latitude), as the respawn is
// uniform in area. Needs defined before it: DENSITY_CELLS (lib/particles/DensityPass.ts).

// The cell holding (lon deg, lat deg), false outside the rectangle.
bool densityCellOf(vec2 lonLat, vec4 rectDeg, out ivec2 cell) {
  float x = mod(lonLat.x - rectDeg.x, 360.0) / (rectDeg.z - rectDeg.x);
  float sinSouth = sin(radians(rectDeg.y));
  float y = (sin(radians(lonLat.y)) - sinSouth) / (sin(radians(rectDeg.w)) - sinSouth);
  cell = ivec2(floor(min(vec2(x, y), 0.999999) * float(DENSITY_CELLS)));
  return x >= 0.0 && x <= 1.0 && y >= 0.0 && y <= 1.0;
}
