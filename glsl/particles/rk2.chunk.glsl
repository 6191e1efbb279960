// Midpoint (RK2) integrator: p += dt * rate(p + dt/2 * k1, t + dt/2). k1 is the stored wind at the particle's
// position; one more wind sample (4 texture fetches, 6 with w) per step. Needs wind.chunk.glsl before it.
bool integrate(inout vec3 p, vec3 k1WindMps, float dtS, float weight0, float weightPerS) {
  vec3 k1 = degreesPerSecond(p, k1WindMps);
  vec3 mid = p + 0.5 * dtS * k1;
  vec3 wind2;
  if (!windAt(mid, clamp(weight0 + 0.5 * dtS * weightPerS, 0.0, 1.0), wind2)) {
    return false;
  }
  p += dtS * degreesPerSecond(mid, wind2);
  return true;
}
