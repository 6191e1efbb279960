// Heads draw, vertex stage (trailStyle "head", for dense fields): one point sprite per particle (BATCH_PARTICLES
// per instance, PARTICLE_VERTICES 1), covering the ribbon draw's head (ribbon.vert.glsl): a square of
// max(u_headLengthPx, 2 * u_widthPx) pixels centred half a head ahead of the particle. The fragment stage
// (draw.frag.glsl with POINT_HEADS) cuts the head's triangle out of it along `v_direction`, the window direction
// of the particle's motion. One vertex a particle needs no placement pass: it converts its own position.
// Needs the chunks position.chunk.glsl, color.chunk.glsl and particle.chunk.glsl before it. Texel layouts are the
// update pass's (update.frag.glsl).

uniform highp sampler2D u_position;
uniform highp sampler2D u_velocity;
uniform highp sampler2D u_state;
uniform float u_widthPx;
uniform float u_headLengthPx;

out vec4 v_color;
// The motion's window direction, y down as gl_PointCoord's.
out vec2 v_direction;
// The head's length and its base's width as fractions of the sprite's side.
out vec2 v_headShape;

// Relative to the eye, so that float32 keeps metre precision near the camera.
vec4 toClip(vec3 positionWC) {
  return czm_modelViewProjectionRelativeToEye * vec4(positionWC - czm_viewerPositionWC, 1.0);
}

void main() {
  int vertex;
  int particle = particleOfVertex(vertex);
  gl_Position = CULLED;
  gl_PointSize = 1.0;
  v_color = vec4(0.0);
  v_direction = vec2(1.0, 0.0);
  v_headShape = vec2(1.0);
  ivec2 particleTexel = particleTexelOf(max(particle, 0));
  vec4 state = texelFetch(u_state, particleTexel, 0);
  vec3 head = texelFetch(u_position, particleTexel, 0).xyz;
  if (particle >= 0 && state.w >= 0.5 && onMap(head.xy)) {
    vec4 velocity = texelFetch(u_velocity, particleTexel, 0);
    mapReferenceLongitude = head.x;
    vec3 headWC = toPositionWC(head);
    vec4 headClip = toClip(headWC);
    if (headClip.w > 0.0) {
      vec2 direction = windowDirection(headClip, toClip(aheadOfWind(head, headWC, velocity.xy)));
      float sidePx = max(max(u_headLengthPx, 2.0 * u_widthPx), 1.0);
      gl_Position = offsetByPx(headClip, direction * 0.5 * u_headLengthPx);
      gl_PointSize = sidePx * czm_pixelRatio;
      v_color = particleColor(state, velocity.w);
      v_direction = vec2(direction.x, -direction.y);
      v_headShape = vec2(u_headLengthPx, 2.0 * u_widthPx) / sidePx;
    }
  }
  czm_vertexLogDepth();
}
