import {
  chooseLevels,
  geopotentialHeightsM,
  pressureToHeightM,
  singleLevelHeightM,
} from "../../../../data-tools/dataset/vertical.js";

/**
 * The ISA height of a pressure by integrating the hypsometric equation dh/d(ln p) = −R T(h)/g
 * numerically (RK4) from sea level: independent of the closed form under test.
 */
function integratedIsaHeightM(pressureHpa: number): number {
  const R = 287.05287;
  const g = 9.80665;
  const temperature = (h: number) => (h < 11000 ? 288.15 - 0.0065 * h : 216.65);
  const slope = (h: number) => (-R * temperature(h)) / g;
  const steps = 20000;
  const dLnP = (Math.log(pressureHpa) - Math.log(1013.25)) / steps;
  let h = 0;
  for (let step = 0; step < steps; step++) {
    const k1 = slope(h);
    const k2 = slope(h + (dLnP * k1) / 2);
    const k3 = slope(h + (dLnP * k2) / 2);
    const k4 = slope(h + dLnP * k3);
    h += (dLnP * (k1 + 2 * k2 + 2 * k3 + k4)) / 6;
  }
  return h;
}

describe("standard atmosphere heights", () => {
  // Textbook ISA heights of the standard pressure levels (geopotential metres).
  test.each([
    [1000, 110.9],
    [850, 1457.3],
    [500, 5574.4],
    [200, 11784.1],
    [100, 16179.6],
  ])("%d hPa: the formula, the integrated ISA and the table agree", (pressureHpa, tableM) => {
    const heightM = pressureToHeightM(pressureHpa);
    expect(Math.abs(heightM - integratedIsaHeightM(pressureHpa))).toBeLessThan(0.5);
    expect(Math.abs(heightM - tableM)).toBeLessThanOrEqual(1);
  });

  test("the two branches meet at the tropopause (226.32 hPa, 11000 m)", () => {
    expect(pressureToHeightM(226.32)).toBeCloseTo(11000, 0);
    expect(pressureToHeightM(226.3199)).toBeCloseTo(11000, 0);
  });
});

describe("geopotential heights", () => {
  test("z/g0 averaged per level, missing cells left out", () => {
    // Two levels of 2 × 2 cells; level 1 has one missing cell.
    const z = Float32Array.from([980.665, 1961.33, 980.665, 1961.33, 9806.65, NaN, 9806.65, 9806.65]);
    const heights = geopotentialHeightsM(z, 2, true, "a.nc", "z");
    expect(heights[0]).toBeCloseTo(150, 3);
    expect(heights[1]).toBeCloseTo(1000, 3);
  });

  test("a geopotential height in metres is averaged as it is", () => {
    expect(geopotentialHeightsM(Float32Array.from([100, 200]), 1, false, "a.nc", "hgt")).toEqual([150]);
  });

  test("a level with no valid cell is refused", () => {
    expect(() => geopotentialHeightsM(Float32Array.from([1, 2, NaN, NaN]), 2, true, "a.nc", "z")).toThrow(
      'a.nc: "z" has no valid value at vertical level index 1 in the domain',
    );
  });
});

describe("level choice", () => {
  const values = [200, 500, 850, 1000];
  const heights = values.map(pressureToHeightM);
  const coordinate = { name: "level", units: "millibars" };

  test("levels come out by ascending height whatever the file order", () => {
    expect(chooseLevels(values, heights, {}, "a.nc", coordinate)).toEqual([3, 2, 1, 0]);
  });

  test("--levels keeps the listed ones, --max-height the low ones", () => {
    expect(chooseLevels(values, heights, { levels: [500, 1000] }, "a.nc", coordinate)).toEqual([3, 1]);
    expect(chooseLevels(values, heights, { maxHeightM: 6000 }, "a.nc", coordinate)).toEqual([3, 2, 1]);
  });

  test("an unknown level lists the ones the file has", () => {
    expect(() => chooseLevels(values, heights, { levels: [925] }, "a.nc", coordinate)).toThrow(
      'a.nc: --levels 925: "level" has no such level (it has 200, 500, 850, 1000 millibars)',
    );
  });

  test("--max-height below every level is refused", () => {
    expect(() => chooseLevels(values, heights, { maxHeightM: 50 }, "a.nc", coordinate)).toThrow(
      /--max-height 50 keeps no level \(the lowest level is at 110\.\d m\)/,
    );
  });

  test("single-level heights come from the variable name", () => {
    expect([
      singleLevelHeightM("u10"),
      singleLevelHeightM("v100"),
      singleLevelHeightM("10u"),
      singleLevelHeightM("U"),
    ]).toEqual([10, 100, 10, 0]);
  });
});
