// Density pass, vertex stage: one point per sampled particle (every u_sampleStride-th) into the cell of a
// DENSITY_CELLS × DENSITY_CELLS grid over the spawn rectangle (the part of the domain in view) that holds it,
// summed by additive blending (density.frag.glsl): the count of particles per cell, which the update pass reads
// to shed particles where they crowd. Cells are equal in area: columns by longitude, rows by sin(latitude), as the
// respawn is uniform in area (update.frag.glsl). Particles outside the rectangle, or not alive, are not counted.
// Needs the chunk densityCell.chunk.glsl before it. Texel layouts are the update pass's.

in float a_sample;

uniform highp sampler2D u_position;
uniform highp sampler2D u_state;
uniform float u_textureWidth;
uniform float u_sampleStride;
uniform vec4 u_spawnRectDeg;

void main() {
  gl_PointSize = 1.0;
  int particle = int(a_sample * u_sampleStride);
  int width = int(u_textureWidth);
  int row = particle / width;
  ivec2 texel = ivec2(particle - row * width, row);
  vec4 state = texelFetch(u_state, texel, 0);
  ivec2 cell;
  bool counted = densityCellOf(texelFetch(u_position, texel, 0).xy, u_spawnRectDeg, cell) && state.w > 0.5;
  // The centre of the cell: exactly one pixel of the DENSITY_CELLS-wide viewport.
  vec2 centre = (vec2(cell) + 0.5) / float(DENSITY_CELLS);
  gl_Position = counted ? vec4(centre * 2.0 - 1.0, 0.0, 1.0) : vec4(2.0, 2.0, 2.0, 1.0);
}
