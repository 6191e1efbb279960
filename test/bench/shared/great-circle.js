// @ts-check
// Great-circle distance on a sphere of 6,371 km, for the benchmarks' trajectory and track errors.

/** Distance in km between two [longitude°, latitude°] points (haversine). */
export function distanceKm(/** @type {number[]} */ a, /** @type {number[]} */ b) {
  const r = Math.PI / 180;
  const h =
    Math.sin(((b[1] - a[1]) * r) / 2) ** 2 +
    Math.cos(a[1] * r) * Math.cos(b[1] * r) * Math.sin(((b[0] - a[0]) * r) / 2) ** 2;
  return 2 * 6371 * Math.asin(Math.sqrt(h));
}
