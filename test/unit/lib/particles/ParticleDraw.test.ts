// The ribbon draw's geometry without a GPU: how many vertices a particle's strip has, how many particles a batch
// (one instance) holds, and its triangles: each particle's strip, none joining two particles (the vertex stage
// reads only the vertex's index in the batch).
import {
  batchParticles,
  batchTriangleIndices,
  ribbonVertexCount,
  SMOOTH_SUBDIVISIONS,
} from "../../../../lib/particles/ParticleDraw";

test("a strip has the head's tip and two vertices per point: the particle and each stored point", () => {
  expect(ribbonVertexCount(2, 1)).toBe(7);
  expect(ribbonVertexCount(12, 1)).toBe(27);
  // Smoothing adds strip points, not quads: SMOOTH_SUBDIVISIONS per stored point.
  expect(ribbonVertexCount(12, SMOOTH_SUBDIVISIONS)).toBe(1 + 2 * (1 + 12 * SMOOTH_SUBDIVISIONS));
});

test("a batch holds up to 1,024 particles, as many as 16-bit indices reach", () => {
  expect(batchParticles(1)).toBe(1024);
  expect(batchParticles(7)).toBe(1024);
  const longest = ribbonVertexCount(64, SMOOTH_SUBDIVISIONS);
  expect(batchParticles(longest)).toBe(Math.floor(65536 / longest));
  for (const vertices of [7, 27, 131, longest]) {
    expect(batchParticles(vertices) * vertices).toBeLessThanOrEqual(65536);
  }
});

test("a batch's triangles are its particles' strips, each vertex in its own particle's triangles only", () => {
  const perParticle = ribbonVertexCount(2, 1);
  const indices = batchTriangleIndices(3, perParticle);
  expect(indices.length).toBe(3 * (perParticle - 2) * 3);
  // The first particle's strip: (0, 1, 2), (1, 2, 3), … (4, 5, 6).
  expect(Array.from(indices.subarray(0, 6))).toEqual([0, 1, 2, 1, 2, 3]);
  expect(Array.from(indices.subarray(12, 15))).toEqual([4, 5, 6]);
  const particleOf = (v: number) => Math.floor(v / perParticle);
  for (let t = 0; t < indices.length; t += 3) {
    const triangle = Array.from(indices.subarray(t, t + 3));
    expect(new Set(triangle.map(particleOf)).size).toBe(1);
    expect(new Set(triangle).size).toBe(3);
  }
  // Every vertex of the batch is used.
  expect(new Set(indices).size).toBe(3 * perParticle);
});
