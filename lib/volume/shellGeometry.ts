/**
 * The geometry of a lat/lon/height box on the ellipsoid (a shell segment), in
 * float64: where a ray enters and leaves it, and how a point converts to
 * geodetic coordinates. glsl/common/shell.chunk.glsl is the same algorithm in float32;
 * the CPU reference ray caster and pick() use this file.
 *
 * Heights here are drawn heights (after exaggeration), metres above the ellipsoid.
 * The box's height surfaces are the ellipsoids with radii (a + h, a + h, b + h);
 * its sides are meridian half-planes and cones of constant geodetic latitude.
 */
import { WGS84_RADII_M } from "../shaders/ellipsoid";

/** A box in radians and drawn metres. `east` may exceed π (across the antimeridian); east − west ≤ 2π. */
export interface ShellBox {
  west: number;
  south: number;
  east: number;
  north: number;
  minimumHeightM: number;
  maximumHeightM: number;
}

/** Geodetic coordinates: radians, metres. */
export interface Geodetic {
  longitude: number;
  latitude: number;
  heightM: number;
}

/**
 * A ray in world metres (ECEF in 3D; the map's height, easting, northing in 2D and Columbus view); `direction` need
 * not be unit length (t is in its units).
 */
export interface Ray {
  origin: [number, number, number];
  direction: [number, number, number];
}

const E2 = 1 - (WGS84_RADII_M.b * WGS84_RADII_M.b) / (WGS84_RADII_M.a * WGS84_RADII_M.a);
const EP2 = (WGS84_RADII_M.a * WGS84_RADII_M.a) / (WGS84_RADII_M.b * WGS84_RADII_M.b) - 1;
const TWO_PI = 2 * Math.PI;

/**
 * Longitude offset from `west`, wrapped into [−gap/2, span + gap/2) with gap = 2π − span: the one place that handles
 * the antimeridian. A point just west of the west edge gets a small negative offset, not nearly 2π, so rounding at
 * the edge cannot jump a whole turn.
 */
export function longitudeOffset(longitude: number, west: number, span: number): number {
  const halfGap = 0.5 * (TWO_PI - span);
  let d = (longitude - west + halfGap) % TWO_PI;
  if (d < 0) d += TWO_PI;
  return d - halfGap;
}

/**
 * ECEF → geodetic with Bowring's one-step formula (error under a millimetre below 1000 km), written into `result`.
 * The height uses p·cosφ + z·sinφ − a·√(1 − e²sin²φ), which stays accurate near the poles.
 */
export function geodeticFromCartesian(x: number, y: number, z: number, result: Geodetic): Geodetic {
  const { a, b } = WGS84_RADII_M;
  const p = Math.hypot(x, y);
  const theta = Math.atan2(z * a, p * b);
  const st = Math.sin(theta);
  const ct = Math.cos(theta);
  const latitude = Math.atan2(z + EP2 * b * st * st * st, p - E2 * a * ct * ct * ct);
  const sl = Math.sin(latitude);
  result.longitude = Math.atan2(y, x);
  result.latitude = latitude;
  result.heightM = p * Math.cos(latitude) + z * sl - a * Math.sqrt(1 - E2 * sl * sl);
  return result;
}

/** Geodetic → ECEF, written into `result`. */
export function cartesianFromGeodetic(
  longitude: number,
  latitude: number,
  heightM: number,
  result: [number, number, number],
): [number, number, number] {
  const { a } = WGS84_RADII_M;
  const sl = Math.sin(latitude);
  const n = a / Math.sqrt(1 - E2 * sl * sl);
  result[0] = (n + heightM) * Math.cos(latitude) * Math.cos(longitude);
  result[1] = (n + heightM) * Math.cos(latitude) * Math.sin(longitude);
  result[2] = (n * (1 - E2) + heightM) * sl;
  return result;
}

/** Pushes the real roots of a t² + b t + c = 0 onto `roots` (the stable form, no cancellation). */
function pushQuadraticRoots(a: number, b: number, c: number, roots: number[]): void {
  if (Math.abs(a) < 1e-30) {
    if (Math.abs(b) > 1e-30) roots.push(-c / b);
    return;
  }
  const disc = b * b - 4 * a * c;
  if (disc < 0) return;
  const q = -0.5 * (b + Math.sign(b || 1) * Math.sqrt(disc));
  roots.push(q / a);
  if (q !== 0) roots.push(c / q);
}

/** Roots along the ray of the ellipsoid with radii (a + h, a + h, b + h). */
export function ellipsoidRoots(ray: Ray, heightM: number, roots: number[]): void {
  const ra = WGS84_RADII_M.a + heightM;
  const rb = WGS84_RADII_M.b + heightM;
  const [ox, oy, oz] = ray.origin;
  const [dx, dy, dz] = ray.direction;
  const sx = ox / ra;
  const sy = oy / ra;
  const sz = oz / rb;
  const ex = dx / ra;
  const ey = dy / ra;
  const ez = dz / rb;
  pushQuadraticRoots(
    ex * ex + ey * ey + ez * ez,
    2 * (sx * ex + sy * ey + sz * ez),
    sx * sx + sy * sy + sz * sz - 1,
    roots,
  );
}

/** Root along the ray of the meridian plane at `longitude` (both half-planes; midpoint tests reject the far one). */
export function meridianRoot(ray: Ray, longitude: number, roots: number[]): void {
  const nx = -Math.sin(longitude);
  const ny = Math.cos(longitude);
  const denom = nx * ray.direction[0] + ny * ray.direction[1];
  if (Math.abs(denom) > 1e-30) roots.push(-(nx * ray.origin[0] + ny * ray.origin[1]) / denom);
}

/**
 * Roots along the ray of the cone of geodetic latitude φ: the normals at φ meet the axis at z = −e²N(φ)sinφ, so the
 * surface is (z + e²N sinφ)² cos²φ = (x² + y²) sin²φ (with its mirror nappe; midpoint tests reject it).
 */
export function latitudeConeRoots(ray: Ray, latitude: number, roots: number[]): void {
  const sl = Math.sin(latitude);
  const cl = Math.cos(latitude);
  const k = (E2 * WGS84_RADII_M.a * sl) / Math.sqrt(1 - E2 * sl * sl);
  const [ox, oy, oz] = ray.origin;
  const [dx, dy, dz] = ray.direction;
  const zo = oz + k;
  const c2 = cl * cl;
  const s2 = sl * sl;
  pushQuadraticRoots(
    dz * dz * c2 - (dx * dx + dy * dy) * s2,
    2 * (zo * dz * c2 - (ox * dx + oy * dy) * s2),
    zo * zo * c2 - (ox * ox + oy * oy) * s2,
    roots,
  );
}

const scratchGeodetic: Geodetic = { longitude: 0, latitude: 0, heightM: 0 };

/** True when the point at t on the ray lies in the box. */
export function pointInBox(ray: Ray, t: number, box: ShellBox): boolean {
  const g = geodeticFromCartesian(
    ray.origin[0] + t * ray.direction[0],
    ray.origin[1] + t * ray.direction[1],
    ray.origin[2] + t * ray.direction[2],
    scratchGeodetic,
  );
  const offset = longitudeOffset(g.longitude, box.west, box.east - box.west);
  return (
    offset >= 0 &&
    offset <= box.east - box.west &&
    g.latitude >= box.south &&
    g.latitude <= box.north &&
    g.heightM >= box.minimumHeightM &&
    g.heightM <= box.maximumHeightM
  );
}

const scratchRoots: number[] = [];

/**
 * The first stretch of the ray (t ≥ 0) inside the box, written into `result` as [tEnter, tExit]; false when the ray
 * misses it. Every boundary crossing is a breakpoint; the first segment between breakpoints whose midpoint is in the
 * box starts the stretch, and following segments that are inside too extend it (spurious roots split nothing).
 * Later stretches (a ray that leaves through the floor and comes back) are ignored: the globe stops such rays.
 */
export function shellInterval(ray: Ray, box: ShellBox, result: [number, number]): boolean {
  const roots = scratchRoots;
  roots.length = 0;
  ellipsoidRoots(ray, box.maximumHeightM, roots);
  ellipsoidRoots(ray, box.minimumHeightM, roots);
  if (box.east - box.west < TWO_PI - 1e-9) {
    meridianRoot(ray, box.west, roots);
    meridianRoot(ray, box.east, roots);
  }
  latitudeConeRoots(ray, box.south, roots);
  latitudeConeRoots(ray, box.north, roots);
  let count = 0;
  for (const t of roots) if (t > 0) roots[count++] = t;
  roots.length = count;
  roots.push(0);
  roots.sort((p, q) => p - q);
  // The last breakpoint is a root of the outer ellipsoid at the latest; past it the ray is outside.
  let enter = -1;
  for (let i = 0; i + 1 < roots.length; i++) {
    const t0 = roots[i];
    const t1 = roots[i + 1];
    if (t1 - t0 <= 0) continue;
    const inside = pointInBox(ray, 0.5 * (t0 + t1), box);
    if (inside && enter < 0) enter = t0;
    if (!inside && enter >= 0) {
      result[0] = enter;
      result[1] = t0;
      return true;
    }
    if (inside && i + 2 === roots.length) {
      result[0] = enter;
      result[1] = t1;
      return true;
    }
  }
  return false;
}
