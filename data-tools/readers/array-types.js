// @ts-check
// The typed array that holds each NetCDF type's raw values, shared by both format back ends.

/**
 * Indexed by NetCDF type name; "string" has none (strings are read separately).
 * @type {Record<string, { new (length: number): import("./types.js").TypedArray; new (buffer: ArrayBuffer, byteOffset?: number, length?: number): import("./types.js").TypedArray; BYTES_PER_ELEMENT: number }>}
 */
export const ARRAY_TYPES = {
  byte: Int8Array,
  ubyte: Uint8Array,
  char: Uint8Array,
  short: Int16Array,
  ushort: Uint16Array,
  int: Int32Array,
  uint: Uint32Array,
  int64: BigInt64Array,
  uint64: BigUint64Array,
  float: Float32Array,
  double: Float64Array,
};
