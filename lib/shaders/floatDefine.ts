/**
 * Float constants from TypeScript as GLSL `#define`s. GLSL reads `6371000` as an int, so the literal always
 * carries a decimal point or an exponent; the digits are JavaScript's shortest round-trip form, which a GLSL
 * compiler rounds to the same float32 as any other spelling of the same number.
 */

/** "NAME literal" for Cesium's `ShaderSource` defines, e.g. `floatDefine("EARTH_RADIUS_M", 6371000)`. */
export function floatDefine(name: string, value: number): string {
  if (!Number.isFinite(value)) throw new RangeError(`floatDefine: ${name} must be finite; got ${value}.`);
  const text = String(value);
  return `${name} ${/[.e]/.test(text) ? text : `${text}.0`}`;
}
