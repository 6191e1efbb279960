// Zarr v2 and v3 stores, in a folder and over HTTP, read as NetCDF files are: values against the
// fixtures' formulas, only the chunks a slab needs, and a clear error naming the chunk for each way
// an object store fails (missing, 5xx, no answer, corrupted bytes, Range ignored).
import { cp, mkdtemp, readdir, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { jest } from "@jest/globals";
import { main } from "../../../../data-tools/cli/main.js";
import { openNetCDF } from "../../../../data-tools/readers/open.js";
import { detectRoles } from "../../../../data-tools/readers/roles.js";
import { openZarr } from "../../../../data-tools/readers/zarr.js";
import { readManifest } from "../../../../data-tools/tiles/reader.js";
import { serveFolder } from "../../../support/zarr-server.js";
import { T_HOURS, axis, expectGrid, fixture, float32Tolerance, omega, windU, windV } from "./fixture-formulas.js";

const STORES = fixture("zarr");
const HOURS_1900_TO_2017_08_22 = (Date.UTC(2017, 7, 22) - Date.UTC(1900, 0, 1)) / 3_600_000;
const ARCO_AXES = { t: T_HOURS, level: [200, 500, 850], lat: axis(90, -5, 37), lon: axis(0, 5, 72) };
const CDS_AXES = { t: T_HOURS, level: [1000, 850, 500, 200], lat: axis(25, -0.5, 21), lon: axis(110, 0.5, 21) };

let scratch: string;
beforeAll(async () => {
  scratch = await mkdtemp(join(tmpdir(), "typhoon-zarr-"));
});
afterAll(async () => {
  await rm(scratch, { recursive: true, force: true });
});

/** Runs the CLI with its output captured. */
async function cli(argv: string[]) {
  const errors: string[] = [];
  const error = jest.spyOn(console, "error").mockImplementation((...args) => void errors.push(args.join(" ")));
  const write = jest.spyOn(process.stdout, "write").mockImplementation(() => true);
  try {
    return { code: await main(argv), errors: errors.join("\n") };
  } finally {
    error.mockRestore();
    write.mockRestore();
  }
}

/** A copy of a fixture store that a test may damage. */
async function copyOf(name: string) {
  const copy = await mkdtemp(join(scratch, "store-"));
  await cp(join(STORES, name), join(copy, name), { recursive: true });
  return join(copy, name);
}

describe("Zarr stores read as NetCDF files", () => {
  it("reads ARCO-ERA5's layout (v3, consolidated, one chunk per global hour) with its names and units", async () => {
    const file = await openNetCDF(join(STORES, "arco-era5-v3.zarr"));
    try {
      expect(file.format).toBe("zarr-v3");
      expect(file.dimensions.map((d) => [d.name, d.size])).toEqual([
        ["time", 3],
        ["level", 3],
        ["latitude", 37],
        ["longitude", 72],
      ]);
      expect(detectRoles(file)).toMatchObject({
        u_component_of_wind: "u",
        v_component_of_wind: "v",
        vertical_velocity: "omega",
        geopotential: "geopotential",
        level: "vertical",
        latitude: "latitude",
        longitude: "longitude",
        time: "time",
      });
      expect(Array.from(await file.readCoordinate("time"))).toEqual(T_HOURS.map((h) => HOURS_1900_TO_2017_08_22 + h));
      expect(Array.from(await file.readCoordinate("level"))).toEqual([200, 500, 850]);
      expectGrid(await file.read("u_component_of_wind"), ARCO_AXES, windU, float32Tolerance);
      expectGrid(await file.read("vertical_velocity"), ARCO_AXES, omega, float32Tolerance);
    } finally {
      await file.close();
    }
  });

  it("reads v2 without consolidated metadata, its fill value as _FillValue, slabs across chunk borders", async () => {
    const file = await openNetCDF(join(STORES, "era5-cds-v2.zarr"));
    try {
      expect(file.format).toBe("zarr-v2");
      const u = file.variables.find((variable) => variable.name === "u");
      expect(u).toMatchObject({ dimensions: ["valid_time", "pressure_level", "latitude", "longitude"], type: "float" });
      expect(u?.attributes._FillValue).toBeNaN();
      const whole = await file.read("u");
      expectGrid(whole, CDS_AXES, windU, float32Tolerance, [[0, 0, 0, 0]]);
      expectGrid(await file.read("v"), CDS_AXES, windV, float32Tolerance);
      // Chunks are 1 x 2 x 8 x 8: this slab cuts 2 x 2 x 3 x 2 of them, partial ones at every edge.
      const [start, count] = [
        [1, 1, 5, 6],
        [2, 3, 11, 9],
      ];
      const slab = await file.read("u", start, count);
      let index = 0;
      for (let t = 0; t < count[0]; t++)
        for (let k = 0; k < count[1]; k++)
          for (let y = 0; y < count[2]; y++)
            for (let x = 0; x < count[3]; x++, index++) {
              const cell = start[3] + x + 21 * (start[2] + y + 21 * (start[1] + k + 4 * (start[0] + t)));
              expect(slab[index]).toBe(whole[cell]);
            }
    } finally {
      await file.close();
    }
  });

  it("reads v3 shards (inner chunks by byte range)", async () => {
    const file = await openNetCDF(join(STORES, "sharded-v3.zarr"));
    try {
      const axes = { t: T_HOURS, level: [850, 500], lat: axis(15, 1, 11), lon: axis(110, 1, 11) };
      expectGrid(await file.read("u"), axes, windU, float32Tolerance);
      expectGrid(await file.read("v", [2, 0, 0, 0], [1, 2, 11, 11]), { ...axes, t: [12] }, windV, float32Tolerance);
    } finally {
      await file.close();
    }
  });

  it("names what is wrong with a folder that is no store, a lone array, broken metadata", async () => {
    const empty = await mkdtemp(join(scratch, "empty-"));
    await expect(openNetCDF(empty)).rejects.toThrow(
      `${empty}: has no Zarr metadata (no zarr.json, .zmetadata or .zgroup in this folder)`,
    );
    await expect(openNetCDF(join(STORES, "era5-cds-v2.zarr", "u"))).rejects.toThrow(
      /is a single Zarr array; typhoon-tiles reads a group/,
    );
    const broken = await copyOf("arco-era5-v3.zarr");
    await writeFile(join(broken, "zarr.json"), '{"zarr_format": 3, "node_type": "gro');
    await expect(openNetCDF(broken)).rejects.toThrow(/arco-era5-v3\.zarr: "zarr\.json" is not valid Zarr metadata/);
  });

  it("refuses a missing chunk and a corrupted one, naming its key", async () => {
    const store = await copyOf("era5-cds-v2.zarr");
    await rm(join(store, "u", "1.0.0.1"));
    await writeFile(join(store, "v", "2.1.2.2"), Buffer.from("not blosc at all"));
    const file = await openNetCDF(store);
    try {
      await expect(file.read("u", [1, 0, 0, 0], [1, 1, 21, 21])).rejects.toThrow(
        `${store}: chunk "u/1.0.0.1" is missing from the store`,
      );
      await expect(file.read("v")).rejects.toThrow(
        `chunk "v/2.1.2.2" cannot be decoded (it gives 0 values; its shape [1,2,8,8] holds 128)`,
      );
      await expect(file.read("u", [0, 0, 0, 0], [1, 1, 21, 21])).resolves.toHaveLength(441);
    } finally {
      await file.close();
    }
  });
});

describe("Zarr over HTTP", () => {
  let server: Awaited<ReturnType<typeof serveFolder>>;
  beforeEach(async () => {
    server = await serveFolder(STORES);
  });
  afterEach(async () => {
    await server.close();
  });
  // Retries without waiting; a request's time limit long enough for any CI machine, except where a time-out is tested.
  const quick = { retries: 2, backoffMs: 1, timeoutMs: 60_000 };
  const U_CHUNK_1 = "arco-era5-v3.zarr/u_component_of_wind/c/1/0/0/0";

  it("fetches the consolidated metadata once and only the chunks a slab needs; counts the bytes", async () => {
    const file = await openNetCDF(`${server.url}/arco-era5-v3.zarr`);
    const slab = await file.read("u_component_of_wind", [1, 1, 10, 20], [1, 1, 5, 5]);
    expectGrid(slab, { t: [6], level: [500], lat: axis(40, -5, 5), lon: axis(100, 5, 5) }, windU, float32Tolerance);
    expect(server.requests.map((request) => request.key)).toEqual(["arco-era5-v3.zarr/zarr.json", U_CHUNK_1]);
    expect(file.bytesRead?.()).toBe(server.requests.reduce((sum, request) => sum + request.bytes, 0));
    await file.close();
  });

  it("retries 5xx with backoff, and does not retry a refusal", async () => {
    server.faults.set(U_CHUNK_1, { status: 503, times: 2 });
    const file = await openZarr(`${server.url}/arco-era5-v3.zarr`, quick);
    const variable = file.variables.find((entry) => entry.name === "u_component_of_wind")!;
    await expect(file.readSlab(variable, [1, 0, 0, 0], [1, 3, 37, 72])).resolves.toHaveLength(3 * 37 * 72);
    expect(server.requests.filter((request) => request.key === U_CHUNK_1).map((request) => request.status)).toEqual([
      503, 503, 200,
    ]);
    server.faults.set("arco-era5-v3.zarr/u_component_of_wind/c/2/0/0/0", { status: 403 });
    await expect(file.readSlab(variable, [2, 0, 0, 0], [1, 1, 1, 1])).rejects.toThrow(
      `"u_component_of_wind/c/2/0/0/0": the server answered HTTP 403`,
    );
    expect(server.requests.filter((request) => request.status === 403)).toHaveLength(1);
  });

  it("retries a connection lost midway through a chunk (read as a stream), and reads it whole", async () => {
    server.faults.set(U_CHUNK_1, { drop: true, times: 1 });
    const file = await openZarr(`${server.url}/arco-era5-v3.zarr`, quick);
    const variable = file.variables.find((entry) => entry.name === "u_component_of_wind")!;
    const slab = await file.readSlab(variable, [1, 0, 0, 0], [1, 3, 37, 72]);
    expectGrid(new Float32Array(slab as Float32Array), { ...ARCO_AXES, t: [6] }, windU, float32Tolerance);
    expect(server.requests.filter((request) => request.key === U_CHUNK_1)).toHaveLength(2);
  });

  it("names the chunk that 404s, times out, or is corrupted", async () => {
    const file = await openZarr(`${server.url}/arco-era5-v3.zarr`, quick);
    const variable = file.variables.find((entry) => entry.name === "u_component_of_wind")!;
    const read = () => file.readSlab(variable, [1, 0, 0, 0], [1, 1, 1, 1]);
    server.faults.set(U_CHUNK_1, { status: 404 });
    await expect(read()).rejects.toThrow(`chunk "u_component_of_wind/c/1/0/0/0" is missing from the store`);
    server.faults.set(U_CHUNK_1, { hang: true });
    // The server never answers, so the 0.3 s limit is the event awaited, not a race with the machine's speed.
    const impatient = await openZarr(`${server.url}/arco-era5-v3.zarr`, { ...quick, timeoutMs: 300 });
    const impatientU = impatient.variables.find((entry) => entry.name === "u_component_of_wind")!;
    const readImpatiently = () => impatient.readSlab(impatientU, [1, 0, 0, 0], [1, 1, 1, 1]);
    await expect(readImpatiently()).rejects.toThrow(
      `"u_component_of_wind/c/1/0/0/0" could not be fetched after 3 tries (last: no answer within 0.3 s)`,
    );
    server.faults.set(U_CHUNK_1, { corrupt: true });
    await expect(read()).rejects.toThrow(/chunk "u_component_of_wind\/c\/1\/0\/0\/0" cannot be decoded/);
    // Corrupted bytes are the store's, not the network's: no retry.
    expect(server.requests.filter((request) => request.key === U_CHUNK_1 && request.status === 200)).toHaveLength(1);
  });

  it("reads shards from a server that ignores Range, and refuses an HTTP store it cannot list", async () => {
    const plain = await serveFolder(STORES, { honourRange: false });
    try {
      const file = await openNetCDF(`${plain.url}/sharded-v3.zarr`);
      const axes = { t: T_HOURS, level: [850, 500], lat: axis(15, 1, 11), lon: axis(110, 1, 11) };
      expectGrid(await file.read("u"), axes, windU, float32Tolerance);
      expect(plain.requests.some((request) => request.range !== undefined && request.status === 200)).toBe(true);
    } finally {
      await plain.close();
    }
    await expect(openNetCDF(`${server.url}/era5-cds-v2.zarr`)).rejects.toThrow(
      /era5-cds-v2\.zarr: has no consolidated metadata, and a store over HTTP cannot be listed; consolidate it once/,
    );
  });

  it("builds from a URL the tile set a folder gives, reading only the bbox's chunks, publishing no query", async () => {
    const fromFolder = join(scratch, "from-folder");
    const fromUrl = join(scratch, "from-url");
    const crop = ["--bbox", "110,15,116,21"];
    expect((await cli(["build", join(STORES, "sharded-v3.zarr"), "--out", fromFolder, ...crop])).code).toBe(0);
    const url = `${server.url}/sharded-v3.zarr?token=secret`;
    expect((await cli(["build", url, "--out", fromUrl, ...crop])).code).toBe(0);
    for (const name of await readdir(fromFolder, { recursive: true })) {
      if (!name.endsWith(".png")) continue;
      expect(await readFile(join(fromUrl, name))).toEqual(await readFile(join(fromFolder, name)));
    }
    // The crop lies in inner chunk (0, 0) of 2 x 2: one chunk per variable and time step, and each shard's index.
    const chunkReads = server.requests.filter((request) => /\/(u|v)\/c\//.test(request.key));
    expect(chunkReads.filter((request) => !request.range?.startsWith("bytes=-"))).toHaveLength(2 * 3);
    expect(chunkReads.filter((request) => request.range?.startsWith("bytes=-"))).toHaveLength(2 * 3);
    const manifest = await readManifest(fromUrl);
    expect(manifest.provenance.sources.map((source: { file: string }) => source.file)).toEqual([
      `${server.url}/sharded-v3.zarr`,
    ]);
  });

  it("a build whose chunk fails writes nothing and says which chunk", async () => {
    process.env.TYPHOON_TILES_HTTP_RETRIES = "1";
    process.env.TYPHOON_TILES_HTTP_BACKOFF_MS = "1";
    try {
      server.faults.set("arco-era5-v3.zarr/v_component_of_wind/c/2/0/0/0", { status: 500 });
      const parent = await mkdtemp(join(scratch, "failed-"));
      const result = await cli(["build", `${server.url}/arco-era5-v3.zarr`, "--out", join(parent, "tiles")]);
      expect(result.code).toBe(1);
      expect(result.errors).toContain(
        `"v_component_of_wind/c/2/0/0/0" could not be fetched after 2 tries (last: HTTP 500)`,
      );
      expect(await readdir(parent)).toEqual([]);
    } finally {
      delete process.env.TYPHOON_TILES_HTTP_RETRIES;
      delete process.env.TYPHOON_TILES_HTTP_BACKOFF_MS;
    }
  });
});
