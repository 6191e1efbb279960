// A particle's colour: shared by the ribbon's placement pass (place.frag.glsl) and the heads draw
// (heads.vert.glsl). Needs defined before it: LIFE_FADE_FRACTION (lib/particles/colorRamp.ts).
uniform sampler2D u_colorRamp;
uniform vec2 u_speedRangeMps;
uniform float u_opacity;

// Colour by speed (the ramp) and opacity with the life fade: in over the first and out over the last
// LIFE_FADE_FRACTION of the lifetime, so births and deaths do not blink. State: (age s, lifetime s, birth, alive).
vec4 particleColor(vec4 state, float speedMps) {
  float speedFraction = clamp((speedMps - u_speedRangeMps.x) / max(u_speedRangeMps.y - u_speedRangeMps.x, 1.0e-6), 0.0, 1.0);
  vec3 rampColor = texture(u_colorRamp, vec2(speedFraction, 0.5)).rgb;
  float life = state.x / state.y;
  float lifeFade = smoothstep(0.0, LIFE_FADE_FRACTION, life) * (1.0 - smoothstep(1.0 - LIFE_FADE_FRACTION, 1.0, life));
  return vec4(rampColor, u_opacity * lifeFade);
}
