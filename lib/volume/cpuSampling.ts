/**
 * Reading a level volume on the CPU at texture coordinates, as the GPU reads
 * its 3D textures (clamp to edge, texel centres at (i + ½)/n), in float64.
 */

/** One variable's level at two time steps, index = i + nx·(j + ny·k); NaN is missing. */
export interface VolumeValues {
  values0: Float32Array;
  values1: Float32Array;
  /** value = v0 + (v1 − v0) · weight (Eq. 13). */
  weight: number;
  size: readonly [number, number, number];
}

function clampIndex(i: number, n: number): number {
  return i < 0 ? 0 : i >= n ? n - 1 : i;
}

/** The texel containing the point (what texelFetch of floor(uvw · size) gives), blended in time. */
export function sampleNearest(volume: VolumeValues, u: number, v: number, w: number): number {
  const [nx, ny, nz] = volume.size;
  const i = clampIndex(Math.floor(u * nx), nx);
  const j = clampIndex(Math.floor(v * ny), ny);
  const k = clampIndex(Math.floor(w * nz), nz);
  const index = i + nx * (j + ny * k);
  const a = volume.values0[index];
  return a + (volume.values1[index] - a) * volume.weight;
}

/**
 * Trilinear interpolation with the correct weights (the paper's Eq. 1 as printed drops factors; see docs/volume.md):
 * with fractional offsets (i, j, k), C = Σ C_abc · (a ? i : 1−i)(b ? j : 1−j)(c ? k : 1−k) over a, b, c ∈ {0, 1}.
 */
export function sampleTrilinear(volume: VolumeValues, u: number, v: number, w: number): number {
  const [nx, ny, nz] = volume.size;
  const px = u * nx - 0.5;
  const py = v * ny - 0.5;
  const pz = w * nz - 0.5;
  const x0 = Math.floor(px);
  const y0 = Math.floor(py);
  const z0 = Math.floor(pz);
  const fx = px - x0;
  const fy = py - y0;
  const fz = pz - z0;
  let sum0 = 0;
  let sum1 = 0;
  for (let c = 0; c < 2; c++) {
    const k = clampIndex(z0 + c, nz);
    const wz = c === 0 ? 1 - fz : fz;
    for (let b = 0; b < 2; b++) {
      const j = clampIndex(y0 + b, ny);
      const wy = b === 0 ? 1 - fy : fy;
      for (let a = 0; a < 2; a++) {
        const i = clampIndex(x0 + a, nx);
        const weight = (a === 0 ? 1 - fx : fx) * wy * wz;
        const index = i + nx * (j + ny * k);
        sum0 += weight * volume.values0[index];
        sum1 += weight * volume.values1[index];
      }
    }
  }
  return sum0 + (sum1 - sum0) * volume.weight;
}
