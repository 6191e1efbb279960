// Browser side of the particle benchmark's typhoon half: trajectories on the sample typhoon itself, where there is
// no exact solution, against RK4 with a tiny step. The CPU twin of the update shader (trackParticle, float64) reads
// the field's own CPU tiles through field.sample (trilinear in space, linear in time, as the textures are read);
// render tests hold the GPU's positions to this twin, so its error is the method's.
/* global CesiumTyphoon */

/**
 * @param {{ manifest: string, startTime: string, durationS: number, starts: number[][], methods: object[],
 *   reference: { integrator: string, dtS: number } }} spec
 */
export async function runTyphoonTrajectories(spec) {
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  const t0 = Date.parse(spec.startTime);
  const stepMs = Date.parse(field.times[1]) - Date.parse(field.times[0]);
  for (let t = t0; t < t0 + spec.durationS * 1000 + stepMs; t += stepMs) {
    await field.prepareSample("u", t);
    await field.prepareSample("v", t);
  }
  const grid = field.grid;
  const domain = {
    west: grid.longitude.start - grid.longitude.step / 2,
    south: grid.latitude.start - grid.latitude.step / 2,
    east: grid.longitude.start + grid.longitude.step * (grid.longitude.count - 0.5),
    north: grid.latitude.start + grid.latitude.step * (grid.latitude.count - 0.5),
    minimumHeightM: grid.heights[0],
    maximumHeightM: grid.heights.at(-1),
  };
  const sampler = (lon, lat, h, tS, out) => {
    const u = field.sample("u", lon, lat, h, t0 + tS * 1000);
    const v = field.sample("v", lon, lat, h, t0 + tS * 1000);
    if (u === undefined || v === undefined) return false;
    out[0] = u;
    out[1] = v;
    out[2] = 0;
    return true;
  };
  const scratch = CesiumTyphoon.createIntegratorScratch();
  const track = ({ integrator, dtS }) =>
    spec.starts.map(([lon, lat]) => {
      const p = new Float64Array([lon, lat, grid.heights[0]]);
      const steps = Math.round(spec.durationS / dtS);
      const done = CesiumTyphoon.trackParticle(integrator, p, 0, dtS, steps, sampler, domain, false, scratch);
      return done === steps ? [p[0], p[1]] : null;
    });
  const reference = track(spec.reference);
  const results = spec.methods.map((method) => ({ ...method, ends: track(method) }));
  field.destroy();
  return { reference, results };
}
