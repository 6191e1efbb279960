// The particle panel: count, speed factor, lifetime, width, trail length, integrator, smoothing and start levels,
// each a WindParticlePrimitive option changed with setOptions (docs/particles.md says what each change rebuilds).
/* global CesiumTyphoon */
import { fillSelect } from "./controls.js";

const SECONDS_PER_HOUR = 3600;

/**
 * @param {{ particles: any }} layers
 * @returns {import("./controls.js").Control[]}
 */
export function particleControls(layers) {
  const particles = layers.particles;
  fillSelect(
    "particle-integrator",
    CesiumTyphoon.PARTICLE_INTEGRATORS.map((name) => ({ value: name })),
  );
  fillSelect(
    "particle-levels",
    particles.field.grid.heights.map((height, index) => ({ value: String(index), label: `${Math.round(height)} m` })),
  );
  /** A control of one option whose element holds `String(value)`. */
  const option = (id, param, name, parse = Number, format) => ({
    id,
    param,
    read: () => String(particles.options[name]),
    apply: (value) => particles.setOptions({ [name]: parse(value) }),
    format,
  });
  return [
    option("particles-show", "particles", "show", (value) => value === "true"),
    option("particle-count", "count", "particleCount"),
    option("particle-speed-factor", "speedFactor", "speedFactor", Number, (value) => `${value}×`),
    {
      id: "particle-lifetime",
      param: "lifetime",
      read: () => String(particles.options.lifetimeRangeS[1] / SECONDS_PER_HOUR),
      // One slider for the range: lifetimes between a third of the longest and the longest (the default's 2–6 h),
      // so particles do not all die at once.
      apply: (value) => {
        const longestS = Number(value) * SECONDS_PER_HOUR;
        particles.setOptions({ lifetimeRangeS: [longestS / 3, longestS] });
      },
      format: (value) => `${value} h`,
    },
    option("particle-width", "width", "widthPx", Number, (value) => `${value} px`),
    option("particle-trail-length", "trail", "trailLength"),
    option("particle-integrator", "integrator", "integrator", String),
    option("particle-smoothing", "smooth", "smoothTrails", (value) => value === "true"),
    {
      id: "particle-levels",
      param: "levels",
      read: () => particles.options.levels.join(","),
      // At least one level: an empty selection keeps the levels there were.
      apply: (value) => value !== "" && particles.setOptions({ levels: value.split(",").map(Number) }),
    },
  ];
}
