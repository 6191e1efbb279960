// Browser side of the particle tracking tests and the particles benchmark: builds a Viewer over an analytic flow's
// tile set, lets the primitive spawn its particles, steps the clock N times by dtS, reads the state textures back
// before and after, and integrates the same particles on the CPU twin (float64) for comparison.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { FLOWS, domainOf, trackOf } from "/test/support/flows.js";
import { testViewer, wait } from "/test/support/page/viewer.js";

/**
 * @param {{ flow: string, manifestUrl: string, integrator: string, count: number, seed: number, dtS: number,
 *   steps: number, frozen?: boolean, levels?: number[] }} spec
 */
export async function runTracking(spec) {
  const flow = FLOWS[spec.flow];
  const viewer = testViewer(160, 120);
  const start = Cesium.JulianDate.fromIso8601(flow.times[0]);
  viewer.clock.shouldAnimate = false;
  viewer.clock.currentTime = start.clone();
  setView(viewer, flow.camera);
  const context = viewer.scene.context;
  const caps = { colorBufferFloat: context.colorBufferFloat, textureFloatLinear: context.textureFloatLinear };
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifestUrl, {
    preferFloatTextures: true,
    timeBlending: spec.timeBlending ?? "motion",
  });
  const particles = new CesiumTyphoon.WindParticlePrimitive({
    field,
    particleCount: spec.count,
    integrator: spec.integrator,
    seed: spec.seed,
    speedFactor: 0,
    lifetimeRangeS: [1e9, 1e9],
    dropRatePerHour: 0,
    // Placed in rings, they crowd some cells: none is shed in a test of where particles go.
    densityRelaxationS: 0,
    maximumStepS: 1e5,
    trailLength: 2,
    levels: spec.levels ?? [0],
    verticalMotion: spec.verticalMotion ?? false,
  });
  viewer.scene.primitives.add(particles);
  for (let frame = 0; frame < 300 && particles.stepCount === 0; frame++) {
    viewer.render();
    await wait(10);
  }
  const before = particles.readParticles();
  if (!before) return { error: "the particles never started", caps };
  for (let k = 1; k <= spec.steps; k++) {
    viewer.clock.currentTime = Cesium.JulianDate.addSeconds(start, k * spec.dtS, new Cesium.JulianDate());
    viewer.render();
  }
  const after = particles.readParticles();
  const glError = context._gl.getError();
  const cpu = cpuTwin(flow, spec, before);
  viewer.scene.primitives.remove(particles);
  field.destroy();
  viewer.destroy();
  return {
    caps,
    glError,
    steps: after.step - before.step,
    before: { position: Array.from(before.position), state: Array.from(before.state) },
    after: { position: Array.from(after.position), state: Array.from(after.state) },
    cpu,
  };
}

/**
 * A flow with a track blended as "motion" blending does, with the library's CPU twin of the shift
 * (stormMotionInto, motionPositionsInto): each step's analytic wind read where the point reads that step.
 */
function motionWindOf(flow) {
  const track = trackOf(flow);
  const timesMs = Float64Array.from(flow.times, (time) => Date.parse(time));
  const radiusKm = CesiumTyphoon.FIELD_DEFAULTS.stormMotionRadiusKm;
  const motion = CesiumTyphoon.createStormMotion();
  const at = new Float64Array(4);
  const later = new Float64Array(3);
  return (lon, lat, h, t, out) => {
    const timeMs = timesMs[0] + 1000 * t;
    let k = 0;
    while (k < timesMs.length - 2 && timeMs >= timesMs[k + 1]) k++;
    const f = Math.min(1, Math.max(0, (timeMs - timesMs[k]) / (timesMs[k + 1] - timesMs[k])));
    CesiumTyphoon.stormMotionInto(track, timesMs, k, k + 1, "motion", radiusKm, motion);
    CesiumTyphoon.motionPositionsInto(motion, lon, lat, f, at);
    flow.stepWind(k, at[0], at[1], h, out);
    flow.stepWind(k + 1, at[2], at[3], h, later);
    for (let c = 0; c < 3; c++) out[c] += (later[c] - out[c]) * f;
  };
}

/**
 * The CPU twin from the same start positions: the pathline in the field's blending, for a flow with a track the
 * pathline in the other blending, and (for comparison) the streamline at t = 0.
 */
function cpuTwin(flow, spec, before) {
  const domain = domainOf(flow);
  const pathline = [];
  const otherPathline = [];
  const streamline = [];
  const alive = [];
  const streamAlive = [];
  const motion = flow.track !== undefined ? motionWindOf(flow) : undefined;
  const linear = (spec.timeBlending ?? "motion") === "linear";
  const wind = motion === undefined || linear ? flow.wind : motion;
  const otherWind = motion === undefined ? undefined : linear ? motion : flow.wind;
  const frozen = (lon, lat, h, _t, out) => wind(lon, lat, h, 0, out);
  const inside = (sampler) => (lon, lat, h, t, out) => {
    const x = ((((lon - domain.west) % 360) + 360) % 360) + domain.west;
    const periodic = domain.east - domain.west >= 359.999;
    const outside = (!periodic && x > domain.east) || lat < domain.south || lat > domain.north;
    if (outside || h < domain.minimumHeightM || h > domain.maximumHeightM) return false;
    sampler(x, lat, h, t, out);
    return true;
  };
  for (let i = 0; i < before.count; i++) {
    const p = new Float64Array([before.position[4 * i], before.position[4 * i + 1], before.position[4 * i + 2]]);
    const q = new Float64Array(p);
    const tracker = CesiumTyphoon.trackParticle;
    const vertical = spec.verticalMotion ?? false;
    const done = tracker(spec.integrator, p, 0, spec.dtS, spec.steps, inside(wind), domain, vertical);
    const streamDone = tracker(spec.integrator, q, 0, spec.dtS, spec.steps, inside(frozen), domain, vertical);
    alive.push(done === spec.steps);
    streamAlive.push(streamDone === spec.steps);
    pathline.push(p[0], p[1], p[2]);
    streamline.push(q[0], q[1], q[2]);
    if (otherWind !== undefined) {
      const o = new Float64Array(before.position.slice(4 * i, 4 * i + 3));
      tracker(spec.integrator, o, 0, spec.dtS, spec.steps, inside(otherWind), domain, vertical);
      otherPathline.push(o[0], o[1], o[2]);
    }
  }
  return { pathline, otherPathline, streamline, alive, streamAlive, domain };
}
