// Shared by the particle draws' vertex stages (ribbon.vert.glsl, heads.vert.glsl): which particle a vertex
// belongs to, and window-space helpers.
// Needs defined before it: BATCH_PARTICLES (particles per instance) and PARTICLE_VERTICES (vertices per
// particle), from ParticleDraw.ts.
// A draw is instanced by batches of particles, not by particle, as SwiftShader has a fixed cost per instance
// (docs/performance.md). a_batchVertex is the vertex's index within its batch (particle * PARTICLE_VERTICES +
// vertex).

in float a_batchVertex;

uniform float u_textureWidth;
uniform float u_particleCount;

// Outside the clip volume: a vertex placed here draws nothing (all of a primitive's vertices must be, or none).
const vec4 CULLED = vec4(2.0, 2.0, 2.0, 1.0);

// This vertex's particle, or -1 past the last one (the last batch is not full); `vertex` its index within the
// particle's vertices.
int particleOfVertex(out int vertex) {
  int local = int(a_batchVertex);
  int inBatch = local / PARTICLE_VERTICES;
  vertex = local - inBatch * PARTICLE_VERTICES;
  int particle = gl_InstanceID * BATCH_PARTICLES + inBatch;
  return particle < int(u_particleCount) ? particle : -1;
}

// The particle's texel in the state textures (one per particle, row by row).
ivec2 particleTexelOf(int particle) {
  int width = int(u_textureWidth);
  int row = particle / width;
  return ivec2(particle - row * width, row);
}

// Window pixels of a clip position in front of the camera.
vec2 toWindowPx(vec4 clip) {
  return clip.xy / clip.w * 0.5 * czm_viewport.zw;
}

// Moves a clip position by `offsetPx` window pixels (widths and lengths in pixels whatever the zoom).
vec4 offsetByPx(vec4 clip, vec2 offsetPx) {
  clip.xy += offsetPx * czm_pixelRatio * 2.0 / czm_viewport.zw * clip.w;
  return clip;
}

// The unit window direction from clip position `from` to `to`, (1, 0) when either is behind the camera or they
// fall on one pixel.
vec2 windowDirection(vec4 from, vec4 to) {
  if (from.w <= 0.0 || to.w <= 0.0) {
    return vec2(1.0, 0.0);
  }
  vec2 along = toWindowPx(to) - toWindowPx(from);
  return dot(along, along) > 1.0e-12 ? normalize(along) : vec2(1.0, 0.0);
}
