// @ts-check
// The Node side of the package: what scripts import from cesium-typhoon's data-tools.

export { readManifest, readTile } from "./tiles/reader.js";
export { writeTileSet } from "./tiles/writer.js";
export { pyramidLevels } from "./tiles/pyramid.js";
