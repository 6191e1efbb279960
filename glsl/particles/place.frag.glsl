// Placement pass (ribbon draw only): where each point of each particle's ribbon is in world space, written once
// per step, and again only when the drawn heights, the scene mode, the morph or the colours change. The ribbon's
// vertex stage then fetches positions instead of converting them: a stored point is converted once here, not at
// each of the four strip vertices that read it (two sides of its own strip point, two of the next). Positions are
// relative to u_origin, the centre of the draw's bounds, which the vertex stage adds back relative to the eye in
// two float32 halves (ribbon.vert.glsl).
// Needs the chunks position.chunk.glsl, color.chunk.glsl and placement.chunk.glsl before it. Reads the update
// pass's state textures (update.frag.glsl) and the trail ring buffer (trail.frag.glsl: TRAIL_LENGTH blocks of the
// particle texture's size stacked in y, the newest in slot u_headSlot).
uniform highp sampler2D u_position;
uniform highp sampler2D u_velocity;
uniform highp sampler2D u_state;
uniform highp sampler2D u_trail;
uniform float u_textureHeight;
uniform float u_headSlot;
uniform vec3 u_origin;

out vec4 out_placed;

void main() {
  int rows = int(u_textureHeight);
  ivec2 fragment = ivec2(gl_FragCoord.xy);
  int block = fragment.y / rows;
  ivec2 texel = ivec2(fragment.x, fragment.y - block * rows);
  vec4 state = texelFetch(u_state, texel, 0);
  vec3 head = texelFetch(u_position, texel, 0).xyz;
  if (block == COLOR_BLOCK) {
    out_placed = particleColor(state, texelFetch(u_velocity, texel, 0).w);
    return;
  }
  float drawn = state.w >= 0.5 && onMap(head.xy) ? 1.0 : 0.0;
  mapReferenceLongitude = head.x;
  if (block == 0 || block == AHEAD_BLOCK) {
    vec3 headWC = toPositionWC(head);
    vec3 placed = block == 0 ? headWC : aheadOfWind(head, headWC, texelFetch(u_velocity, texel, 0).xy);
    out_placed = vec4(placed - u_origin, drawn);
    return;
  }
  // The block-th newest stored point; drawn when it is of the particle's current life (its birth step).
  int slot = int(mod(u_headSlot - float(block - 1) + float(TRAIL_LENGTH), float(TRAIL_LENGTH)));
  vec4 stored = texelFetch(u_trail, texel + ivec2(0, slot * rows), 0);
  out_placed = vec4(toPositionWC(stored.xyz) - u_origin, stored.w == state.z ? drawn : 0.0);
}
