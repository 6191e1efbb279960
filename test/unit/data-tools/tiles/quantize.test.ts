import {
  decodeCodes,
  encodeCodes,
  maxErrorOf,
  missingCodeFor,
  quantizationFor,
} from "../../../../data-tools/tiles/quantize.js";

/** A deterministic spread of values in [-42, 44] with a few missing cells. */
function sampleValues(): Float32Array {
  const values = new Float32Array(10_000);
  for (let i = 0; i < values.length; i++)
    values[i] = i % 97 === 0 ? NaN : -42 + (86 * (((Math.sin(i * 12.9898) * 43758.5453) % 1) + 1)) / 2;
  return values;
}

describe.each([8, 16] as const)("%i-bit quantization", (bits) => {
  const values = sampleValues();
  const q = quantizationFor(values, bits);

  test("offset is the valid minimum and scale spreads the range over 2^bits − 2 steps", () => {
    let min = Infinity;
    let max = -Infinity;
    let valid = 0;
    for (const value of values) {
      if (Number.isNaN(value)) continue;
      valid++;
      min = Math.min(min, value);
      max = Math.max(max, value);
    }
    expect(q).toEqual({ offset: min, scale: (max - min) / (2 ** bits - 2), min, max, validCount: valid });
  });

  test("every decoded value is within the measured maxError, which is at most scale/2 plus float rounding", () => {
    const decoded = decodeCodes(encodeCodes(values, q, bits), q, bits);
    const maxError = maxErrorOf(values, q, bits);
    let worst = 0;
    for (let i = 0; i < values.length; i++) {
      if (Number.isNaN(values[i])) continue;
      worst = Math.max(worst, Math.abs(decoded[i] - values[i]));
    }
    expect(worst).toBeLessThanOrEqual(maxError);
    expect(maxError).toBe(worst);
    expect(maxError).toBeLessThanOrEqual(q.scale / 2 + 44 * 2 ** -23);
    // Uniformly spread values reach close to the bound: the measurement is not trivially 0.
    expect(maxError).toBeGreaterThan(q.scale * 0.4);
  });

  test("NaN encodes to the missing code 2^bits − 1 and decodes back to NaN; codes stay below it", () => {
    const codes = encodeCodes(values, q, bits);
    expect(missingCodeFor(bits)).toBe(2 ** bits - 1);
    expect(codes).toBeInstanceOf(bits === 16 ? Uint16Array : Uint8Array);
    const decoded = decodeCodes(codes, q, bits);
    for (let i = 0; i < values.length; i++) {
      expect(codes[i] === 2 ** bits - 1).toBe(Number.isNaN(values[i]));
      expect(Number.isNaN(decoded[i])).toBe(Number.isNaN(values[i]));
    }
    expect(Math.max(...codes.filter((code) => code !== 2 ** bits - 1))).toBe(2 ** bits - 2);
    expect(Math.min(...codes)).toBe(0);
  });

  test("a constant field gets scale 1, code 0 and decodes exactly", () => {
    const constant = new Float32Array([7.5, 7.5, NaN, 7.5]);
    const flat = quantizationFor(constant, bits);
    expect(flat).toEqual({ offset: 7.5, scale: 1, min: 7.5, max: 7.5, validCount: 3 });
    expect(Array.from(encodeCodes(constant, flat, bits))).toEqual([0, 0, 2 ** bits - 1, 0]);
    expect(Array.from(decodeCodes(encodeCodes(constant, flat, bits), flat, bits))).toEqual([7.5, 7.5, NaN, 7.5]);
    expect(maxErrorOf(constant, flat, bits)).toBe(0);
  });
});

test("16 bits are about 257 times finer than 8 bits over the same range", () => {
  const values = sampleValues();
  const error8 = maxErrorOf(values, quantizationFor(values, 8), 8);
  const error16 = maxErrorOf(values, quantizationFor(values, 16), 16);
  expect(error8 / error16).toBeGreaterThan(200);
  expect(error8 / error16).toBeLessThan(300);
});

test("an all-missing field has no valid values and NaN bounds", () => {
  const q = quantizationFor(new Float32Array([NaN, NaN]), 16);
  expect(q.validCount).toBe(0);
  expect(q.min).toBeNaN();
  expect(q.max).toBeNaN();
});

test("values a hair outside the range (float rounding of coarse means) clamp to the valid codes", () => {
  const q = { offset: 0, scale: 1 };
  expect(Array.from(encodeCodes(new Float32Array([-0.4, -3, 253.9, 300]), q, 8))).toEqual([0, 0, 254, 254]);
});
