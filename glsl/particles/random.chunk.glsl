// Seeded random numbers for the particle passes: a hash of (seed, particle index, step, salt) mapped to
// [0, 1). No generator state is carried from step to step, so a run is reproduced from its seed alone.
// Needs nothing defined before it.

// PCG output permutation (Jarzynski & Olano, "Hash Functions for GPU Rendering", 2020).
uint particleHash(uint x) {
  uint state = x * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// Uniform in [0, 1) with 24 bits; every argument is a whole number below 2^24.
float random01(float seed, float index, float step, float salt) {
  uint h = particleHash(uint(salt));
  h = particleHash(uint(step) ^ h);
  h = particleHash(uint(index) ^ h);
  h = particleHash(uint(seed) ^ h);
  return float(h >> 8u) / 16777216.0;
}
