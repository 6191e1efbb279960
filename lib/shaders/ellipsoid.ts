/**
 * The ellipsoid every layer draws on, in one place for TypeScript and GLSL: the CPU geometry
 * (lib/volume/shellGeometry.ts) reads the radii from here, and every shader that converts geodetic coordinates
 * gets them as the `ELLIPSOID_*` defines of {@link ellipsoidDefines}, never as literals of its own.
 */

/** WGS84 semi-axes, metres (Cesium's default ellipsoid). */
export const WGS84_RADII_M = { a: 6378137.0, b: 6356752.314245179 } as const;

/**
 * The ellipsoid as `#define`s (Cesium's `ShaderSource` defines: "NAME value"): `ELLIPSOID_A`, `ELLIPSOID_B`
 * (semi-axes, metres), `ELLIPSOID_E2` and `ELLIPSOID_EP2` (first and second eccentricity squared).
 */
export function ellipsoidDefines(): string[] {
  const { a, b } = WGS84_RADII_M;
  return [
    `ELLIPSOID_A ${a.toFixed(6)}`,
    `ELLIPSOID_B ${b.toFixed(6)}`,
    `ELLIPSOID_E2 ${(1 - (b * b) / (a * a)).toPrecision(17)}`,
    `ELLIPSOID_EP2 ${((a * a) / (b * b) - 1).toPrecision(17)}`,
  ];
}
