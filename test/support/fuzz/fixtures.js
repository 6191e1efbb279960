// @ts-check
// The files the fuzz mutates: NetCDF3 classic and 64-bit offset (with packed
// shorts, records, signed bytes), NetCDF4/HDF5 (zlib chunks, strings), and
// files inside Zarr stores (v2 and v3 metadata, blosc, zstd and sharded chunks):
// a store case is the store with one of its files mutated.
import { readFileSync } from "node:fs";
import path from "node:path";

export const FUZZ_FIXTURES = ["era5-legacy.nc", "uwnd.nc", "era5-cds-new.nc", "height-levels.nc", "bytes.nc"];

/**
 * GRIB2 files, after the NetCDF ones so that replayed NetCDF cases keep their numbers: bitmap.grib2
 * holds a message in each packing read (simple, complex, spatial differencing, CCSDS), with bitmaps.
 */
export const FUZZ_GRIB2_FIXTURES = ["grib2/bitmap.grib2"];

/** Zarr stores under test/fixtures and the files in each that cases mutate: metadata and chunks. */
export const FUZZ_STORES = [
  { store: "zarr/era5-cds-v2.zarr", targets: [".zgroup", "u/.zarray", "u/.zattrs", "valid_time/.zarray", "u/1.1.1.1"] },
  { store: "zarr/arco-era5-v3.zarr", targets: ["zarr.json", "u_component_of_wind/c/1/0/0/0", "time/c/0"] },
  { store: "zarr/sharded-v3.zarr", targets: ["zarr.json", "v/c/2/0/0/0"] },
];

/**
 * What the fuzz mutates, read from the fixtures folder: each file, and each target file of each store
 * (with the store it belongs to).
 * @param {string} fixtures the test/fixtures folder
 * @returns {{ name: string, bytes: Uint8Array, store?: { root: string, target: string } }[]}
 */
export function loadFuzzInputs(fixtures) {
  const files = [...FUZZ_FIXTURES, ...FUZZ_GRIB2_FIXTURES].map((name) => ({
    name,
    bytes: new Uint8Array(readFileSync(path.join(fixtures, name))),
  }));
  const stores = FUZZ_STORES.flatMap(({ store, targets }) =>
    targets.map((target) => ({
      name: `${store}/${target}`,
      bytes: new Uint8Array(readFileSync(path.join(fixtures, store, target))),
      store: { root: path.join(fixtures, store), target },
    })),
  );
  return [...files, ...stores];
}
