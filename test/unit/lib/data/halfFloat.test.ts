import { fromHalfBits, HALF_FLOAT_MAX, encodeHalfFloats, toHalfBits } from "../../../../lib/data/halfFloat";

describe("half floats", () => {
  test("every finite and infinite half value round-trips bit for bit", () => {
    for (let bits = 0; bits < 0x10000; bits++) {
      const isNaN = (bits & 0x7c00) === 0x7c00 && (bits & 0x3ff) !== 0;
      if (isNaN) continue;
      if (toHalfBits(fromHalfBits(bits)) !== bits) throw new Error(`bits 0x${bits.toString(16)} did not round-trip`);
    }
    expect(toHalfBits(fromHalfBits(0x3c00))).toBe(0x3c00);
  });

  test("rounds to the nearest half (error ≤ half an ulp), ties to even", () => {
    // Reference bound: half an ulp of binary16 at the value's exponent, plus the float32
    // rounding the encoder goes through first (half a float32 ulp, ≤ 2^-24 relative).
    let seed = 12345;
    const random = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
    for (let i = 0; i < 20000; i++) {
      const value = (random() - 0.5) * 2 ** (random() * 40 - 24);
      const decoded = fromHalfBits(toHalfBits(value));
      const exponent = Math.max(-14, Math.floor(Math.log2(Math.abs(value))));
      const ulp = 2 ** (exponent - 10);
      if (Math.abs(value) <= HALF_FLOAT_MAX)
        expect(Math.abs(decoded - value)).toBeLessThanOrEqual(ulp / 2 + 2 ** -24 * Math.abs(value));
    }
    expect(toHalfBits(1 + 2 ** -11)).toBe(0x3c00); // tie between 1 and 1 + 2^-10: even mantissa (1)
    expect(toHalfBits(1 + 3 * 2 ** -11)).toBe(0x3c02); // tie between 1 + 2^-10 and 1 + 2^-9: even mantissa
  });

  test("keeps NaN, ±Infinity, signed zero and overflows to Infinity", () => {
    expect(fromHalfBits(toHalfBits(NaN))).toBeNaN();
    expect(toHalfBits(Infinity)).toBe(0x7c00);
    expect(toHalfBits(-Infinity)).toBe(0xfc00);
    expect(toHalfBits(-0)).toBe(0x8000);
    expect(toHalfBits(65520)).toBe(0x7c00); // rounds up past 65504
    expect(toHalfBits(65519)).toBe(0x7bff);
  });

  test("subnormals: the smallest, the largest, and underflow to zero", () => {
    expect(toHalfBits(2 ** -24)).toBe(0x0001);
    expect(fromHalfBits(0x03ff)).toBe(1023 * 2 ** -24);
    expect(toHalfBits(1023 * 2 ** -24)).toBe(0x03ff);
    expect(toHalfBits(2 ** -25)).toBe(0x0000); // tie with 0: even
    expect(toHalfBits(1.5 * 2 ** -25)).toBe(0x0001);
    expect(toHalfBits(-(2 ** -26))).toBe(0x8000);
  });

  test("encodes an array in place", () => {
    const target = new Uint16Array(3);
    expect(Array.from(encodeHalfFloats([1, -2, NaN], target).subarray(0, 2))).toEqual([0x3c00, 0xc000]);
    expect(fromHalfBits(target[2])).toBeNaN();
  });
});
