// The CPU twin on the 2D / Columbus view map: a column straight down the map box composites exactly as the same
// column down the globe's shell, and a ray east across the map box gathers the opacity of the ground's length of the
// box at its latitude (opacity is per metre on the ground, not per map metre); the inverse projection gives back the
// longitude and latitude projected; rays beside the box, and past the map's edge, are handled.
import { Cartographic, GeographicProjection, WebMercatorProjection } from "cesium";
import { fromHalfBits } from "../../../../lib/data/halfFloat";
import { GLOBE_GEOMETRY, marchRay, volumeSource, type MarchSettings } from "../../../../lib/volume/cpuRayCaster";
import { mapRayGeometry } from "../../../../lib/volume/mapGeometry";
import { cartesianFromGeodetic, type Geodetic, type Ray } from "../../../../lib/volume/shellGeometry";
import { buildTransferFunction } from "../../../../lib/volume/transferFunction";
import { createLayout, updateLayout } from "../../../../lib/volume/volumeLayout";
import { TRANSFER_FUNCTION_SIZE } from "../../../../lib/volume/volumeTypes";

const D = Math.PI / 180;
const heights = [0, 1000, 2000, 3000];
const size: [number, number, number] = [10, 10, 4];

function layoutOver(west: number, east: number) {
  const layout = createLayout();
  updateLayout(
    layout,
    { west, south: 10, east, north: 20, minimumHeightM: 0, maximumHeightM: 3000 },
    size,
    heights,
    {},
    100,
    1,
    0,
  );
  return layout;
}

const values = new Float32Array(size[0] * size[1] * size[2]).map((_v, i) => 10 + (i % 7));
const source = volumeSource({ values0: values, values1: values, weight: 0, size });
const settings: MarchSettings = {
  interpolation: "trilinear-manual",
  hybridSpacing: 3,
  stepVoxels: 0.5,
  maximumSamples: 512,
  earlyTerminationAlpha: 1,
  valueRange: [0, 100],
  table: buildTransferFunction(
    [{ position: 0, color: [1, 1, 1] }],
    [
      { position: 0, opacity: 0.05 },
      { position: 1, opacity: 0.6 },
    ],
    new Uint16Array(TRANSFER_FUNCTION_SIZE * 4),
  ),
  opacityLengthM: 100_000,
  sampleOffset: 0.5,
};

/** A ray straight down on the map at (lon, lat), from 1,000 km up. */
function downOnMap(projection: GeographicProjection | WebMercatorProjection, lon: number, lat: number): Ray {
  const p = projection.project(Cartographic.fromDegrees(lon, lat));
  return { origin: [1_000_000, p.x, p.y], direction: [-1, 0, 0] };
}

/** The same column straight down the globe. */
function downOnGlobe(lon: number, lat: number): Ray {
  const origin = cartesianFromGeodetic(lon * D, lat * D, 1_000_000, [0, 0, 0]);
  const to = cartesianFromGeodetic(lon * D, lat * D, 0, [0, 0, 0]);
  const d = to.map((v, i) => v - origin[i]);
  const length = Math.hypot(...d);
  return { origin, direction: [d[0] / length, d[1] / length, d[2] / length] };
}

describe.each([
  ["Geographic", new GeographicProjection()],
  ["Web Mercator", new WebMercatorProjection()],
])("on a %s map", (_name, projection) => {
  const layout = layoutOver(110, 120);
  const geometry = mapRayGeometry(projection, layout);

  test("a column down the map composites as the same column down the globe", () => {
    for (const [lon, lat] of [
      [115, 15],
      [111.3, 18.2],
      [119, 11],
    ]) {
      const onMap = new Float64Array(4);
      const onGlobe = new Float64Array(4);
      const mapSamples = marchRay(
        downOnMap(projection, lon, lat),
        layout,
        source,
        settings,
        onMap,
        undefined,
        geometry,
      );
      const globeSamples = marchRay(
        downOnGlobe(lon, lat),
        layout,
        source,
        settings,
        onGlobe,
        undefined,
        GLOBE_GEOMETRY,
      );
      expect(mapSamples).toBe(globeSamples);
      for (let c = 0; c < 4; c++) expect(onMap[c]).toBeCloseTo(onGlobe[c], 6);
      expect(onMap[3]).toBeGreaterThan(0.1);
    }
  });

  test("a ray east across the box gathers the opacity of the box's length on the ground, not on the map", () => {
    const uniform = volumeSource({
      values0: new Float32Array(values.length).fill(50),
      values1: values,
      weight: 0,
      size,
    });
    const flat = {
      ...settings,
      table: buildTransferFunction(
        [{ position: 0, color: [1, 1, 1] }],
        [{ position: 0, opacity: 0.05 }],
        new Uint16Array(TRANSFER_FUNCTION_SIZE * 4),
      ),
    };
    const a = projection.ellipsoid.maximumRadius;
    for (const lat of [11, 15, 19]) {
      const p = projection.project(Cartographic.fromDegrees(100, lat));
      // 150 km up (1.5 km of data height at 100×), eastward on the map: along a parallel.
      const ray: Ray = { origin: [150_000, p.x, p.y], direction: [0, 1, 0] };
      const result = new Float64Array(4);
      marchRay(ray, layout, uniform, flat, result, undefined, geometry);
      const groundM = a * Math.cos(lat * D) * 10 * D;
      const stored = fromHalfBits(flat.table[3]);
      expect(result[3]).toBeCloseTo(1 - (1 - stored) ** (groundM / flat.opacityLengthM), 6);
      expect(result[3]).toBeGreaterThan(0.3);
    }
  });

  test("the inverse projection gives back the longitude and latitude projected", () => {
    const out: Geodetic = { longitude: 0, latitude: 0, heightM: 0 };
    for (const [lon, lat] of [
      [115, 15],
      [-170, -60],
      [179.9, 80],
    ]) {
      const p = projection.project(Cartographic.fromDegrees(lon, lat));
      geometry.geodetic(1234, p.x, p.y, out);
      expect(out.longitude / D).toBeCloseTo(lon, 9);
      expect(out.latitude / D).toBeCloseTo(lat, 9);
      expect(out.heightM).toBe(1234);
    }
  });

  test("a ray beside the box misses it, and the ground stops a ray at the lowest drawn height", () => {
    const result = new Float64Array(4);
    expect(marchRay(downOnMap(projection, 125, 15), layout, source, settings, result, undefined, geometry)).toBe(0);
    const ray = downOnMap(projection, 115, 15);
    expect(geometry.groundDistance(ray)).toBeCloseTo(1_000_000 - layout.heightOffsetM, 6);
    expect(geometry.groundDistance({ origin: ray.origin, direction: [1, 0, 0] })).toBe(Infinity);
  });
});

test("a box across the antimeridian (175° E – 175° W) is drawn on both edges of the map: its copy past the edge", () => {
  const projection = new WebMercatorProjection();
  const layout = layoutOver(175, 185);
  const geometry = mapRayGeometry(projection, layout);
  const interval: [number, number] = [0, 0];
  // 178° E (on the map's east edge) and 178° W (its west edge) are both in the box; 170° W is not.
  expect(geometry.interval(downOnMap(projection, 178, 15), layout.box, interval)).toBe(true);
  expect(geometry.interval(downOnMap(projection, -178, 15), layout.box, interval)).toBe(true);
  expect(geometry.interval(downOnMap(projection, -170, 15), layout.box, interval)).toBe(false);
  const east = new Float64Array(4);
  const eastGlobe = new Float64Array(4);
  marchRay(downOnMap(projection, -178, 15), layout, source, settings, east, undefined, geometry);
  marchRay(downOnGlobe(-178, 15), layout, source, settings, eastGlobe);
  for (let c = 0; c < 4; c++) expect(east[c]).toBeCloseTo(eastGlobe[c], 6);
});
