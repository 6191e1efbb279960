import { readdir, readFile } from "node:fs/promises";
import { join } from "node:path";
import { PNG } from "pngjs";
import { readManifest, readTile, writeTileSet } from "../../../../data-tools/index.js";
import {
  analyticOptions,
  analyticSlab,
  pngChunkTypes,
  referenceBlockMean,
  scratchFolder,
  testGrid,
} from "./synthetic.js";

// 501 × 271 columns: two LOD levels, 2 × 2 tiles at the finest (with partial edge tiles) and odd sizes so the
// coarse level has partial blocks at its east and north edges.
const grid = testGrid(501, 271);
let scratch: Awaited<ReturnType<typeof scratchFolder>>;
beforeAll(async () => {
  scratch = await scratchFolder();
});
afterAll(async () => {
  await scratch.remove();
});

describe.each([16, 8] as const)("a %i-bit tile set of an analytic field", (bits) => {
  let result: Awaited<ReturnType<typeof writeTileSet>>;
  const progress: Array<[number, number]> = [];
  const outDir = () => join(scratch.dir, `set-${bits}`);

  beforeAll(async () => {
    result = await writeTileSet({
      ...analyticOptions(outDir(), grid, bits),
      onProgress: (done, total) => progress.push([done, total]),
    });
  });

  test("has two levels, 2 × 2 tiles at the finest and one at level 0, for 2 variables × 2 times", async () => {
    const manifest = await readManifest(outDir());
    expect(
      manifest.tiles.levels.map((level) => [level.longitude.count, level.latitude.count, level.tilesX, level.tilesY]),
    ).toEqual([
      [251, 136, 1, 1],
      [501, 271, 2, 2],
    ]);
    expect(result.tileCount).toBe(2 * 2 * 5);
    expect(progress).toHaveLength(20);
    expect(progress.at(-1)).toEqual([20, 20]);
    expect(result.outDir).toBe(outDir());
  });

  test("every finest tile decodes to the source within the manifest's maxError", async () => {
    const manifest = await readManifest(outDir());
    const finest = manifest.tiles.levels.length - 1;
    for (const [name, entry] of Object.entries(manifest.variables)) {
      for (let t = 0; t < 2; t++) {
        const source = analyticSlab(grid, name, t);
        const scale = entry.quantization[t].scale;
        let worst = 0;
        for (let y = 0; y < 2; y++) {
          for (let x = 0; x < 2; x++) {
            const tile = await readTile(outDir(), name, t, { level: finest, x, y });
            worst = Math.max(worst, worstDifference(tile, source, 501, 271, 256 * x, 256 * y));
          }
        }
        expect(worst).toBeLessThanOrEqual(entry.maxError);
        expect(entry.maxError).toBeLessThanOrEqual(scale / 2 + 50 * 2 ** -23);
      }
      expect(result.maxErrors[name]).toBe(entry.maxError);
    }
  });

  test("the coarse tile holds the block means of the source, NaN only where a block has no valid cell", async () => {
    const manifest = await readManifest(outDir());
    for (const name of ["u", "v"]) {
      const source = analyticSlab(grid, name, 1);
      const means = referenceBlockMean(source, 501, 271, 3, 2);
      const tile = await readTile(outDir(), name, 1, { level: 0, x: 0, y: 0 });
      expect([tile.width, tile.height, tile.depth]).toEqual([251, 136, 3]);
      // float32 storage of the mean adds at most one rounding to the quantization error.
      const worst = worstDifference(tile, Float32Array.from(means.values), 251, 136, 0, 0);
      expect(worst).toBeLessThanOrEqual(manifest.variables[name].maxError + 50 * 2 ** -23);
      // The lowest level's missing patch is columns 3…9, rows 2…6; a level-0 cell is a 2 × 2 block.
      expect(tile.values[1 + 251 * 1]).not.toBeNaN(); // columns 2–3, rows 2–3: half missing
      expect(tile.values[2 + 251 * 1]).toBeNaN(); // columns 4–5, rows 2–3: all missing
      expect(tile.values[4 + 251 * 3]).not.toBeNaN(); // columns 8–9, rows 6–7: row 7 valid
      const halfBlockMean = (source[8 + 501 * 7] + source[9 + 501 * 7]) / 2;
      expect(Math.abs(tile.values[4 + 251 * 3] - halfBlockMean)).toBeLessThanOrEqual(
        manifest.variables[name].maxError + 1e-5,
      );
    }
  });

  test("the PNGs are greyscale without alpha or colour chunks and decode to the same numbers with pngjs", async () => {
    const manifest = await readManifest(outDir());
    const entry = manifest.variables.u;
    const bytes = await readFile(join(outDir(), "u/1/1/1_0.png"));
    expect(pngChunkTypes(bytes)).toEqual(["IHDR", "IDAT", "IEND"]);
    const colourType = bytes[25];
    const bitDepth = bytes[24];
    expect([colourType, bitDepth]).toEqual([0, bits]);
    const png = PNG.sync.read(Buffer.from(bytes), { skipRescale: true });
    expect(png.alpha).toBe(false);
    const tile = await readTile(outDir(), "u", 1, { level: 1, x: 1, y: 0 });
    expect([png.width, png.height]).toEqual([245, 256 * 3]);
    const { offset, scale } = entry.quantization[1];
    // pngjs expands greyscale to RGBA; the grey code is in the red channel.
    let mismatches = 0;
    let missing = 0;
    for (let i = 0; i < png.width * png.height; i++) {
      const code = png.data[4 * i];
      const value = code === entry.missingCode ? NaN : Math.fround(offset + scale * code);
      if (Number.isNaN(value)) missing++;
      if (!Object.is(value, tile.values[i])) mismatches++;
    }
    expect(mismatches).toBe(0);
    expect(missing).toBe(0);
  });

  test("the missing patch of the lowest level reads back as NaN and nothing else does", async () => {
    const tile = await readTile(outDir(), "v", 0, { level: 1, x: 0, y: 0 });
    const source = analyticSlab(grid, "v", 0);
    let missing = 0;
    let mismatches = 0;
    for (let k = 0; k < 3; k++) {
      for (let j = 0; j < 256; j++) {
        for (let i = 0; i < 256; i++) {
          const isMissing = Number.isNaN(tile.values[i + 256 * (j + 256 * k)]);
          if (isMissing !== Number.isNaN(source[i + 501 * (j + 271 * k)])) mismatches++;
          if (isMissing) missing++;
        }
      }
    }
    expect(mismatches).toBe(0);
    expect(missing).toBe(7 * 5);
  });

  test("records units, names, bits, the missing code, one quantization per time and the provenance", async () => {
    const manifest = await readManifest(outDir());
    expect(manifest.variables.u).toMatchObject({
      role: "u",
      units: "m s-1",
      longName: "U component of wind",
      standardName: "eastward_wind",
      bits,
      missingCode: 2 ** bits - 1,
    });
    expect(manifest.variables.v.longName).toBe("v");
    expect(manifest.variables.v).not.toHaveProperty("standardName");
    expect(manifest.variables.u.quantization).toHaveLength(2);
    expect(manifest.provenance).toMatchObject({
      tool: "typhoon-tiles",
      sources: [{ file: "analytic.nc", format: "netcdf3-classic", variables: ["u", "v"] }],
      conversions: ["none: analytic test field"],
      options: { resolution: "source", bits },
    });
    const pkg = JSON.parse(await readFile(new URL("../../../../package.json", import.meta.url), "utf8"));
    expect(manifest.provenance.toolVersion).toBe(pkg.version);
    expect(Object.keys(manifest)).toEqual(["format", "version", "grid", "times", "variables", "tiles", "provenance"]);
  });

  test("reports bytesWritten as the size of every file it wrote", async () => {
    expect(result.bytesWritten).toBe(await sizeOf(outDir()));
  });

  test("leaves no temporary folder behind", async () => {
    expect((await readdir(scratch.dir)).filter((name) => name.startsWith("."))).toEqual([]);
  });
});

test("8-bit tiles are smaller than 16-bit tiles of the same field", async () => {
  const [size16, size8] = await Promise.all([16, 8].map((bits) => sizeOf(join(scratch.dir, `set-${bits}`))));
  expect(size8).toBeLessThan(size16);
});

async function sizeOf(dir: string): Promise<number> {
  let total = 0;
  for (const entry of await readdir(dir, { recursive: true, withFileTypes: true })) {
    if (entry.isFile()) total += (await readFile(join(entry.parentPath, entry.name))).length;
  }
  return total;
}

/** The worst |tile − source| over a tile placed at (x0, y0) of an nx × ny source; NaN must match NaN. */
function worstDifference(
  tile: { values: Float32Array; width: number; height: number; depth: number },
  source: Float32Array,
  nx: number,
  ny: number,
  x0: number,
  y0: number,
): number {
  let worst = 0;
  for (let k = 0; k < tile.depth; k++) {
    for (let j = 0; j < tile.height; j++) {
      for (let i = 0; i < tile.width; i++) {
        const decoded = tile.values[i + tile.width * (j + tile.height * k)];
        const expected = source[x0 + i + nx * (y0 + j + ny * k)];
        if (Number.isNaN(expected) || Number.isNaN(decoded)) {
          if (Number.isNaN(expected) !== Number.isNaN(decoded)) return Infinity;
          continue;
        }
        worst = Math.max(worst, Math.abs(decoded - expected));
      }
    }
  }
  return worst;
}
