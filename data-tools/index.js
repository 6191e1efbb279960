// @ts-check
// The Node side of the package, `import { readTile } from "cesium-typhoon/data-tools"`: reading and writing tile
// sets by script (docs/tiles.md). Its declarations are generated from these modules' JSDoc by `npm run build`
// (dist/types/data-tools/, the `types` of this entry in package.json).

/**
 * @typedef {import("./tiles/manifest.js").Manifest} Manifest
 * @typedef {import("./tiles/manifest.js").Grid} Grid
 * @typedef {import("./tiles/reader.js").TileAddress} TileAddress
 * @typedef {import("./tiles/reader.js").TileValues} TileValues
 * @typedef {import("./tiles/writer.js").WriteTileSetOptions} WriteTileSetOptions
 * @typedef {import("./tiles/writer.js").WriteTileSetResult} WriteTileSetResult
 * @typedef {import("./tiles/pyramid.js").Level} Level
 */

export { readManifest, readTile } from "./tiles/reader.js";
export { writeTileSet } from "./tiles/writer.js";
export { pyramidLevels } from "./tiles/pyramid.js";
export { DataError, UsageError } from "./errors.js";
