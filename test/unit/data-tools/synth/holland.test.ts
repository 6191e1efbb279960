import {
  AIR_DENSITY_KG_PER_M3,
  coriolisPerS,
  hollandB,
  hollandPressureDepressionPa,
  hollandWindMps,
  willoughbyRadiusKm,
} from "../../../../data-tools/synth/holland.js";

const vortex = { radiusOfMaxWindKm: 30, b: 1.5, pressureDeficitPa: 5000, coriolisPerS: 5e-5 };

describe("Holland (1980) gradient wind", () => {
  test("matches a hand computation at r = 60 km", () => {
    // (Rm/r)^B = 0.5^1.5 = 0.353553; (B/ρ)·0.353553·5000·e^-0.353553 = 1.304348·1767.767·0.702189 = 1619.07
    // rf/2 = 60000·5e-5/2 = 1.5 → V = sqrt(1619.07 + 2.25) − 1.5 = 38.765
    expect(hollandWindMps(60, vortex)).toBeCloseTo(38.765, 2);
  });

  test("V(Rm) is within 3 % of Vm when B comes from Vm and Δp", () => {
    const maxWindMps = 60;
    const pressureDeficitPa = 6000;
    const b = hollandB(maxWindMps, pressureDeficitPa);
    const atRm = hollandWindMps(25, { radiusOfMaxWindKm: 25, b, pressureDeficitPa, coriolisPerS: coriolisPerS(20) });
    expect(Math.abs(atRm - maxWindMps) / maxWindMps).toBeLessThan(0.03);
  });

  test("the maximum lies at Rm (within 1 km on a 0.1 km scan)", () => {
    let bestRadiusKm = 0;
    let bestMps = 0;
    for (let radiusKm = 0.1; radiusKm < 200; radiusKm += 0.1) {
      const speedMps = hollandWindMps(radiusKm, vortex);
      if (speedMps > bestMps) [bestRadiusKm, bestMps] = [radiusKm, speedMps];
    }
    expect(Math.abs(bestRadiusKm - 30)).toBeLessThan(1);
  });

  test("vanishes at the centre and far away", () => {
    expect(hollandWindMps(0, vortex)).toBe(0);
    expect(hollandWindMps(0.5, vortex)).toBeLessThan(1e-6);
    expect(hollandWindMps(3000, vortex)).toBeLessThan(0.5);
  });

  test("the pressure depression is Δp at the centre and balances the wind (gradient-wind equation)", () => {
    expect(hollandPressureDepressionPa(0, vortex)).toBe(5000);
    const radiusKm = 45;
    const stepKm = 0.01;
    const slopePaPerM =
      (hollandPressureDepressionPa(radiusKm - stepKm, vortex) -
        hollandPressureDepressionPa(radiusKm + stepKm, vortex)) /
      (2 * stepKm * 1000);
    const speedMps = hollandWindMps(radiusKm, vortex);
    const balance = (speedMps * speedMps) / (radiusKm * 1000) + vortex.coriolisPerS * speedMps;
    expect(balance).toBeCloseTo(slopePaPerM / AIR_DENSITY_KG_PER_M3, 6);
  });
});

describe("vortex parameters", () => {
  test("Willoughby et al. (2006) Rm: 46.4·exp(−0.0155·50 + 0.0169·20) = 29.97 km, symmetric in latitude", () => {
    expect(willoughbyRadiusKm(50, 20)).toBeCloseTo(46.4 * Math.exp(-0.775 + 0.338), 10);
    expect(willoughbyRadiusKm(50, 20)).toBeCloseTo(29.973, 3);
    expect(willoughbyRadiusKm(50, -20)).toBe(willoughbyRadiusKm(50, 20));
  });

  test("B = ρ e Vm²/Δp, clamped to [1, 2.5]", () => {
    expect(hollandB(50, 6000)).toBeCloseTo((1.15 * Math.E * 2500) / 6000, 12);
    expect(hollandB(10, 6000)).toBe(1);
    expect(hollandB(90, 3000)).toBe(2.5);
  });

  test("f = 2Ω sin φ", () => {
    expect(coriolisPerS(30)).toBeCloseTo(7.2921e-5, 9);
    expect(coriolisPerS(-30)).toBeCloseTo(-7.2921e-5, 9);
  });
});
