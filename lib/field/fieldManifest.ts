/**
 * Fetching a tile set's manifest for `TyphoonField.fromUrl`, and the mapping of the data layer's errors onto
 * Cesium's (bad data → RuntimeError, bad arguments → DeveloperError).
 */
import { DeveloperError, RuntimeError } from "cesium";
import { DataUsageError, TileDataError } from "../data/errors";
import type { FetchLike } from "../data/loader";
import { parseManifest } from "../data/manifest";
import type { Manifest } from "../data/manifestTypes";
import { resolveAbsoluteUrl } from "../data/tileUrl";

/**
 * Fetches and validates the manifest at `url` (absolute or relative to the page).
 * @throws RuntimeError naming the URL when it cannot be fetched or breaks the tile-format contract.
 */
export async function fetchManifest(
  url: string,
  fetch: FetchLike,
  allowCrossOriginTiles: boolean,
): Promise<{ manifest: Manifest; manifestUrl: string }> {
  try {
    const manifestUrl = resolveAbsoluteUrl(url, "TyphoonField.fromUrl: url").href;
    let response;
    try {
      response = await fetch(manifestUrl, { signal: new AbortController().signal });
    } catch (error) {
      throw new TileDataError(
        `${manifestUrl}: the manifest could not be fetched (${(error as Error).message}).`,
        manifestUrl,
      );
    }
    if (!response.ok)
      throw new TileDataError(`${manifestUrl}: HTTP ${response.status} ${response.statusText}.`, manifestUrl);
    const text = new TextDecoder().decode(await response.arrayBuffer());
    return { manifest: parseManifest(text, manifestUrl, { allowCrossOriginTiles }), manifestUrl };
  } catch (error) {
    throw toCesiumError(error);
  }
}

/** Data-layer errors become Cesium's: bad data → RuntimeError, bad arguments → DeveloperError. */
export function toCesiumError(error: unknown): unknown {
  if (error instanceof TileDataError) return new RuntimeError(error.message);
  if (error instanceof DataUsageError) return new DeveloperError(error.message);
  return error;
}
