import { isPressureTendency, isaDensityKgM3, omegaToW } from "../../../../data-tools/dataset/omega.js";

describe("omega to w", () => {
  test("500 hPa: w = −ω/(ρ g) with the ISA density, by hand", () => {
    // By hand: h(500 hPa) = 44330.77 (1 − (500/1013.25)^0.190263) = 5574.4 m,
    // T = 288.15 − 0.0065 × 5574.4 = 251.92 K, ρ = 50000 / (287.05287 × 251.92) = 0.69142 kg m-3.
    const rho = 50000 / (287.05287 * (288.15 - 0.0065 * 5574.4));
    expect(isaDensityKgM3(500)).toBeCloseTo(rho, 4);
    const w = omegaToW(Float32Array.from([1, -2]), [500]);
    expect(w[0]).toBeCloseTo(-1 / (rho * 9.80665), 5); // −0.14748 m s-1: sinking air
    expect(w[1]).toBeCloseTo(2 / (rho * 9.80665), 5);
  });

  test("100 hPa lies above the tropopause, where T = 216.65 K", () => {
    expect(isaDensityKgM3(100)).toBeCloseTo(10000 / (287.05287 * 216.65), 6);
  });

  test("each level of a slab gets its own factor", () => {
    const w = omegaToW(Float32Array.from([1, 1, 1, 1]), [1000, 200]);
    expect(w[0]).toBeCloseTo(w[1], 7);
    expect(w[2] / w[0]).toBeCloseTo(isaDensityKgM3(1000) / isaDensityKgM3(200), 5);
  });

  test.each([
    ["Pa s**-1", true],
    ["Pa s-1", true],
    ["Pa/s", true],
    ["m s-1", false],
  ])("units %s are a pressure tendency: %s", (units, expected) => {
    expect(isPressureTendency(units)).toBe(expected);
  });
});
