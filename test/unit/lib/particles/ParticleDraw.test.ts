// The ribbon draw's geometry without a GPU: how many vertices a particle's strip has, and how the strips of one
// batch join so that the triangles between two particles have no area (the vertex stage reads only the index).
import {
  BATCH_PARTICLES,
  batchVertices,
  ribbonVertexCount,
  SMOOTH_SUBDIVISIONS,
} from "../../../../lib/particles/ParticleDraw";

test("a strip has the head's tip and two vertices per point: the particle and each stored point", () => {
  expect(ribbonVertexCount(2, 1)).toBe(7);
  expect(ribbonVertexCount(12, 1)).toBe(27);
  // Smoothing adds strip points, not quads: SMOOTH_SUBDIVISIONS per stored point.
  expect(ribbonVertexCount(12, SMOOTH_SUBDIVISIONS)).toBe(1 + 2 * (1 + 12 * SMOOTH_SUBDIVISIONS));
  // The longest smoothed strip still fits a batch below float32's exact integers.
  expect(BATCH_PARTICLES * (ribbonVertexCount(64, SMOOTH_SUBDIVISIONS) + 2)).toBeLessThan(2 ** 24);
});

/** The triangles of a strip, as vertex values. */
function stripTriangles(vertices: Float32Array): number[][] {
  const triangles = [];
  for (let i = 0; i + 2 < vertices.length; i++) triangles.push([vertices[i], vertices[i + 1], vertices[i + 2]]);
  return triangles;
}

test("the strips of a batch join through repeated vertices only: every triangle is one particle's", () => {
  const perParticle = ribbonVertexCount(2, 1);
  const vertices = batchVertices(3, perParticle);
  expect(vertices.length).toBe(3 * (perParticle + 2));
  // Each particle's vertices appear in order, its first and last twice.
  expect(Array.from(vertices.subarray(0, perParticle + 2))).toEqual([0, 0, 1, 2, 3, 4, 5, 6, 6]);
  const particleOf = (v: number) => Math.floor(v / perParticle);
  for (const triangle of stripTriangles(vertices)) {
    const particles = new Set(triangle.map(particleOf));
    const distinct = new Set(triangle).size;
    // A triangle spanning two particles repeats a vertex, so it has no area.
    if (particles.size > 1) expect(distinct).toBeLessThan(3);
  }
  // Every real triangle of each particle's strip is there: perParticle − 2 per particle.
  const real = stripTriangles(vertices).filter((t) => new Set(t).size === 3);
  expect(real.length).toBe(3 * (perParticle - 2));
});

test("heads are one point per particle, without joins", () => {
  expect(Array.from(batchVertices(4, 1))).toEqual([0, 1, 2, 3]);
});
