// @ts-check
// Writes a Zarr v3 store in ARCO-ERA5's layout for bench:tiles: its variable names, 37 pressure levels
// (int64 hPa), latitude 90 → −90 and longitude 0 → 359.75 at 0.25°, hourly int64 times in hours since
// 1900, and one chunk per variable and hour holding the whole globe at every level (1 × 37 × 721 × 1440
// float32, 154 MB), compressed with Blosc LZ4 and byte shuffle. The wind is a Hato-like vortex moving
// west-north-west on a zonal background, with a small hashed perturbation so that chunks compress
// about as much as real float32 fields (1.2–1.5×) rather than to nothing.
import { mkdirSync, rmSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import Blosc from "numcodecs/blosc";

export const ARCO_LEVELS_HPA = [
  1, 2, 3, 5, 7, 10, 20, 30, 50, 70, 100, 125, 150, 175, 200, 225, 250, 300, 350, 400, 450, 500, 550, 600, 650, 700,
  750, 775, 800, 825, 850, 875, 900, 925, 950, 975, 1000,
];
/** ARCO-ERA5's grid step, degrees. */
const ARCO_STEP = 0.25;
const NZ = ARCO_LEVELS_HPA.length;
const VARIABLES = [
  { name: "u_component_of_wind", long: "U component of wind", short: "u", units: "m s**-1" },
  { name: "v_component_of_wind", long: "V component of wind", short: "v", units: "m s**-1" },
  { name: "vertical_velocity", long: "Vertical velocity", short: "w", units: "Pa s**-1" },
];
const BLOSC = { id: "blosc", cname: "lz4", clevel: 5, shuffle: 1, blocksize: 0 };

/**
 * @param {string} store the folder to write (replaced)
 * @param {{ firstHour: Date, hours: number, step?: number }} options `step`: the grid's step, degrees (default
 *   ARCO-ERA5's 0.25; a coarser one makes a smaller store of the same layout, for tests)
 * @returns {Promise<{ chunkBytes: number }>}
 */
export async function writeArcoStore(store, { firstHour, hours, step = ARCO_STEP }) {
  const grid = { nx: Math.round(360 / step), ny: Math.round(180 / step) + 1, step };
  const { nx: NX, ny: NY } = grid;
  rmSync(store, { recursive: true, force: true });
  mkdirSync(store, { recursive: true });
  const hours1900 = (firstHour.getTime() - Date.UTC(1900, 0, 1)) / 3_600_000;
  /** @type {Record<string, object>} */
  const metadata = {};
  /**
   * @param {string} name
   * @param {ArrayLike<number>} values
   * @param {"int64" | "float64"} type
   * @param {Record<string, string>} attributes
   */
  const coordinate = (name, values, type, attributes) => {
    metadata[name] = arrayMetadata([values.length], [values.length], type, [name], attributes, null);
    writeArray(
      store,
      name,
      "c/0",
      type === "int64" ? new BigInt64Array(Array.from(values, BigInt)) : Float64Array.from(values),
    );
  };
  coordinate(
    "time",
    Array.from({ length: hours }, (_, hour) => hours1900 + hour),
    "int64",
    {
      units: "hours since 1900-01-01",
      calendar: "proleptic_gregorian",
    },
  );
  coordinate("level", ARCO_LEVELS_HPA, "int64", { long_name: "pressure_level", units: "millibars" });
  coordinate(
    "latitude",
    Array.from({ length: NY }, (_, y) => 90 - step * y),
    "float64",
    { units: "degrees_north" },
  );
  coordinate(
    "longitude",
    Array.from({ length: NX }, (_, x) => step * x),
    "float64",
    { units: "degrees_east" },
  );
  const codec = Blosc.fromConfig(BLOSC);
  const noise = hashedNoise(1 << 20);
  const chunk = new Float32Array(NX * NY * NZ);
  let chunkBytes = 0;
  for (const [index, variable] of VARIABLES.entries()) {
    metadata[variable.name] = arrayMetadata(
      [hours, NZ, NY, NX],
      [1, NZ, NY, NX],
      "float32",
      ["time", "level", "latitude", "longitude"],
      { long_name: variable.long, short_name: variable.short, units: variable.units },
      "blosc",
    );
    for (let hour = 0; hour < hours; hour++) {
      fillHour(chunk, index, hour, noise, grid);
      const encoded = new Uint8Array(await codec.encode(new Uint8Array(chunk.buffer)));
      chunkBytes += encoded.length;
      mkdirSync(path.join(store, variable.name, "c", String(hour), "0", "0"), { recursive: true });
      writeFileSync(path.join(store, variable.name, "c", String(hour), "0", "0", "0"), encoded);
    }
  }
  for (const [name, document] of Object.entries(metadata)) {
    writeFileSync(path.join(store, name, "zarr.json"), JSON.stringify(document));
  }
  const root = {
    zarr_format: 3,
    node_type: "group",
    attributes: {},
    consolidated_metadata: { kind: "inline", must_understand: false, metadata },
  };
  writeFileSync(path.join(store, "zarr.json"), JSON.stringify(root));
  return { chunkBytes };
}

/**
 * One variable at one hour, index x + NX·(y + NY·z) as the chunk stores it (level slowest).
 * @param {Float32Array} chunk
 * @param {number} variable 0 u, 1 v, 2 omega
 * @param {number} hour
 * @param {Float32Array} noise
 * @param {{ nx: number, ny: number, step: number }} grid
 */
function fillHour(chunk, variable, hour, noise, { nx: NX, ny: NY, step }) {
  // Hato's centre moves from 125° E, 19° N towards the west-north-west at about 5 m/s.
  const centreLon = 125 - 0.18 * hour;
  const centreLat = 19 + 0.05 * hour;
  const plane = new Float32Array(NX * NY);
  for (let y = 0; y < NY; y++) {
    const lat = 90 - step * y;
    const coslat = Math.cos((lat * Math.PI) / 180);
    for (let x = 0; x < NX; x++) {
      const lon = step * x;
      const dx = (lon - centreLon) * coslat;
      const dy = lat - centreLat;
      const r = Math.hypot(dx, dy) + 1e-6;
      // A Rankine-like vortex: 60 m/s at 0.4°, decaying as r^-0.6 beyond.
      const speed = r < 0.4 ? 60 * (r / 0.4) : 60 * (0.4 / r) ** 0.6;
      const swirl = variable === 0 ? (-speed * dy) / r : variable === 1 ? (speed * dx) / r : -0.02 * speed;
      plane[x + NX * y] = swirl;
    }
  }
  for (let z = 0; z < NZ; z++) {
    const pressure = ARCO_LEVELS_HPA[z];
    const vortexWeight = pressure > 200 ? ((pressure - 200) / 800) ** 0.5 : 0;
    const background = variable === 0 ? 30 * Math.sin((Math.PI * pressure) / 1000) : 0;
    const offset = NX * NY * z;
    const noiseOffset = (z * 7919 + hour * 104729 + variable * 15485863) & ((1 << 20) - 1);
    for (let cell = 0; cell < NX * NY; cell++) {
      chunk[offset + cell] =
        background + vortexWeight * plane[cell] + 0.3 * noise[(noiseOffset + cell) & ((1 << 20) - 1)];
    }
  }
}

/** @param {number} length */
function hashedNoise(length) {
  const noise = new Float32Array(length);
  let state = 2017082312;
  for (let index = 0; index < length; index++) {
    state = (Math.imul(state, 1103515245) + 12345) >>> 0;
    noise[index] = state / 2 ** 32 - 0.5;
  }
  return noise;
}

/**
 * @param {number[]} shape
 * @param {number[]} chunks
 * @param {string} type
 * @param {string[]} dimensions
 * @param {Record<string, string>} attributes
 * @param {"blosc" | null} compressor
 */
function arrayMetadata(shape, chunks, type, dimensions, attributes, compressor) {
  const typesize = type === "float32" ? 4 : 8;
  return {
    zarr_format: 3,
    node_type: "array",
    shape,
    data_type: type,
    chunk_grid: { name: "regular", configuration: { chunk_shape: chunks } },
    chunk_key_encoding: { name: "default", configuration: { separator: "/" } },
    fill_value: type === "int64" ? 0 : "NaN",
    codecs: [
      { name: "bytes", configuration: { endian: "little" } },
      ...(compressor
        ? [{ name: "blosc", configuration: { cname: "lz4", clevel: 5, shuffle: "shuffle", typesize, blocksize: 0 } }]
        : []),
    ],
    attributes,
    dimension_names: dimensions,
  };
}

/**
 * @param {string} store
 * @param {string} name
 * @param {string} key
 * @param {BigInt64Array | Float64Array} values
 */
function writeArray(store, name, key, values) {
  const file = path.join(store, name, ...key.split("/"));
  mkdirSync(path.dirname(file), { recursive: true });
  writeFileSync(file, new Uint8Array(values.buffer));
}

// node arco-store.js STORE FIRST_HOUR_ISO HOURS: writes the store and prints {"chunkBytes": …} (for zarr-case.js).
if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const [store, firstHour, hours] = process.argv.slice(2);
  const result = await writeArcoStore(store, { firstHour: new Date(firstHour), hours: Number(hours) });
  process.stdout.write(`${JSON.stringify(result)}\n`);
}
