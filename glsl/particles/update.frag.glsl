// Update pass (Fig. 11): one simulation step of every particle, one texel per particle, written to three
// targets at once: next position, velocity at that position, next state. The life cycle (Fig. 9) runs first:
// a particle past its lifetime, hit by the drop rate, leaving the domain or the view (the visible part of the
// domain, u_spawnRectDeg) or entering missing data is respawned at a random place in the visible part of the
// domain, on one of the spawn heights. Never by its speed: particles in calm air stay as long as others, so
// slow winds keep their share of particles on screen. With EVEN_DENSITY a particle also starts to fade out where
// particles crowd (where the flow converges, as the surface inflow into a typhoon's eye): at the rate
// (1 - crowded / count) * u_densityRatePerS where its cell of the density pass (density.vert.glsl) holds `count`
// particles, more than `crowded` (an even share and twice its Poisson noise), and a respawn place is kept with
// the chance min(1, even share / count) (the last try always), so the surplus goes where particles are sparse.
// Needs defined before it: HEIGHT_COUNT, MAXIMUM_SPAWN_LEVELS, SPAWN_ATTEMPTS, DENSITY_CELLS, LIFE_FADE_FRACTION,
// [VERTICAL_MOTION], [EVEN_DENSITY]; and the chunks random.chunk.glsl, wind.chunk.glsl, one integrator chunk (bool
// integrate(...)) and densityCell.chunk.glsl.
// Texel layouts: position (lon deg, lat deg, height m, 1); velocity (u, v, w m/s, speed m/s);
// state (age s, lifetime s, birth step, alive 1/0).

uniform highp sampler2D u_positionRead;
uniform highp sampler2D u_velocityRead;
uniform highp sampler2D u_stateRead;
uniform float u_dtS;
// Time weight at the start of the step, and its change per simulated second (0 while the field is frozen).
uniform float u_weight0;
uniform float u_weightPerS;
uniform float u_step;
uniform float u_seed;
uniform float u_reset;
uniform vec2 u_lifetimeRangeS;
uniform float u_dropChance;
uniform vec4 u_spawnRectDeg;
uniform float u_spawnHeightsM[MAXIMUM_SPAWN_LEVELS];
uniform float u_spawnHeightCount;
uniform float u_textureWidth;
#ifdef EVEN_DENSITY
uniform highp sampler2D u_density;
// (an even share of the counted particles per cell, the count above which a cell is crowded)
uniform vec2 u_densityShares;
uniform float u_densityRatePerS;
#endif

layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_velocity;
layout(location = 2) out vec4 out_state;

// Salts keep each use of the random numbers independent.
const float SALT_LIFETIME = 1.0;
const float SALT_AGE = 2.0;
const float SALT_DROP = 3.0;
const float SALT_CROWD = 4.0;
const float SALT_SPREAD = 16.0;
const float SALT_PLACE = 8.0;

// Inside the spawn rectangle (west, south, east, north; east - west <= 360), longitudes taken modulo 360.
bool insideSpawnRectangle(vec3 p) {
  float east = mod(p.x - u_spawnRectDeg.x, 360.0);
  return east <= u_spawnRectDeg.z - u_spawnRectDeg.x && p.y >= u_spawnRectDeg.y && p.y <= u_spawnRectDeg.w;
}

#ifdef EVEN_DENSITY
// The chance this step that a particle at `p` is shed because its cell is crowded (0 outside the spawn rectangle
// and where the cell holds no more than an even share). The cells are the density pass's.
float crowdingDropChance(vec3 p) {
  ivec2 cell;
  if (!densityCellOf(p.xy, u_spawnRectDeg, cell)) {
    return 0.0;
  }
  float count = texelFetch(u_density, cell, 0).r;
  float surplus = max(0.0, 1.0 - u_densityShares.y / max(count, 1.0));
  return 1.0 - exp(-u_dtS * u_densityRatePerS * surplus);
}

// The chance a respawn keeps the place `p`: 1 where its cell holds no more than an even share, less where more.
float spawnAcceptance(vec3 p) {
  ivec2 cell;
  if (!densityCellOf(p.xy, u_spawnRectDeg, cell)) {
    return 1.0;
  }
  return min(1.0, u_densityShares.x / max(texelFetch(u_density, cell, 0).r, 1.0));
}
#endif

// Uniform in area over the spawn rectangle (sin of latitude uniform), on the particle's spawn height.
bool respawn(float index, float weight, out vec3 p, out vec3 windMps) {
  float sinSouth = sin(radians(u_spawnRectDeg.y));
  float sinNorth = sin(radians(u_spawnRectDeg.w));
  float height = u_spawnHeightsM[0];
  int level = int(mod(index, u_spawnHeightCount));
  for (int i = 1; i < MAXIMUM_SPAWN_LEVELS; i++) {
    if (i == level) {
      height = u_spawnHeightsM[i];
    }
  }
  for (int attempt = 0; attempt < SPAWN_ATTEMPTS; attempt++) {
    float rx = random01(u_seed, index, u_step, SALT_PLACE + 2.0 * float(attempt));
    float ry = random01(u_seed, index, u_step, SALT_PLACE + 2.0 * float(attempt) + 1.0);
    p = vec3(mix(u_spawnRectDeg.x, u_spawnRectDeg.z, rx), degrees(asin(mix(sinSouth, sinNorth, ry))), height);
    p.x = wrapLongitude(p.x);
#ifdef EVEN_DENSITY
    bool sparseEnough = attempt == SPAWN_ATTEMPTS - 1 ||
      random01(u_seed, index, u_step, SALT_SPREAD + float(attempt)) < spawnAcceptance(p);
#else
    bool sparseEnough = true;
#endif
    if (sparseEnough && windAt(p, clamp(u_weight0 + u_dtS * u_weightPerS, 0.0, 1.0), windMps)) {
      return true;
    }
  }
  return false;
}


void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  float index = float(texel.x) + float(texel.y) * u_textureWidth;
  vec4 position = texelFetch(u_positionRead, texel, 0);
  vec4 velocity = texelFetch(u_velocityRead, texel, 0);
  vec4 state = texelFetch(u_stateRead, texel, 0);

  bool alive = u_reset < 0.5 && state.w > 0.5;
  if (alive) {
    state.x += u_dtS;
    bool dropped = random01(u_seed, index, u_step, SALT_DROP) < u_dropChance;
#ifdef EVEN_DENSITY
    // Shed: its life shortened so that its fade-out starts now (color.chunk.glsl), as before a natural death.
    float fadeOutStart = 1.0 - LIFE_FADE_FRACTION;
    bool fading = state.x >= fadeOutStart * state.y;
    if (!fading && random01(u_seed, index, u_step, SALT_CROWD) < crowdingDropChance(position.xyz)) {
      state.y = state.x / fadeOutStart;
    }
#endif
    alive = state.x < state.y && !dropped;
  }
  if (alive) {
    vec3 p = position.xyz;
    vec3 windMps;
    alive = integrate(p, velocity.xyz, u_dtS, u_weight0, u_weightPerS);
    p.x = wrapLongitude(p.x);
    // The wind at the new place: death in missing data now, the colour, and the next step's k1.
    alive = alive && insideSpawnRectangle(p) && windAt(p, clamp(u_weight0 + u_dtS * u_weightPerS, 0.0, 1.0), windMps);
    if (alive) {
      position = vec4(p, 1.0);
      velocity = vec4(windMps, length(windMps.xy));
    }
  }
  if (!alive) {
    vec3 p;
    vec3 windMps;
    bool placed = respawn(index, u_weight0, p, windMps);
    float lifetime = mix(u_lifetimeRangeS.x, u_lifetimeRangeS.y, random01(u_seed, index, u_step, SALT_LIFETIME));
    // At a reset, ages are spread over the lifetimes so deaths do not all fall on one step.
    float age = u_reset > 0.5 ? lifetime * random01(u_seed, index, u_step, SALT_AGE) : 0.0;
    position = vec4(p, 1.0);
    velocity = vec4(windMps, length(windMps.xy));
    state = vec4(age, lifetime, u_step, placed ? 1.0 : 0.0);
  }
  out_position = position;
  out_velocity = velocity;
  out_state = state;
}
