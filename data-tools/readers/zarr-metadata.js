// @ts-check
// The metadata of a Zarr store as this tool's variables: which arrays the root group holds (from
// consolidated metadata, else by listing the folder), their dimension names (v3 dimension_names,
// v2 xarray's _ARRAY_DIMENSIONS), element types, and CF attributes as a NetCDF file would give them
// (xarray keeps _FillValue in v2's fill_value and writes it base64-encoded in v3's attributes).
import * as zarr from "zarrita";
import { DataError } from "../errors.js";

/** @type {Readonly<Record<string, import("./types.js").NetCDFType>>} */
const TYPE_BY_DTYPE = {
  int8: "byte",
  uint8: "ubyte",
  int16: "short",
  uint16: "ushort",
  int32: "int",
  uint32: "uint",
  int64: "int64",
  uint64: "uint64",
  float32: "float",
  float64: "double",
};

/**
 * @typedef {object} ZarrArrayEntry
 * @property {import("./types.js").Variable} variable
 * @property {zarr.Array<any, any>} array
 * @property {((coords: number[]) => string) | undefined} streamedKey where the chunks are Blosc frames of
 *   little-endian values in C order and nothing else (zarr-python's default, ARCO-ERA5's): the key of a chunk,
 *   for reading it as a stream (zarr.js); undefined for any other codec pipeline, read through zarrita
 */

/**
 * Reads a store's metadata.
 * @param {import("./zarr-store.js").ZarrStore} store
 * @returns {Promise<{ format: "zarr-v2" | "zarr-v3", arrays: ZarrArrayEntry[], globalAttributes: Record<string, import("./types.js").AttributeValue> }>}
 */
export async function zarrVariables(store) {
  const where = store.location;
  // The root documents read here are handed to zarrita again rather than fetched twice.
  /** @type {Map<string, Uint8Array | undefined>} */
  const read = new Map();
  const remembering = {
    ...store,
    get: async (/** @type {string} */ key, /** @type {any} */ context) =>
      read.has(key) ? read.get(key) : store.get(key, context),
  };
  const rootV3 = await readJson(store, "/zarr.json", read);
  const consolidatedV2 = rootV3 ? undefined : await readJson(store, "/.zmetadata", read);
  const groupV2 = rootV3 || consolidatedV2 ? undefined : await readJson(store, "/.zgroup", read);
  if (!rootV3 && !consolidatedV2 && !groupV2) {
    const lone = (await readJson(store, "/.zarray")) !== undefined;
    throw new DataError(
      where,
      lone
        ? "is a single Zarr array; typhoon-tiles reads a group of arrays with their coordinates, as xarray writes"
        : `has no Zarr metadata (no zarr.json, .zmetadata or .zgroup ${store.remote ? "at this URL" : "in this folder"})`,
    );
  }
  if (rootV3 && rootV3.node_type !== "group") {
    throw new DataError(
      where,
      `zarr.json describes ${rootV3.node_type === "array" ? "a single array" : "no group"}; typhoon-tiles reads a group of arrays with their coordinates, as xarray writes`,
    );
  }
  const version = rootV3 ? "v3" : "v2";
  const names = rootV3
    ? await namesV3(store, rootV3)
    : consolidatedV2
      ? namesFromConsolidatedV2(where, consolidatedV2)
      : await listedNames(store, "v2");
  const readable =
    rootV3?.consolidated_metadata || consolidatedV2
      ? await zarr.withMaybeConsolidatedMetadata(/** @type {any} */ (remembering), { format: version })
      : store;
  const root = zarr.root(/** @type {any} */ (readable));
  /** @type {ZarrArrayEntry[]} */
  const arrays = [];
  for (const name of names.sort()) {
    let array;
    try {
      const location = root.resolve(name);
      array =
        version === "v3"
          ? await zarr.open.v3(location, { kind: "array" })
          : await zarr.open.v2(location, { kind: "array" });
    } catch (error) {
      if (error instanceof DataError) throw error;
      throw new DataError(
        where,
        `array "${name}" has unreadable metadata (${error instanceof Error ? error.message : error})`,
      );
    }
    const raw = rootV3?.consolidated_metadata
      ? rootV3.consolidated_metadata.metadata[name]
      : consolidatedV2
        ? consolidatedV2.metadata[`${name}/.zarray`]
        : await readJson(store, `/${name}/${version === "v3" ? "zarr.json" : ".zarray"}`);
    const variable = variableOf(where, name, array, version);
    arrays.push({ variable, array, streamedKey: streamedChunkKey(raw, version, variable.type) });
  }
  const groupAttributes = rootV3
    ? rootV3.attributes
    : consolidatedV2
      ? consolidatedV2.metadata?.[".zattrs"]
      : await readJson(store, "/.zattrs");
  return {
    format: version === "v3" ? "zarr-v3" : "zarr-v2",
    arrays,
    globalAttributes: cleanAttributes(groupAttributes ?? {}),
  };
}

/**
 * A metadata document, or undefined where the store has none under that key.
 * @param {import("./zarr-store.js").ZarrStore} store
 * @param {string} key
 * @param {Map<string, Uint8Array | undefined>} [read] where to keep the bytes for another reader
 */
async function readJson(store, key, read) {
  const bytes = await store.get(key);
  read?.set(key, bytes);
  if (bytes === undefined) return undefined;
  try {
    const value = JSON.parse(new TextDecoder().decode(bytes));
    if (value === null || typeof value !== "object" || Array.isArray(value)) throw new Error("not a JSON object");
    return value;
  } catch (error) {
    throw new DataError(
      store.location,
      `"${key.slice(1)}" is not valid Zarr metadata (${error instanceof Error ? error.message : error})`,
    );
  }
}

/**
 * The root-level arrays of a v3 group: from its consolidated metadata, else by listing.
 * @param {import("./zarr-store.js").ZarrStore} store
 * @param {any} root
 */
async function namesV3(store, root) {
  const consolidated = root.consolidated_metadata?.metadata;
  if (consolidated && typeof consolidated === "object") {
    return Object.keys(consolidated).filter((name) => !name.includes("/") && consolidated[name]?.node_type === "array");
  }
  return listedNames(store, "v3");
}

/**
 * @param {string} where
 * @param {any} document
 */
function namesFromConsolidatedV2(where, document) {
  const metadata = document.metadata;
  if (!metadata || typeof metadata !== "object") throw new DataError(where, '".zmetadata" has no "metadata" object');
  return Object.keys(metadata)
    .filter((key) => /^[^/]+\/\.zarray$/.test(key))
    .map((key) => key.slice(0, -"/.zarray".length));
}

/**
 * The arrays directly under the root, found by listing the store (a local folder).
 * @param {import("./zarr-store.js").ZarrStore} store
 * @param {"v2" | "v3"} version
 */
async function listedNames(store, version) {
  const entries = await store.list("/");
  if (entries === null) {
    throw new DataError(
      store.location,
      "has no consolidated metadata, and a store over HTTP cannot be listed; consolidate it once " +
        "(xarray: ds.to_zarr(store, consolidated=True); zarr-python: zarr.consolidate_metadata(store))",
    );
  }
  const names = [];
  for (const entry of entries) {
    if (entry.startsWith(".")) continue;
    const document = await readJson(store, `/${entry}/${version === "v3" ? "zarr.json" : ".zarray"}`);
    if (document && (version === "v2" || document.node_type === "array")) names.push(entry);
  }
  return names;
}

/**
 * @param {string} where
 * @param {string} name
 * @param {zarr.Array<any, any>} array
 * @param {"v2" | "v3"} version
 * @returns {import("./types.js").Variable}
 */
function variableOf(where, name, array, version) {
  const dimensions = array.dimensionNames ?? array.shape.map((_, axis) => `${name}_dim_${axis}`);
  if (dimensions.length !== array.shape.length || dimensions.some((dimension) => typeof dimension !== "string")) {
    throw new DataError(
      where,
      `array "${name}" names ${dimensions.length} dimensions for its ${array.shape.length} axes`,
    );
  }
  const type = TYPE_BY_DTYPE[String(array.dtype)] ?? "string";
  const attributes = cleanAttributes(array.attrs ?? {});
  const fill = attributes._FillValue;
  if (typeof fill === "string" && type !== "string") {
    const decoded = decodeBase64Fill(fill, type);
    if (decoded === undefined) delete attributes._FillValue;
    else attributes._FillValue = decoded;
  }
  // xarray moves a v2 variable's _FillValue into the array's fill_value.
  if (version === "v2" && attributes._FillValue === undefined && type !== "string" && array.fillValue !== null) {
    const value = Number(array.fillValue);
    if (!Number.isNaN(value) || type === "float" || type === "double") attributes._FillValue = value;
  }
  return { name, dimensions, shape: array.shape.slice(), type, attributes };
}

/**
 * The chunk key function of an array whose chunks are plain Blosc frames, else undefined.
 * @param {any} raw the array's metadata document
 * @param {"v2" | "v3"} version
 * @param {import("./types.js").NetCDFType} type
 * @returns {((coords: number[]) => string) | undefined}
 */
function streamedChunkKey(raw, version, type) {
  if (!raw || typeof raw !== "object" || type === "string") return undefined;
  if (version === "v2") {
    const plain =
      raw.compressor?.id === "blosc" &&
      (raw.filters === null || raw.filters === undefined || raw.filters.length === 0) &&
      raw.order === "C" &&
      typeof raw.dtype === "string" &&
      /^[<|]/.test(raw.dtype);
    const separator = raw.dimension_separator ?? ".";
    return plain ? (coords) => (coords.length === 0 ? "0" : coords.join(separator)) : undefined;
  }
  const codecs = Array.isArray(raw.codecs) ? raw.codecs : [];
  const plain =
    codecs.length === 2 &&
    codecs[0]?.name === "bytes" &&
    (codecs[0].configuration?.endian ?? "little") === "little" &&
    codecs[1]?.name === "blosc" &&
    raw.chunk_grid?.name === "regular";
  const encoding = raw.chunk_key_encoding ?? { name: "default" };
  const separator = encoding.configuration?.separator ?? (encoding.name === "v2" ? "." : "/");
  if (!plain) return undefined;
  if (encoding.name === "default") return (coords) => ["c", ...coords].join(separator);
  if (encoding.name === "v2") return (coords) => (coords.length === 0 ? "0" : coords.join(separator));
  return undefined;
}

/**
 * A fill value that xarray wrote as base64 of its little-endian bytes (8 for a float64 or int64).
 * @param {string} text
 * @param {import("./types.js").NetCDFType} type
 */
function decodeBase64Fill(text, type) {
  if (text === "NaN") return Number.NaN;
  const bytes = Buffer.from(text, "base64");
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const isFloat = type === "float" || type === "double";
  if (bytes.length === 8) return isFloat ? view.getFloat64(0, true) : Number(view.getBigInt64(0, true));
  if (bytes.length === 4) return isFloat ? view.getFloat32(0, true) : view.getInt32(0, true);
  if (bytes.length === 2 && !isFloat) return view.getInt16(0, true);
  if (bytes.length === 1 && !isFloat) return view.getInt8(0);
  return undefined;
}

/**
 * Attributes in the shapes a NetCDF reader gives (text, a number, numbers); xarray's dimension list is
 * structure, not an attribute.
 * @param {Record<string, unknown>} attributes
 * @returns {Record<string, import("./types.js").AttributeValue>}
 */
function cleanAttributes(attributes) {
  /** @type {Record<string, import("./types.js").AttributeValue>} */
  const clean = {};
  for (const [key, value] of Object.entries(attributes)) {
    if (key === "_ARRAY_DIMENSIONS") continue;
    if (typeof value === "string" || typeof value === "number") clean[key] = value;
    else if (typeof value === "boolean") clean[key] = value ? 1 : 0;
    else if (Array.isArray(value) && value.every((item) => typeof item === "number")) clean[key] = value;
    else if (Array.isArray(value) && value.every((item) => typeof item === "string")) clean[key] = value.join(" ");
    else if (value !== null && value !== undefined) clean[key] = JSON.stringify(value);
  }
  return clean;
}
