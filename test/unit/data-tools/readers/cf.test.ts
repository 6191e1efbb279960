import { decodeToFloat32, decodeToFloat64, decodingOf } from "../../../../data-tools/readers/cf.js";

describe("decodingOf", () => {
  it("collects fill and missing codes, the valid range and the packing", () => {
    expect(
      decodingOf({
        _FillValue: -32767,
        missing_value: [-1, -2],
        valid_range: [-100, 100],
        scale_factor: 0.5,
        add_offset: 3,
      }),
    ).toEqual({
      missingRaw: [-32767, -1, -2],
      validMinRaw: -100,
      validMaxRaw: 100,
      scale: 0.5,
      offset: 3,
    });
    expect(decodingOf({ valid_min: 0, units: "m" })).toEqual({
      missingRaw: [],
      validMinRaw: 0,
      validMaxRaw: Infinity,
      scale: 1,
      offset: 0,
    });
  });
});

describe("decodeToFloat32", () => {
  it("compares fill values on the raw value, before unpacking", () => {
    // Raw 10 is the fill code; unpacked, raw 4 would be 10 and must survive.
    const decoding = decodingOf({ _FillValue: 10, scale_factor: 2, add_offset: 2 });
    expect(Array.from(decodeToFloat32(new Int16Array([10, 4, -3]), decoding))).toEqual([NaN, 10, -4]);
  });

  it("keeps NaN as NaN and applies the valid range to raw values", () => {
    const decoding = decodingOf({ _FillValue: NaN, valid_max: 50 });
    expect(Array.from(decodeToFloat32(new Float32Array([NaN, 50, 50.5, -1e30]), decoding))).toEqual([
      NaN,
      50,
      NaN,
      Math.fround(-1e30),
    ]);
  });

  it("decodes 64-bit integers, and keeps seconds since 1970 exact in float64", () => {
    const seconds = new BigInt64Array([1503360000n, 4102444800n]);
    expect(Array.from(decodeToFloat64(seconds, decodingOf({})))).toEqual([1503360000, 4102444800]);
    expect(Array.from(decodeToFloat32(new BigInt64Array([-5n]), decodingOf({ missing_value: -5 })))).toEqual([NaN]);
  });

  it("decodes every stored value of 8- and 16-bit integers as the formula does, to the float32 bit", () => {
    const attributes = {
      _FillValue: -32767,
      missing_value: 200,
      valid_range: [-32000, 32000],
      scale_factor: 0.0017,
      add_offset: 3.25,
    };
    const decoding = decodingOf(attributes);
    const formula = (value: number) =>
      value === -32767 || value === 200 || value < -32000 || value > 32000 ? NaN : Math.fround(value * 0.0017 + 3.25);
    const arrays = [
      Int16Array.from({ length: 65536 }, (_, i) => i - 32768),
      Uint16Array.from({ length: 65536 }, (_, i) => i),
      Int8Array.from({ length: 256 }, (_, i) => i - 128),
      Uint8Array.from({ length: 256 }, (_, i) => i),
    ];
    // Twice each: the second decoding reuses the first one's table, which must be the table of its own type.
    for (const raw of [...arrays, ...arrays]) {
      const decoded = decodeToFloat32(raw, decoding);
      expect(decoded).toBeInstanceOf(Float32Array);
      const wrong = Array.from(raw).findIndex((value, i) => !Object.is(decoded[i], formula(value)));
      expect(wrong).toBe(-1);
    }
  });
});
