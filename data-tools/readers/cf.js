// @ts-check
// CF decoding of stored values (CF conventions §2.5.1 and §8.1): which raw values are missing,
// and how packed integers become physical values.

/**
 * @typedef {object} Decoding
 * @property {number[]} missingRaw stored values that mean "no data" (`_FillValue`, `missing_value`)
 * @property {number} validMinRaw smallest valid stored value (-Infinity when unbounded)
 * @property {number} validMaxRaw largest valid stored value (Infinity when unbounded)
 * @property {number} scale `scale_factor`, 1 when absent
 * @property {number} offset `add_offset`, 0 when absent
 */

/**
 * @param {import("./types.js").AttributeValue | undefined} value
 * @returns {number[]}
 */
function numbers(value) {
  if (typeof value === "number") return [value];
  if (Array.isArray(value)) return value;
  return [];
}

/**
 * Reads the CF decoding attributes of a variable. Following CF, `_FillValue`, `missing_value` and
 * the valid range are in the stored (packed) type, so they are compared before unpacking.
 * @param {Record<string, import("./types.js").AttributeValue>} attributes
 * @returns {Decoding}
 */
export function decodingOf(attributes) {
  const missing = [...numbers(attributes._FillValue), ...numbers(attributes.missing_value)];
  const range = numbers(attributes.valid_range);
  const [validMin] = numbers(attributes.valid_min);
  const [validMax] = numbers(attributes.valid_max);
  const [scale] = numbers(attributes.scale_factor);
  const [offset] = numbers(attributes.add_offset);
  return {
    // A NaN fill value (as the CDS writes) needs no test: NaN stays NaN through unpacking.
    missingRaw: missing.filter((value) => !Number.isNaN(value)),
    validMinRaw: range.length === 2 ? range[0] : (validMin ?? -Infinity),
    validMaxRaw: range.length === 2 ? range[1] : (validMax ?? Infinity),
    scale: scale ?? 1,
    offset: offset ?? 0,
  };
}

/**
 * Applies CF decoding: missing and out-of-range stored values become NaN, the rest
 * `raw * scale_factor + add_offset`. O(n). Float variables are decoded in place
 * (`raw` is overwritten and returned), so a float32 slab is never held twice:
 * pass stored values this call may own.
 * @param {import("./types.js").TypedArray} raw stored values
 * @param {Decoding} decoding from {@link decodingOf}
 * @returns {Float32Array}
 */
export function decodeToFloat32(raw, decoding) {
  const kind = typedArrayKind(raw);
  const table = SMALL_INTEGER_OFFSETS[kind];
  if (table !== undefined) {
    return decodeByTable(/** @type {Int8Array | Uint8Array | Int16Array | Uint16Array} */ (raw), table, decoding);
  }
  const out = kind === "Float32Array" ? /** @type {Float32Array} */ (raw) : new Float32Array(raw.length);
  return /** @type {Float32Array} */ (decodeInto(out, raw, decoding));
}

/**
 * Integer types of at most 16 bits (ERA5's packed int16 above all), each with the offset that makes its smallest
 * value index 0 of a table of its every value.
 * @type {Record<string, { offset: number, size: number } | undefined>}
 */
const SMALL_INTEGER_OFFSETS = {
  Int8Array: { offset: 128, size: 256 },
  Uint8Array: { offset: 0, size: 256 },
  Int16Array: { offset: 32768, size: 65536 },
  Uint16Array: { offset: 0, size: 65536 },
};

/** Tables of {@link decodeByTable} by decoding (a file's variables share few), 256 KiB each at most. */
const decodedTables = new Map();
const MAXIMUM_DECODED_TABLES = 32;

/**
 * Packed integers of at most 16 bits, decoded through a table of the float32 value of every stored value (made by
 * {@link decodeInto}, so the result is the same to the bit): one lookup per value instead of the comparisons and
 * the multiply-add, which made the decoding of int16-packed ERA5 the largest cost of a build after reading.
 * @param {Int8Array | Uint8Array | Int16Array | Uint16Array} raw
 * @param {{ offset: number, size: number }} table
 * @param {Decoding} decoding
 */
function decodeByTable(raw, { offset, size }, decoding) {
  const { missingRaw, validMinRaw, validMaxRaw, scale, offset: addOffset } = decoding;
  const key = `${size}|${offset}|${missingRaw.join(",")}|${validMinRaw}|${validMaxRaw}|${scale}|${addOffset}`;
  let values = decodedTables.get(key);
  if (values === undefined) {
    const everyValue = new Float64Array(size);
    for (let i = 0; i < size; i++) everyValue[i] = i - offset;
    values = /** @type {Float32Array} */ (decodeInto(new Float32Array(size), everyValue, decoding));
    if (decodedTables.size >= MAXIMUM_DECODED_TABLES) decodedTables.clear();
    decodedTables.set(key, values);
  }
  const out = new Float32Array(raw.length);
  for (let index = 0; index < raw.length; index++) out[index] = values[raw[index] + offset];
  return out;
}

/**
 * Like {@link decodeToFloat32} but in float64, for coordinates (int64 seconds since 1970 stay exact).
 * @param {import("./types.js").TypedArray} raw
 * @param {Decoding} decoding
 * @returns {Float64Array}
 */
export function decodeToFloat64(raw, decoding) {
  return /** @type {Float64Array} */ (decodeInto(new Float64Array(raw.length), raw, decoding));
}

/**
 * The typed array's class name, checked without instanceof: arrays read by the NetCDF4 worker thread
 * are made in another realm than this module's (and test runners add more).
 * @param {import("./types.js").TypedArray} array
 */
function typedArrayKind(array) {
  return Object.prototype.toString.call(array).slice(8, -1);
}

/**
 * @param {Float32Array | Float64Array} out
 * @param {import("./types.js").TypedArray} raw
 * @param {Decoding} decoding
 */
function decodeInto(out, raw, decoding) {
  const { missingRaw, validMinRaw, validMaxRaw, scale, offset } = decoding;
  const identity = scale === 1 && offset === 0;
  // BigInt arrays are compared as numbers: exact for every value below 2^53.
  const isBig = typedArrayKind(raw).startsWith("Big");
  for (let index = 0; index < raw.length; index++) {
    const value = isBig ? Number(raw[index]) : /** @type {number} */ (raw[index]);
    if (value < validMinRaw || value > validMaxRaw || (missingRaw.length > 0 && missingRaw.includes(value))) {
      out[index] = NaN;
    } else {
      out[index] = identity ? value : value * scale + offset;
    }
  }
  return out;
}
