/**
 * Errors raised by the pure data layer. `lib/data/` must not import Cesium, so
 * these carry what the field needs to rethrow them as Cesium's `RuntimeError`
 * (bad data) or `DeveloperError` (bad arguments) with the same message.
 */

/**
 * Bad or unreadable data: a manifest that breaks the tile-format contract, a
 * tile that is missing, corrupted or the wrong size. The message names the URL
 * and, where it applies, the key or tile.
 */
export class TileDataError extends Error {
  /** The manifest or tile URL the problem was found in. */
  readonly url: string;

  constructor(message: string, url: string) {
    super(message);
    this.name = "TileDataError";
    this.url = url;
  }
}

/** A caller bug in the data layer: the message names the parameter, what was expected and what came. */
export class DataUsageError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "DataUsageError";
  }
}

/** Short, bounded description of an unexpected value for error messages. */
export function describeValue(value: unknown): string {
  if (value === null) return "null";
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  if (typeof value === "string") return JSON.stringify(value.length > 60 ? `${value.slice(0, 57)}...` : value);
  if (typeof value === "object") return "an object";
  return `${typeof value} ${String(value)}`;
}
