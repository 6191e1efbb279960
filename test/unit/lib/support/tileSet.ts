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
