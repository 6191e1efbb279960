// The layout of the ribbon's placement texture (written by place.frag.glsl, read by ribbon.vert.glsl; sized in
// lib/particles/RibbonPlacement.ts): blocks of the particle texture's size, one texel per particle in each,
// stacked in y. Block k in 0 … TRAIL_LENGTH is polyline point k (0 the particle, k >= 1 its k-th newest stored
// point), block AHEAD_BLOCK a point ahead of the particle along its wind, block COLOR_BLOCK its colour. A point
// texel is (world position - u_origin, metres; 1 where drawn, else 0).
// Needs defined before it: TRAIL_LENGTH, AHEAD_BLOCK, COLOR_BLOCK (RibbonPlacement.ts).

// The texel of `particleTexel` in `block`, for particle textures `rows` texels high.
ivec2 placedTexel(ivec2 particleTexel, int block, int rows) {
  return particleTexel + ivec2(0, block * rows);
}
