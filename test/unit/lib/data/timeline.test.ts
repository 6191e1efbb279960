import { bracketTime, bracketTimeInto, timesToMs } from "../../../../lib/data/timeline";

const timesMs = timesToMs(["2017-08-22T00:00:00Z", "2017-08-22T03:00:00Z", "2017-08-22T09:00:00Z"]);
const t0 = Date.UTC(2017, 7, 22, 0);
const hourMs = 3600e3;

describe("bracketTime", () => {
  test("parses ISO times to ms", () => {
    expect(Array.from(timesMs)).toEqual([t0, t0 + 3 * hourMs, t0 + 9 * hourMs]);
  });

  test("inside: the bracketing steps and Eq. 13's weight", () => {
    expect(bracketTime(timesMs, t0 + 1 * hourMs, "clamp")).toEqual({ index0: 0, index1: 1, weight: 1 / 3 });
    expect(bracketTime(timesMs, t0 + 7.5 * hourMs, "hide")).toEqual({ index0: 1, index1: 2, weight: 0.75 });
  });

  test("exactly on a step: weight 0 on that step", () => {
    expect(bracketTime(timesMs, t0 + 3 * hourMs, "hide")).toEqual({ index0: 1, index1: 2, weight: 0 });
    expect(bracketTime(timesMs, t0, "hide")).toEqual({ index0: 0, index1: 1, weight: 0 });
    expect(bracketTime(timesMs, t0 + 9 * hourMs, "hide")).toEqual({ index0: 2, index1: 2, weight: 0 });
  });

  test("before and after: clamp holds the end step, hide gives undefined", () => {
    expect(bracketTime(timesMs, t0 - hourMs, "clamp")).toEqual({ index0: 0, index1: 0, weight: 0 });
    expect(bracketTime(timesMs, t0 + 10 * hourMs, "clamp")).toEqual({ index0: 2, index1: 2, weight: 0 });
    expect(bracketTime(timesMs, t0 - hourMs, "hide")).toBeUndefined();
    expect(bracketTime(timesMs, t0 + 10 * hourMs, "hide")).toBeUndefined();
  });

  test("a single time", () => {
    const one = new Float64Array([t0]);
    expect(bracketTime(one, t0 + hourMs, "clamp")).toEqual({ index0: 0, index1: 0, weight: 0 });
    expect(bracketTime(one, t0, "hide")).toEqual({ index0: 0, index1: 0, weight: 0 });
    expect(bracketTime(one, t0 + hourMs, "hide")).toBeUndefined();
  });

  test("NaN gives undefined; the Into variant leaves its result alone then", () => {
    const result = { index0: 7, index1: 7, weight: 0.5 };
    expect(bracketTimeInto(timesMs, NaN, "clamp", result)).toBe(false);
    expect(result).toEqual({ index0: 7, index1: 7, weight: 0.5 });
    expect(bracketTimeInto(timesMs, t0 + 6 * hourMs, "clamp", result)).toBe(true);
    expect(result).toEqual({ index0: 1, index1: 2, weight: 0.5 });
  });

  test("matches a linear scan on many times", () => {
    const many = new Float64Array(Array.from({ length: 97 }, (_, i) => i * 10 + (i % 3)));
    for (let time = 0.5; time < 960; time += 7.3) {
      let n = 0;
      while (many[n + 1] <= time) n++;
      const bracket = bracketTime(many, time, "hide")!;
      expect([bracket.index0, bracket.index1]).toEqual([n, n + 1]);
      expect(bracket.weight).toBeCloseTo((time - many[n]) / (many[n + 1] - many[n]), 12);
    }
  });

  test("refuses an empty time array", () => {
    expect(() => bracketTime(new Float64Array(0), 0, "clamp")).toThrow(/timesMs must hold at least one time/);
  });
});
