// Classic RK4 integrator: k1 (the stored wind at the particle), k2 and k3 at t + dt/2, k4 at t + dt, blended
// 1/6, 1/3, 1/3, 1/6. Three more wind samples (12 texture fetches, 18 with w) per step.
// Needs wind.chunk.glsl before it.
bool integrate(inout vec3 p, vec3 k1WindMps, float dtS, float weight0, float weightPerS) {
  vec3 k1 = degreesPerSecond(p, k1WindMps);
  float weightHalf = clamp(weight0 + 0.5 * dtS * weightPerS, 0.0, 1.0);
  float weightEnd = clamp(weight0 + dtS * weightPerS, 0.0, 1.0);
  vec3 wind;
  vec3 p2 = p + 0.5 * dtS * k1;
  if (!windAt(p2, weightHalf, wind)) {
    return false;
  }
  vec3 k2 = degreesPerSecond(p2, wind);
  vec3 p3 = p + 0.5 * dtS * k2;
  if (!windAt(p3, weightHalf, wind)) {
    return false;
  }
  vec3 k3 = degreesPerSecond(p3, wind);
  vec3 p4 = p + dtS * k3;
  if (!windAt(p4, weightEnd, wind)) {
    return false;
  }
  vec3 k4 = degreesPerSecond(p4, wind);
  p += dtS * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  return true;
}
