// Bounding volumes per scene mode: the map's box holds every drawn point of a box, on either side of the
// antimeridian, on both projections; the union of boxes holds both; a morph's sphere holds the globe's and the map's.
import {
  BoundingSphere,
  Cartesian3,
  Cartographic,
  GeographicProjection,
  OrientedBoundingBox,
  SceneMode,
  WebMercatorProjection,
} from "cesium";
import {
  boundingVolumeInSceneMode,
  mapBoxOf,
  mapProjectionUniform,
  unionOfAxisAlignedBoxes,
} from "../../../../lib/geometry/sceneModeBounds";

/** Where the particle shader puts (lon, lat, height) on the map: longitude wrapped into [-180, 180). */
function drawnOnMap(projection: GeographicProjection | WebMercatorProjection, lon: number, lat: number, h: number) {
  const wrapped = lon - 360 * Math.floor((lon + 180) / 360);
  const p = projection.project(Cartographic.fromDegrees(wrapped, lat, 0));
  return new Cartesian3(h, p.x, p.y);
}

/** Whether the axis-aligned `box` holds `point`, with a metre of slack. */
function holds(box: OrientedBoundingBox, point: Cartesian3): boolean {
  const half = [box.halfAxes[0], box.halfAxes[4], box.halfAxes[8]];
  const offset = Cartesian3.subtract(point, box.center, new Cartesian3());
  return [offset.x, offset.y, offset.z].every((d, axis) => Math.abs(d) <= Math.abs(half[axis]) + 1);
}

describe.each([
  ["Geographic", new GeographicProjection()],
  ["Web Mercator", new WebMercatorProjection()],
])("on a %s map", (_name, projection) => {
  test.each([
    ["a box east of the antimeridian", { west: 105, east: 130 }],
    ["a box across it, stored as 170 … 190", { west: 170, east: 190 }],
    ["a wider box across it, 165 … 195", { west: 165, east: 195 }],
    ["a global box", { west: 0, east: 360 }],
  ])("%s: the box holds every point drawn of it", (_label, lons) => {
    const box = { ...lons, south: 10, north: 30, minimumHeightM: 3000, maximumHeightM: 450000 };
    const result = mapBoxOf(box, projection, new OrientedBoundingBox());
    for (let lon = box.west; lon <= box.east; lon += 2.5) {
      for (const lat of [10, 20, 30]) {
        for (const h of [3000, 450000]) expect(holds(result, drawnOnMap(projection, lon, lat, h))).toBe(true);
      }
    }
    // Thin in height: 2D's frustums split its depth every 1,750 km.
    expect(2 * result.halfAxes[0]).toBeCloseTo(447000, -2);
  });
});

test("the Web Mercator box stops at the map's edge, the projection's latitude limit", () => {
  const box = { west: 0, east: 20, south: 60, north: 90, minimumHeightM: 0, maximumHeightM: 1 };
  const result = mapBoxOf(box, new WebMercatorProjection(), new OrientedBoundingBox());
  const top = new WebMercatorProjection().project(Cartographic.fromRadians(0, WebMercatorProjection.MaximumLatitude));
  expect(result.center.z + result.halfAxes[8]).toBeCloseTo(top.y, 0);
  expect(Number.isFinite(result.center.z)).toBe(true);
});

test("the union of two boxes holds both, and a box united with itself is unchanged", () => {
  const projection = new GeographicProjection();
  const a = mapBoxOf(
    { west: 105, east: 110, south: 10, north: 12, minimumHeightM: 0, maximumHeightM: 10 },
    projection,
    new OrientedBoundingBox(),
  );
  const b = mapBoxOf(
    { west: 120, east: 130, south: 20, north: 30, minimumHeightM: 5, maximumHeightM: 50 },
    projection,
    new OrientedBoundingBox(),
  );
  const union = unionOfAxisAlignedBoxes(a, b, new OrientedBoundingBox());
  for (const [lon, lat, h] of [
    [105, 10, 0],
    [110, 12, 10],
    [120, 20, 5],
    [130, 30, 50],
  ]) {
    expect(holds(union, drawnOnMap(projection, lon, lat, h))).toBe(true);
  }
  // A point beyond both is not held (the check can fail).
  expect(holds(union, drawnOnMap(projection, 140, 20, 0))).toBe(false);
  const same = unionOfAxisAlignedBoxes(a, OrientedBoundingBox.clone(a), new OrientedBoundingBox());
  expect(Cartesian3.equalsEpsilon(same.center, a.center, 0, 1e-6)).toBe(true);
  expect(same.halfAxes.equalsEpsilon(a.halfAxes, 1e-6)).toBe(true);
});

test("the mode picks the globe's sphere in 3D, the map's box in 2D and Columbus view, both during a morph", () => {
  const globe = new BoundingSphere(Cartesian3.fromDegrees(120, 20), 1e6);
  const map = mapBoxOf(
    { west: 110, east: 130, south: 10, north: 30, minimumHeightM: 0, maximumHeightM: 1 },
    new GeographicProjection(),
    new OrientedBoundingBox(),
  );
  const morph = new BoundingSphere();
  expect(boundingVolumeInSceneMode(globe, map, SceneMode.SCENE3D, morph)).toBe(globe);
  expect(boundingVolumeInSceneMode(globe, map, SceneMode.SCENE2D, morph)).toBe(map);
  expect(boundingVolumeInSceneMode(globe, map, SceneMode.COLUMBUS_VIEW, morph)).toBe(map);
  const both = boundingVolumeInSceneMode(globe, map, SceneMode.MORPHING, morph) as BoundingSphere;
  expect(both).toBe(morph);
  // It holds the globe's sphere and every corner of the map's box.
  expect(Cartesian3.distance(both.center, globe.center) + globe.radius).toBeLessThanOrEqual(both.radius + 1e-3);
  for (const corner of OrientedBoundingBox.computeCorners(map)) {
    expect(Cartesian3.distance(both.center, corner)).toBeLessThanOrEqual(both.radius + 1e-3);
  }
});

test("the shaders' projection uniform: the Web Mercator flag and the semi-major axis", () => {
  expect(mapProjectionUniform(new WebMercatorProjection(), { x: 0, y: 0 })).toEqual({ x: 1, y: 6378137 });
  expect(mapProjectionUniform(new GeographicProjection(), { x: 1, y: 0 })).toEqual({ x: 0, y: 6378137 });
});
