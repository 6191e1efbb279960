// Particle draws, fragment stage (ribbon.vert.glsl, or heads.vert.glsl with POINT_HEADS): the colour and opacity
// the vertex stage worked out, premultiplied, into the shared framebuffer of the fusion step with depth test and
// depth write (blended ONE, ONE_MINUS_SRC_ALPHA), and the fragment's depth packed in 24 bits into attachment 1
// with alpha 1, which the blend passes through unchanged: the depth test lets only nearer fragments through, so it
// ends as the nearest particle's depth. Hidden where the globe is in front: its depth texture holds the globe also
// when depthTestAgainstTerrain is off, and the copied scene depth does not then. Nearly transparent fragments (the
// oldest ends of trails) are dropped.
// Needs LOG_DEPTH defined when the scene uses a logarithmic depth buffer (written by czm_writeLogDepth), POINT_HEADS
// for the heads draw (a point sprite, cut to the head's triangle here), and the chunk
// glsl/common/depthPacking.chunk.glsl before it.
in vec4 v_color;
#ifdef POINT_HEADS
in vec2 v_direction;
in vec2 v_headShape;
#endif

layout(location = 1) out vec4 out_particleDepth;

const float MINIMUM_ALPHA = 1.0 / 32.0;

// This fragment's depth in the encoding of the depth buffer and of czm_globeDepthTexture.
float fragmentDepth() {
#ifdef LOG_DEPTH
  return log2(v_depthFromNearPlusOne) * czm_oneOverLog2FarDepthFromNearPlusOne;
#else
  return gl_FragCoord.z;
#endif
}

#ifdef POINT_HEADS
// Inside the head's triangle: its base (v_headShape.y wide) half a head behind the sprite's centre, its tip half a
// head ahead, all in units of the sprite's side.
bool insideHead() {
  vec2 fromCentre = gl_PointCoord - 0.5;
  float along = dot(fromCentre, v_direction) / max(v_headShape.x, 1.0e-6) + 0.5;
  float across = abs(dot(fromCentre, vec2(-v_direction.y, v_direction.x)));
  return along >= 0.0 && along <= 1.0 && across <= 0.5 * v_headShape.y * (1.0 - along);
}
#endif

void main() {
  if (v_color.a < MINIMUM_ALPHA) {
    discard;
  }
#ifdef POINT_HEADS
  if (!insideHead()) {
    discard;
  }
#endif
  vec2 screen = (gl_FragCoord.xy - czm_viewport.xy) / czm_viewport.zw;
  float globeDepth = czm_unpackDepth(texture(czm_globeDepthTexture, screen));
  if (globeDepth > 0.0 && globeDepth < 1.0 && fragmentDepth() > globeDepth) {
    discard;
  }
  out_FragColor = vec4(v_color.rgb * v_color.a, v_color.a);
  // Unpacked by glsl/fusion/fusion.chunk.glsl.
  out_particleDepth = packDepth24(fragmentDepth());
  czm_writeLogDepth();
}
