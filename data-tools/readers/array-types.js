// @ts-check
// The typed array that holds each NetCDF type's raw values, shared by the format back ends, and the
// strides of the C-order arrays they return.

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

/**
 * Element strides of a C-order (last index fastest) array of the given shape.
 * @param {number[]} shape
 * @returns {number[]}
 */
export function cOrderStrides(shape) {
  const strides = new Array(shape.length);
  let stride = 1;
  for (let axis = shape.length - 1; axis >= 0; axis--) {
    strides[axis] = stride;
    stride *= shape[axis];
  }
  return strides;
}
