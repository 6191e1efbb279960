import { DataUsageError, TileDataError } from "./errors";

/** The placeholders a tile URL template must contain, each at least once. */
export const TILE_URL_PLACEHOLDERS: readonly string[] = ["variable", "time", "level", "x", "y"];

/** Which tile: a variable, a time index, a pyramid level and a column / row (y = 0 southmost). */
export interface TileAddress {
  readonly variable: string;
  readonly timeIndex: number;
  readonly level: number;
  readonly x: number;
  readonly y: number;
}

/**
 * Resolves `url` to an absolute URL: as given when it is absolute, else
 * against the page (`location.href`) in a browser.
 *
 * @param parameter - Named in the error when `url` cannot be resolved.
 */
export function resolveAbsoluteUrl(url: string, parameter: string): URL {
  if (typeof url !== "string" || url.length === 0) {
    throw new DataUsageError(`${parameter} must be a non-empty URL string, got ${JSON.stringify(url)}.`);
  }
  const page = (globalThis as { location?: { href?: string } }).location?.href;
  try {
    return page === undefined ? new URL(url) : new URL(url, page);
  } catch {
    throw new DataUsageError(
      `${parameter} must be an absolute URL (there is no page to resolve it against), got "${url}".`,
    );
  }
}

/** Fills the template for one tile; the variable name is percent-encoded so it cannot add path segments. */
export function fillTileTemplate(template: string, address: TileAddress): string {
  return template.replace(/\{(variable|time|level|x|y)\}/g, (_match, name: string) => {
    switch (name) {
      case "variable":
        return encodeURIComponent(address.variable);
      case "time":
        return String(address.timeIndex);
      case "level":
        return String(address.level);
      case "x":
        return String(address.x);
      default:
        return String(address.y);
    }
  });
}

/** The absolute URL of one tile. Performance: allocates a URL and strings; call once per tile load, not per frame. */
export function tileUrl(template: string, manifestUrl: string, address: TileAddress): string {
  return new URL(fillTileTemplate(template, address), manifestUrl).href;
}

/**
 * Refuses a template with a missing or unknown placeholder, and (unless
 * `allowCrossOrigin`) one that resolves outside the folder holding the
 * manifest for any variable: `../`, an absolute path elsewhere, another origin.
 * Numbers cannot add path segments, so checking time, level, x, y = 0 covers every tile.
 */
export function checkTileUrlTemplate(
  template: string,
  manifestUrl: string,
  variableNames: readonly string[],
  allowCrossOrigin: boolean,
): void {
  for (const found of template.matchAll(/\{([^}]*)\}/g)) {
    if (!TILE_URL_PLACEHOLDERS.includes(found[1])) {
      throw new TileDataError(
        `${manifestUrl}: tiles.url "${template}" has an unknown placeholder {${found[1]}} (expected ${TILE_URL_PLACEHOLDERS.map((p) => `{${p}}`).join(", ")}).`,
        manifestUrl,
      );
    }
  }
  for (const placeholder of TILE_URL_PLACEHOLDERS) {
    if (!template.includes(`{${placeholder}}`)) {
      throw new TileDataError(
        `${manifestUrl}: tiles.url "${template}" lacks the placeholder {${placeholder}}.`,
        manifestUrl,
      );
    }
  }
  if (allowCrossOrigin) return;
  const base = new URL(".", manifestUrl);
  for (const variable of variableNames) {
    const resolved = new URL(fillTileTemplate(template, { variable, timeIndex: 0, level: 0, x: 0, y: 0 }), manifestUrl);
    if (resolved.origin !== base.origin || !resolved.pathname.startsWith(base.pathname)) {
      throw new TileDataError(
        `${manifestUrl}: tiles.url "${template}" resolves to ${resolved.href} for variable "${variable}", outside the manifest's folder ${base.href}. ` +
          "Pass allowCrossOriginTiles: true if the app trusts this tile set.",
        manifestUrl,
      );
    }
  }
}
