// Where respawned particles go: the part of the domain in view, in the domain's own longitudes.
import { Camera, Rectangle } from "cesium";
import { spawnRectangleInto } from "../../../../lib/particles/fieldWind";

const bounds = { west: 169.875, south: 9.875, east: 200.125, north: 20.125, minimumHeightM: 0, maximumHeightM: 0 };

function viewOf(west: number, south: number, east: number, north: number) {
  const camera = {
    computeViewRectangle: (_e: unknown, result: Rectangle) => Rectangle.fromDegrees(west, south, east, north, result),
  } as unknown as Camera;
  return { camera, context: { drawingBufferWidth: 100, drawingBufferHeight: 100 } };
}

test("a view across the antimeridian is moved into the domain's longitudes and clipped to it", () => {
  const out = { x: 0, y: 0, z: 0, w: 0 };
  spawnRectangleInto(viewOf(175, 12, -170, 30), bounds, out);
  expect(out.x).toBeCloseTo(175, 9);
  expect(out.z).toBeCloseTo(190, 9);
  expect(out.y).toBeCloseTo(12, 9);
  expect(out.w).toBeCloseTo(20.125, 9);
});

test("a view east of 180° written in negative longitudes still finds the domain", () => {
  const out = { x: 0, y: 0, z: 0, w: 0 };
  spawnRectangleInto(viewOf(-175, 0, -150, 15), bounds, out);
  expect([out.x, out.z]).toEqual([185, 200.125]);
});

test("a view that misses the domain, or no view, spawns over the whole domain", () => {
  const out = { x: 0, y: 0, z: 0, w: 0 };
  spawnRectangleInto(viewOf(0, 40, 20, 60), bounds, out);
  expect([out.x, out.y, out.z, out.w]).toEqual([bounds.west, bounds.south, bounds.east, bounds.north]);
  spawnRectangleInto({ context: { drawingBufferWidth: 1, drawingBufferHeight: 1 } }, bounds, out);
  expect([out.x, out.z]).toEqual([bounds.west, bounds.east]);
});
