// Builds small, valid tile-format v1 manifests and tile PNGs for the tests.
import { encode } from "fast-png";

/** A valid manifest object (one level, three heights, two times, one 16-bit variable). */
export function goodManifest(): Record<string, unknown> {
  return {
    format: "cesium-typhoon-tiles",
    version: 1,
    grid: {
      longitude: { start: 120, step: 1, count: 4 },
      latitude: { start: 20, step: 1, count: 3 },
      heights: [100, 500, 1500],
      vertical: { name: "pressure_level", units: "hPa", values: [1000, 950, 850], heightSource: "geopotential" },
    },
    times: ["2017-08-22T00:00:00Z", "2017-08-22T03:00:00Z"],
    variables: {
      u: {
        role: "u",
        units: "m s-1",
        longName: "U component of wind",
        bits: 16,
        missingCode: 65535,
        quantization: [
          { offset: -10, scale: 0.001 },
          { offset: -20, scale: 0.002 },
        ],
        maxError: 0.001,
        min: -20,
        max: 40,
      },
    },
    tiles: {
      url: "{variable}/{time}/{level}/{x}_{y}.png",
      maxColumns: 256,
      levels: [
        {
          longitude: { start: 120, step: 1, count: 4 },
          latitude: { start: 20, step: 1, count: 3 },
          tilesX: 1,
          tilesY: 1,
          factor: 1,
        },
      ],
    },
    provenance: {
      tool: "typhoon-tiles",
      toolVersion: "0.1.0",
      created: "2026-12-13T00:00:00Z",
      sources: [{ file: "hato.nc", format: "netcdf3-classic", variables: ["u"] }],
      conversions: [],
      options: { bits: 16 },
    },
  };
}

/** A greyscale PNG of `codes` (width × rows). */
export function greyPng(codes: Uint8Array | Uint16Array, width: number, rows: number, depth: 8 | 16): Uint8Array {
  return encode({ width, height: rows, data: codes, depth, channels: 1 });
}

/** A Response-like object for an injected fetch. */
export function response(status: number, body: Uint8Array | string = new Uint8Array(0)) {
  const bytes = typeof body === "string" ? new TextEncoder().encode(body) : body;
  return {
    ok: status >= 200 && status < 300,
    status,
    statusText: status === 200 ? "OK" : "Error",
    arrayBuffer: async () => bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer,
  };
}

/** A valid manifest object on a global 0.25° grid: four levels, level 0 = 180 × 91 columns in one tile. */
export function globalManifestJson(): Record<string, unknown> {
  const m = goodManifest() as Record<string, any>; // eslint-disable-line @typescript-eslint/no-explicit-any
  m.grid.longitude = { start: 0, step: 0.25, count: 1440 };
  m.grid.latitude = { start: -90, step: 0.25, count: 721 };
  m.tiles.levels = [8, 4, 2, 1].map((f) => {
    const lon = { start: ((f - 1) * 0.25) / 2, step: f * 0.25, count: Math.ceil(1440 / f) };
    const lat = { start: -90 + ((f - 1) * 0.25) / 2, step: f * 0.25, count: Math.ceil(721 / f) };
    return {
      factor: f,
      longitude: lon,
      latitude: lat,
      tilesX: Math.ceil(lon.count / 256),
      tilesY: Math.ceil(lat.count / 256),
    };
  });
  return m;
}
