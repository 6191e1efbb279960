// The GPU integrators on analytic flows, read back from the state textures after N steps with a fixed seed and
// compared with the CPU twin (float64, lib/particles/integrators.ts) started from the same read-back positions:
// solid-body rotation (RK4 stays on its circles, Euler spirals outwards: measured and asserted as the failure it
// is), a uniform flow across the antimeridian, an approach to the pole, and a field that changes in time where
// the GPU must follow the pathline, not the streamline.
import { FLOWS } from "../../support/flows.js";
import { openTrackingSession, writeFlows } from "../../support/tracking-session.js";

/** @type {Awaited<ReturnType<typeof openTrackingSession>>} */
let session;
beforeAll(async () => {
  await writeFlows(Object.keys(FLOWS));
  session = await openTrackingSession();
});
afterAll(async () => session?.close());

/** Per particle: GPU start/end, CPU end, and whether the GPU particle kept its life over the run. */
function particlesOf(result) {
  const list = [];
  const n = result.before.position.length / 4;
  for (let i = 0; i < n; i++) {
    const sameLife =
      result.before.state[4 * i + 2] === result.after.state[4 * i + 2] && result.after.state[4 * i + 3] === 1;
    list.push({
      start: result.before.position.slice(4 * i, 4 * i + 3),
      gpu: result.after.position.slice(4 * i, 4 * i + 3),
      cpu: result.cpu.pathline.slice(3 * i, 3 * i + 3),
      stream: result.cpu.streamline.slice(3 * i, 3 * i + 3),
      gpuAlive: sameLife,
      cpuAlive: result.cpu.alive[i],
      streamAlive: result.cpu.streamAlive[i],
    });
  }
  return list;
}

function expectClean(result) {
  expect(result.error).toBeUndefined();
  expect(result.problems).toEqual([]);
  expect(result.glError).toBe(0);
}

const lonDiff = (a, b) => ((((a - b) % 360) + 540) % 360) - 180;
const distanceDeg = (a, b, lat) => Math.hypot(lonDiff(a[0], b[0]) * Math.cos((lat * Math.PI) / 180), a[1] - b[1]);

describe("solid-body rotation, one turn (96 steps of 30 min)", () => {
  const { center, omega } = FLOWS.rotation;
  const cosLat = Math.cos((center[1] * Math.PI) / 180);
  const radius = (p) => Math.hypot((p[0] - center[0]) * cosLat, p[1] - center[1]);
  const spec = { flow: "rotation", count: 400, seed: 7, dtS: 1800, steps: 96, levels: [0, 1] };
  /** Particles on circles of radius 1° to 6° (they stay in the 20° domain even when Euler spirals out). */
  const ring = (result) => particlesOf(result).filter((p) => radius(p.start) > 1 && radius(p.start) < 6);

  test("RK4 keeps particles on their circles and matches the CPU twin", async () => {
    const result = await session.track({ ...spec, integrator: "rk4" });
    expectClean(result);
    expect(result.steps).toBe(96);
    const particles = ring(result);
    expect(particles.length).toBeGreaterThan(100);
    const drift = particles.map((p) => Math.abs(radius(p.gpu) / radius(p.start) - 1));
    const gap = particles.map((p) => distanceDeg(p.gpu, p.cpu, p.cpu[1]));
    console.log(
      `rk4: worst radius drift ${Math.max(...drift).toExponential(2)}, worst GPU-CPU gap ${Math.max(...gap).toExponential(2)}°`,
    );
    expect(particles.every((p) => p.gpuAlive && p.cpuAlive)).toBe(true);
    expect(Math.max(...drift)).toBeLessThan(2e-3);
    expect(Math.max(...gap)).toBeLessThan(0.01);
    // Heights are kept (no vertical motion) and both spawn levels are used.
    expect(new Set(particles.map((p) => p.gpu[2]))).toEqual(new Set([500, 1500]));
  });

  test("Euler spirals outwards by the factor (1 + (ω·dt)²)^(N/2): the failure case, measured", async () => {
    const result = await session.track({ ...spec, integrator: "euler" });
    expectClean(result);
    const particles = ring(result);
    const growth = particles.map((p) => radius(p.gpu) / radius(p.start)).sort((a, b) => a - b);
    const expected = (1 + (omega * spec.dtS) ** 2) ** (spec.steps / 2);
    const median = growth[Math.floor(growth.length / 2)];
    console.log(`euler: radius grew ×${median.toFixed(4)} in one turn (theory ×${expected.toFixed(4)})`);
    expect(median).toBeGreaterThan(1.2);
    expect(Math.abs(median / expected - 1)).toBeLessThan(0.01);
    // The CPU twin spirals the same way: the GPU is not merely wrong, Euler is.
    const gap = particles.map((p) => distanceDeg(p.gpu, p.cpu, p.cpu[1]));
    expect(Math.max(...gap)).toBeLessThan(0.02);
  });

  test("RK2 stays within 1 % of its circles", async () => {
    const result = await session.track({ ...spec, integrator: "rk2" });
    expectClean(result);
    const drift = ring(result).map((p) => Math.abs(radius(p.gpu) / radius(p.start) - 1));
    console.log(`rk2: worst radius drift ${Math.max(...drift).toExponential(2)}`);
    expect(Math.max(...drift)).toBeLessThan(0.01);
  });
});

test("a uniform eastward flow carries particles across the antimeridian without a seam or reset", async () => {
  const result = await session.track({
    flow: "antimeridian",
    integrator: "rk2",
    count: 300,
    seed: 11,
    dtS: 3600,
    steps: 24,
  });
  expectClean(result);
  const particles = particlesOf(result);
  const crossed = particles.filter((p) => p.gpuAlive && p.start[0] < 180 && p.gpu[0] > 180);
  expect(crossed.length).toBeGreaterThan(20);
  for (const p of particles) {
    // Alive on the GPU exactly where the CPU twin says the particle is still inside (east edge 200.125°).
    expect(p.gpuAlive).toBe(p.cpuAlive);
    if (!p.gpuAlive) continue;
    expect(Math.abs(lonDiff(p.gpu[0], p.cpu[0]))).toBeLessThan(5e-4);
    expect(Math.abs(p.gpu[1] - p.start[1])).toBeLessThan(1e-4);
  }
  // Longitudes are kept in the domain's own range (west edge 169.875°), not wrapped to −180…180.
  expect(particles.every((p) => p.gpu[0] >= 169.875 && p.gpu[0] < 169.875 + 360)).toBe(true);
});

test("near the pole particles keep finite, guarded longitudes and die at the domain's north edge", async () => {
  const result = await session.track({ flow: "pole", integrator: "rk4", count: 400, seed: 5, dtS: 3600, steps: 48 });
  expectClean(result);
  const particles = particlesOf(result);
  expect(particles.every((p) => p.gpu.every(Number.isFinite))).toBe(true);
  const survivors = particles.filter((p) => p.gpuAlive);
  const died = particles.filter((p) => !p.gpuAlive);
  expect(survivors.length).toBeGreaterThan(20);
  expect(died.length).toBeGreaterThan(20);
  for (const p of particles) expect(p.gpuAlive).toBe(p.cpuAlive);
  // Some survivors ended poleward of 89°, where the guard caps 1/cos φ.
  expect(survivors.some((p) => p.gpu[1] > 89)).toBe(true);
  for (const p of survivors) {
    expect(p.gpu[1]).toBeLessThanOrEqual(89.875);
    expect(Math.abs(p.gpu[1] - p.cpu[1])).toBeLessThan(1e-3);
    expect(Math.abs(lonDiff(p.gpu[0], p.cpu[0]))).toBeLessThan(0.05);
  }
});

/**
 * Tracks `flow` with RK4 in 30-minute steps and holds the GPU to the CPU pathline twin (worst gap < `boundDeg`,
 * default 2e-3°) while the streamline of the first field ends at least `streamlineGapDeg` from the pathline (the
 * field did change). `timeBlending` is the field's; `keep` picks the particles compared by their start.
 */
async function expectOnPathline(flow, seed, steps, streamlineGapDeg, options = {}) {
  const { timeBlending = "motion", boundDeg = 2e-3, keep = () => true } = options;
  const { count = 300 } = options;
  const result = await session.track({ flow, integrator: "rk4", count, seed, dtS: 1800, steps, timeBlending });
  expectClean(result);
  const particles = particlesOf(result).filter((p) => p.gpuAlive && p.cpuAlive && p.streamAlive && keep(p.start));
  expect(particles.length).toBeGreaterThan(100);
  const toPath = particles.map((p) => distanceDeg(p.gpu, p.cpu, p.cpu[1]));
  const pathToStream = particles.map((p) => distanceDeg(p.stream, p.cpu, p.cpu[1]));
  console.log(
    `${flow} (${timeBlending}): worst GPU-pathline gap ${Math.max(...toPath).toExponential(2)}°, pathline-streamline ${Math.min(...pathToStream).toFixed(2)}°+`,
  );
  expect(Math.max(...toPath)).toBeLessThan(boundDeg);
  expect(Math.min(...pathToStream)).toBeGreaterThan(streamlineGapDeg);
  return { result, particles };
}

test("in a field that changes in time the GPU follows the pathline, not the streamline", async () => {
  // Over 6 h the streamline of the first field runs 432 km east; the pathline ends 216 km east and 216 km north:
  // 305 km (about 2.7°) apart.
  await expectOnPathline("unsteady", 9, 12, 2.5);
});

test("a pathline across a change of time-step pair stays on the CPU twin's (three steps, 12 h)", async () => {
  // At 6 h the blend moves from steps (0, 1) to (1, 2): a step taken with the old pair, a lost or doubled step, or a
  // weight that jumps would put the GPU off the pathline by a step's travel (36 km, 0.3°) or more. The streamline of
  // the first field runs 864 km east in 12 h; the pathline ends 432 km north of the start.
  await expectOnPathline("turning", 11, 24, 5);
});

describe.each(["motion", "linear"])(
  "a storm moving along its track, three steps (12 h), %s blending",
  (timeBlending) => {
    test("the GPU stays on the CPU twin's pathline in that blending, across the change of time-step pair", async () => {
      // Particles start within 6° of the first centre, so that they circle inside the domain: in its last half cell
      // the texture clamps where the analytic wind goes on (measured 2.1e-2° off there, 1.2e-4° inside).
      const keep = (start) => Math.hypot((start[0] - 118) * Math.cos((19 * Math.PI) / 180), start[1] - 19) < 6;
      const { result } = await expectOnPathline("moving", 13, 24, 0.03, { timeBlending, keep, count: 600 });
      // The other blending's pathline: "motion" turns particles near the storm about its moving centre, "linear"
      // about a blend of two centres (measured up to 0.16° apart); a shader that ignored the mode would land on it.
      const n = result.cpu.otherPathline.length / 3;
      let widest = 0;
      for (let i = 0; i < n; i++) {
        const cpu = result.cpu.pathline.slice(3 * i, 3 * i + 3);
        const other = result.cpu.otherPathline.slice(3 * i, 3 * i + 3);
        if (result.cpu.alive[i] && keep(result.before.position.slice(4 * i, 4 * i + 2)))
          widest = Math.max(widest, distanceDeg(other, cpu, cpu[1]));
      }
      console.log(`moving (${timeBlending}): the other blending's pathline ends up to ${widest.toFixed(3)}° away`);
      expect(widest).toBeGreaterThan(0.1);
    });
  },
);

test("with verticalMotion particles climb by w·t through the irregular height levels, and die above the top", async () => {
  const spec = { flow: "rising", integrator: "rk2", count: 200, seed: 4, dtS: 1800, steps: 18, levels: [0, 1] };
  const result = await session.track({ ...spec, verticalMotion: true });
  expectClean(result);
  const particles = particlesOf(result);
  // 0.05 m/s for 9 h: 1620 m up, from 500 m to 2120 m; from 1500 m past the top level (3000 m), where they die.
  for (const p of particles) expect(p.gpuAlive).toBe(p.cpuAlive);
  const fromLow = particles.filter((p) => p.start[2] === 500);
  const fromHigh = particles.filter((p) => p.start[2] === 1500);
  expect(fromLow.length).toBeGreaterThan(50);
  expect(fromHigh.length).toBeGreaterThan(50);
  expect(fromHigh.every((p) => !p.gpuAlive)).toBe(true);
  for (const p of fromLow.filter((q) => q.gpuAlive)) {
    expect(p.gpu[2] - p.start[2]).toBeCloseTo(1620, 0);
    expect(Math.abs(p.gpu[2] - p.cpu[2])).toBeLessThan(0.5);
  }
  expect(fromLow.filter((p) => p.gpuAlive).length).toBeGreaterThan(30);
  const flat = await session.track({ ...spec, verticalMotion: false });
  expect(particlesOf(flat).every((p) => p.gpu[2] === p.start[2])).toBe(true);
});
