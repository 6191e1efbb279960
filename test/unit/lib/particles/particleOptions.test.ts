// Options: one DEFAULTS object, each option checked with a message naming it, what was expected and what came.
import { DeveloperError } from "cesium";
import {
  PARTICLE_DEFAULTS,
  PARTICLE_LIMITS,
  PARTICLE_OPTIONS,
  checkOption,
  resolveOptions,
} from "../../../../lib/particles/particleOptions";

test("resolveOptions fills every option from PARTICLE_DEFAULTS and keeps what is given", () => {
  const resolved = resolveOptions({ field: {} as never, particleCount: 100, integrator: "rk4" }, 5);
  expect(resolved.particleCount).toBe(100);
  expect(resolved.integrator).toBe("rk4");
  expect(resolved.speedFactor).toBe(PARTICLE_DEFAULTS.speedFactor);
  expect(Object.keys(resolved).sort()).toEqual(Object.keys(PARTICLE_DEFAULTS).sort());
  expect("field" in resolved).toBe(false);
});

test.each([
  // One wording for whole numbers in every table ("an integer", as the volume and the field say it).
  ["particleCount", 0, /particleCount must be an integer in \[1, 1048576\], got 0/],
  ["particleCount", 10.5, /particleCount must be an integer/],
  ["speedFactor", -1, /speedFactor must be a number in \[0, /],
  // Enums list their values as the volume's interpolation does.
  ["integrator", "rk3", /integrator must be one of "euler", "rk2", "rk4", got "rk3"/],
  ["trailLength", 0, /trailLength must be an integer in \[1, 64\]/],
  ["trailStyle", "lines", /trailStyle must be one of "ribbon", "head", got "lines"/],
  // The height mapping's one range, shared with the volume (lib/geometry/drawnHeight.ts): 0 is refused.
  ["heightExaggeration", 0, /heightExaggeration must be a number in \[0.001, 10000\], got 0/],
  ["lifetimeRangeS", [10, 5], /lifetimeRangeS must be \[minimum, maximum\]/],
  ["levels", [0, 7], /levels must be 1 to 16 height indices in \[0, 4\]/],
  ["levels", [], /levels must be/],
  [
    "colorRamp",
    [
      { speedMps: 5, color: "red" },
      { speedMps: 1, color: "blue" },
    ],
    /speedMps ascending/,
  ],
  ["show", "yes", /show must be true or false, got "yes"/],
  ["wallClockMs", 5, /wallClockMs must be a function/],
  ["opacity", 2, /opacity must be a number in \[0, 1\], got 2/],
] as const)("%s = %j is refused with a message naming it", (name, value, message) => {
  expect(() => checkOption(name as never, value as never, 5)).toThrow(DeveloperError);
  expect(() => checkOption(name as never, value as never, 5)).toThrow(message);
});

test("an unknown option is refused rather than ignored", () => {
  expect(() => resolveOptions({ field: {} as never, cuont: 5 } as never, 5)).toThrow(/cuont must be a known option/);
});

test("every default passes its own check", () => {
  for (const [name, value] of Object.entries(PARTICLE_DEFAULTS)) {
    expect(checkOption(name as never, value as never, 1)).toBe(value);
  }
  expect(PARTICLE_DEFAULTS.levels.length).toBeLessThanOrEqual(PARTICLE_LIMITS.maximumLevels);
});

test("PARTICLE_DEFAULTS is read off the one table, frozen, and a resolve against the options in effect keeps them", () => {
  expect(Object.keys(PARTICLE_DEFAULTS)).toEqual(Object.keys(PARTICLE_OPTIONS));
  for (const [name, spec] of Object.entries(PARTICLE_OPTIONS)) {
    expect(PARTICLE_DEFAULTS[name as keyof typeof PARTICLE_DEFAULTS]).toBe(spec.default);
  }
  expect(Object.isFrozen(PARTICLE_DEFAULTS)).toBe(true);
  const current = resolveOptions({ particleCount: 100 }, 5);
  const next = resolveOptions({ widthPx: 3 }, 5, current);
  expect(next).toMatchObject({ particleCount: 100, widthPx: 3 });
  expect(() => resolveOptions({ widthPx: 3, opacity: 2 }, 5, current)).toThrow(/opacity/);
  expect(current.widthPx).toBe(PARTICLE_DEFAULTS.widthPx);
});
