// Scene setup of the terrain-occlusion render tests (scene.json "setup"): swaps the offline Viewer's ellipsoid for a
// CustomHeightmapTerrainProvider (no network) that is flat everywhere except for an optional ridge, a wall with a flat
// top, then hands over to the volume's or the particles' own setup module. options:
// { target: "volume" | "particles", ridge?: { west, south, east, north, heightM }, depthTestAgainstTerrain?, ...the
// target setup's options }.
/* global Cesium */

/** Heights of one 32×32 tile: `heightM` inside the ridge's rectangle (degrees), 0 elsewhere. */
export function ridgeTerrain(ridge) {
  const tilingScheme = new Cesium.GeographicTilingScheme();
  const size = 32;
  return new Cesium.CustomHeightmapTerrainProvider({
    width: size,
    height: size,
    tilingScheme,
    callback(x, y, level) {
      const rectangle = tilingScheme.tileXYToRectangle(x, y, level);
      const heights = new Float32Array(size * size);
      if (ridge === undefined) return heights;
      for (let row = 0; row < size; row++) {
        // Row 0 is the tile's north edge.
        const latitude = Cesium.Math.toDegrees(rectangle.north - (row / (size - 1)) * rectangle.height);
        for (let column = 0; column < size; column++) {
          const longitude = Cesium.Math.toDegrees(rectangle.west + (column / (size - 1)) * rectangle.width);
          const inside =
            longitude >= ridge.west && longitude <= ridge.east && latitude >= ridge.south && latitude <= ridge.north;
          heights[row * size + column] = inside ? ridge.heightM : 0;
        }
      }
      return heights;
    },
  });
}

/** @param {any} viewer @param {any} CesiumTyphoon @param {Record<string, any>} options */
export async function setup(viewer, CesiumTyphoon, options) {
  viewer.scene.globe.terrainProvider = ridgeTerrain(options.ridge);
  if (options.depthTestAgainstTerrain !== undefined) {
    viewer.scene.globe.depthTestAgainstTerrain = options.depthTestAgainstTerrain;
  }
  const target =
    options.target === "volume"
      ? await import("/test/render/volume/setup.js")
      : await import("/test/render/particles/setup.js");
  return target.setup(viewer, CesiumTyphoon, options);
}
