// @ts-check
// The files the fuzz mutates: NetCDF3 classic and 64-bit offset (with packed
// shorts, records, signed bytes) and NetCDF4/HDF5 (zlib chunks, strings).
export const FUZZ_FIXTURES = ["era5-legacy.nc", "uwnd.nc", "era5-cds-new.nc", "height-levels.nc", "bytes.nc"];
