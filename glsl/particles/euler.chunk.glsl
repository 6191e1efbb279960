// Euler integrator (the paper): p += dt * rate(p, t). One wind sample per step, and that one is the wind the
// previous step stored at the particle's position (k1), so the step fetches no texture at all.
// Needs wind.chunk.glsl before it.
bool integrate(inout vec3 p, vec3 k1WindMps, float dtS, float weight0, float weightPerS) {
  p += dtS * degreesPerSecond(p, k1WindMps);
  return true;
}
