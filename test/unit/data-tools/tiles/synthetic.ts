// Analytic test fields for the tile writer, and the reference computations the tests compare tiles against.
import { mkdtemp, rm } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";

export interface TestGrid {
  longitude: { start: number; step: number; count: number };
  latitude: { start: number; step: number; count: number };
  heights: number[];
  vertical: { name: string; units: string; values: number[]; heightSource: string };
}

/** A regular grid of nx × ny columns and three pressure levels. */
export function testGrid(nx: number, ny: number): TestGrid {
  return {
    longitude: { start: 105, step: 0.25, count: nx },
    latitude: { start: 10, step: 0.25, count: ny },
    heights: [110.8, 323.4, 762.3],
    vertical: { name: "pressure_level", units: "hPa", values: [1000, 975, 925], heightSource: "geopotential" },
  };
}

/**
 * A smooth vortex-like field that differs per variable, time and level, with a missing patch on the lowest level
 * (as terrain would make) so that coarse blocks mix valid and missing cells.
 */
export function analyticSlab(grid: TestGrid, variable: string, timeIndex: number): Float32Array {
  const nx = grid.longitude.count;
  const ny = grid.latitude.count;
  const nz = grid.heights.length;
  const sign = variable === "u" ? 1 : -1;
  const slab = new Float32Array(nx * ny * nz);
  for (let z = 0; z < nz; z++) {
    for (let y = 0; y < ny; y++) {
      for (let x = 0; x < nx; x++) {
        const i = x + nx * (y + ny * z);
        if (z === 0 && x >= 3 && x < 10 && y >= 2 && y < 7) {
          slab[i] = NaN;
          continue;
        }
        const dx = (x - nx / 2 - 5 * timeIndex) / nx;
        const dy = (y - ny / 2) / ny;
        slab[i] = sign * 40 * Math.sin(6 * dx + 3 * dy) * Math.exp(-4 * (dx * dx + dy * dy)) + 2 * z - timeIndex;
      }
    }
  }
  return slab;
}

/** Reference block mean, written independently of pyramid.js: the mean of the valid cells of each block. */
export function referenceBlockMean(slab: Float32Array, nx: number, ny: number, nz: number, factor: number) {
  const outNx = Math.ceil(nx / factor);
  const outNy = Math.ceil(ny / factor);
  const out = new Float64Array(outNx * outNy * nz);
  for (let k = 0; k < nz; k++) {
    for (let j = 0; j < outNy; j++) {
      for (let i = 0; i < outNx; i++) {
        let sum = 0;
        let count = 0;
        for (let y = j * factor; y < Math.min(ny, (j + 1) * factor); y++) {
          for (let x = i * factor; x < Math.min(nx, (i + 1) * factor); x++) {
            const value = slab[x + nx * (y + ny * k)];
            if (!Number.isNaN(value)) {
              sum += value;
              count++;
            }
          }
        }
        out[i + outNx * (j + outNy * k)] = count > 0 ? sum / count : NaN;
      }
    }
  }
  return { values: out, nx: outNx, ny: outNy };
}

/** A fresh empty folder for one test; remove it with the returned function. */
export async function scratchFolder(): Promise<{ dir: string; remove: () => Promise<void> }> {
  const dir = await mkdtemp(join(tmpdir(), "tiles-test-"));
  return { dir, remove: () => rm(dir, { recursive: true, force: true }) };
}

/** The chunk types of a PNG file, in order. */
export function pngChunkTypes(bytes: Uint8Array): string[] {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const types: string[] = [];
  for (let at = 8; at < bytes.length;) {
    const length = view.getUint32(at);
    types.push(String.fromCharCode(...bytes.subarray(at + 4, at + 8)));
    at += 12 + length;
  }
  return types;
}

/** writeTileSet options for variables u and v of the analytic field at two times. */
export function analyticOptions(outDir: string, grid: TestGrid, bits: 8 | 16) {
  return {
    outDir,
    grid,
    times: ["2017-08-22T00:00:00Z", "2017-08-22T03:00:00Z"],
    variables: [
      { name: "u", units: "m s-1", role: "u" as const, longName: "U component of wind", standardName: "eastward_wind" },
      { name: "v", units: "m s-1", role: "v" as const },
    ],
    readSlab: async (variable: string, timeIndex: number) => analyticSlab(grid, variable, timeIndex),
    bits,
    provenance: {
      sources: [{ file: "analytic.nc", format: "netcdf3-classic", variables: ["u", "v"] }],
      conversions: ["none: analytic test field"],
      options: { resolution: "source" },
    },
  };
}
