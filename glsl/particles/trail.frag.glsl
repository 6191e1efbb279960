// Trail pass: copies each particle's new position into the trail ring buffer (Fig. 12(2)). The trail texture
// holds TRAIL_LENGTH blocks of the particle texture's size stacked in y; the viewport selects the block of the
// slot being written, so this copies one block. Texel: (lon deg, lat deg, height m, birth step), the birth
// step telling the draw which stored points belong to the particle's current life.
// Needs nothing defined before it.
uniform highp sampler2D u_position;
uniform highp sampler2D u_state;
uniform float u_slotOffset;

out vec4 out_trailPoint;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy) - ivec2(0, int(u_slotOffset));
  vec4 position = texelFetch(u_position, texel, 0);
  vec4 state = texelFetch(u_state, texel, 0);
  // A particle that found no place to spawn stores a birth no live particle has.
  out_trailPoint = vec4(position.xyz, state.w > 0.5 ? state.z : -1.0);
}
