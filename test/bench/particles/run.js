// @ts-check
// npm run bench:particles [-- --quick]: the particles' cost and accuracy in one browser session.
// Accuracy: each integrator × time step on solid-body rotation (exact solution: after one 48-hour turn every
// particle is back where it started), the GPU's own positions read back; the error is the distance from the start.
// Accuracy on the sample typhoon: each integrator × time step against RK4 with a 10 s step, particles on rings
// around the eye (the CPU twin on the field's own tiles).
// Cost: frame time against particle count per integrator on the sample typhoon with the shortest trail (1 point, so
// the simulation's share shows), and the cost of trail length and smoothing at 4,096 particles. Writes
// docs/bench/particles.json, particles-accuracy.svg, particles-typhoon.svg, particles-count.svg and particles.md.
import { mkdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureSample } from "../../support/tiles.js";
import { startTestServer } from "../../support/server.js";
import { launchBrowser } from "../../support/browser.js";
import { runInBenchPage } from "../shared/bench-page.js";
import { openTrackingSession, writeFlows } from "../../support/tracking-session.js";
import { FLOWS } from "../../support/flows.js";
import { hatoStormAt } from "../../../data-tools/synth/hato.js";
import { scatterChart } from "../shared/chart.js";
import { writeMarkdown } from "../shared/markdown.js";
import { distanceKm } from "../shared/great-circle.js";
import { machineDescription } from "../shared/machine.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const OUT = path.join(ROOT, "docs/bench");
const quick = process.argv.includes("--quick");
const INTEGRATORS = ["euler", "rk2", "rk4"];
/** The fewest stored points: one segment behind the head. */
const SHORTEST_TRAIL = 1;
const TURN_S = 48 * 3600;
const STEPS_S = quick ? [1800, 3600] : [900, 1800, 3600, 7200];
const TYPHOON_START = "2017-08-22T12:00:00Z";
const TYPHOON_HOURS = 6;
const TYPHOON_RINGS_KM = [30, 50, 75, 100, 150, 250, 400, 600];
// From what a playing clock gives (a minute a frame) to the one-hour cap on a step (maximumStepS).
const TYPHOON_STEPS_S = quick ? [300, 1800] : [60, 300, 900, 1800, 3600];
const COUNTS = quick ? [1024, 16384] : [1024, 4096, 16384, 65536, 262144];
// Each count also for heads alone and for the simulation alone (the draw not queued), with the default integrator.
const STYLES = [{ trailStyle: "head" }, { simulationOnly: true }];
/** Camera heights of the trail level-of-detail series, m: the cost series' own view and two farther ones. */
const LOD_HEIGHTS_M = [3_500_000, 7_000_000, 14_000_000];
// 1M particles (the library's limit) take seconds a frame in software: measured for the default integrator only,
// in a page of its own so that no single page call nears the browser protocol's timeout.
const MILLION = quick
  ? []
  : [{}, ...STYLES].map((style) => ({
      particleCount: 1 << 20,
      integrator: "rk4",
      trailLength: SHORTEST_TRAIL,
      smoothTrails: false,
      ...style,
    }));

/** Error after one turn, km: median and 95th percentile over the particles 1° to 6° from the centre. */
async function accuracy() {
  await writeFlows(["rotation"]);
  const session = await openTrackingSession();
  const { center } = FLOWS.rotation;
  const cosLat = Math.cos((center[1] * Math.PI) / 180);
  const kmPerDeg = 111.195;
  const rows = [];
  try {
    for (const integrator of INTEGRATORS) {
      for (const dtS of STEPS_S) {
        const steps = TURN_S / dtS;
        const result = await session.track({ flow: "rotation", integrator, count: 256, seed: 11, dtS, steps });
        if (result.error || result.problems.length > 0 || result.glError !== 0) {
          throw new Error(`bench:particles: ${integrator} dt ${dtS}: ${result.error ?? result.problems.join("; ")}`);
        }
        const errors = [];
        for (let i = 0; i < result.before.position.length / 4; i++) {
          const start = [result.before.position[4 * i], result.before.position[4 * i + 1]];
          const end = [result.after.position[4 * i], result.after.position[4 * i + 1]];
          const radius = Math.hypot((start[0] - center[0]) * cosLat, start[1] - center[1]);
          const alive = result.after.state[4 * i + 3] === 1;
          if (radius < 1 || radius > 6 || !alive) continue;
          errors.push(kmPerDeg * Math.hypot((end[0] - start[0]) * cosLat, end[1] - start[1]));
        }
        errors.sort((a, b) => a - b);
        rows.push({
          integrator,
          dtS,
          steps,
          particles: errors.length,
          medianKm: errors[Math.floor(errors.length / 2)],
          p95Km: errors[Math.floor(errors.length * 0.95)],
        });
        console.log(`bench:particles: ${integrator} dt ${dtS} s: median error ${rows.at(-1)?.medianKm.toFixed(2)} km`);
      }
    }
  } finally {
    await session.close();
  }
  return rows;
}

/**
 * Error on the sample typhoon: particles on rings around the eye at the lowest level, each integrator × step for
 * TYPHOON_HOURS, against RK4 with a 10 s step (the CPU twin on the field's own tiles, see particles-typhoon-page.js).
 * The core is the rings within 150 km of the eye (the eyewall is at 27 km, a turn there takes about an hour).
 */
async function typhoonAccuracy() {
  await ensureSample();
  const eye = hatoStormAt(Date.parse(TYPHOON_START));
  /** @type {number[][]} */
  const starts = [];
  for (const radiusKm of TYPHOON_RINGS_KM) {
    for (let k = 0; k < 16; k++) {
      const angle = (2 * Math.PI * k) / 16;
      starts.push([
        eye.longitudeDeg + (radiusKm * Math.cos(angle)) / (111.195 * Math.cos((eye.latitudeDeg * Math.PI) / 180)),
        eye.latitudeDeg + (radiusKm * Math.sin(angle)) / 111.195,
      ]);
    }
  }
  const server = await startTestServer();
  const chromium = await launchBrowser();
  try {
    const { reference, results } = await runInBenchPage({
      browser: chromium.browser,
      serverUrl: server.url,
      width: 160,
      height: 120,
      label: "bench:particles",
      pageModule: "/test/bench/particles/typhoon-page.js",
      exportName: "runTyphoonTrajectories",
      spec: {
        manifest: `${server.url}/examples/data/tiles/manifest.json`,
        startTime: TYPHOON_START,
        durationS: TYPHOON_HOURS * 3600,
        starts,
        methods: INTEGRATORS.flatMap((integrator) => TYPHOON_STEPS_S.map((dtS) => ({ integrator, dtS }))),
        reference: { integrator: "rk4", dtS: 10 },
      },
    });
    /** @type {{ integrator: string, dtS: number, steps: number, coreMedianKm: number, coreP95Km: number, outerMedianKm: number, outerP95Km: number, lost: number }[]} */
    const rows = results.map((/** @type {any} */ r) => {
      /** @type {Record<string, number[]>} */
      const errors = { core: [], outer: [] };
      let lost = 0;
      r.ends.forEach((/** @type {number[] | null} */ end, /** @type {number} */ i) => {
        const truth = reference[i];
        if (truth === null) return;
        if (end === null) {
          lost++;
          return;
        }
        errors[distanceKm(starts[i], [eye.longitudeDeg, eye.latitudeDeg]) <= 150 ? "core" : "outer"].push(
          distanceKm(end, truth),
        );
      });
      for (const list of Object.values(errors)) list.sort((a, b) => a - b);
      const at = (/** @type {number[]} */ list, /** @type {number} */ q) => list[Math.floor(list.length * q)];
      return {
        integrator: r.integrator,
        dtS: r.dtS,
        steps: (TYPHOON_HOURS * 3600) / r.dtS,
        coreMedianKm: at(errors.core, 0.5),
        coreP95Km: at(errors.core, 0.95),
        outerMedianKm: at(errors.outer, 0.5),
        outerP95Km: at(errors.outer, 0.95),
        lost,
      };
    });
    return rows;
  } finally {
    await chromium.close();
    await server.close();
  }
}

/** Frame cost of each configuration on the sample typhoon. */
async function costs() {
  await ensureSample();
  const server = await startTestServer();
  const chromium = await launchBrowser();
  const configs = [
    ...COUNTS.flatMap((particleCount) =>
      INTEGRATORS.map((integrator) => ({
        particleCount,
        integrator,
        trailLength: SHORTEST_TRAIL,
        smoothTrails: false,
      })),
    ),
    ...COUNTS.flatMap((particleCount) =>
      STYLES.map((style) => ({
        particleCount,
        integrator: "rk4",
        trailLength: SHORTEST_TRAIL,
        smoothTrails: false,
        ...style,
      })),
    ),
    ...[4, 8, 16, 32].flatMap((trailLength) =>
      [false, true].map((smoothTrails) => ({ particleCount: 4096, integrator: "rk2", trailLength, smoothTrails })),
    ),
    // The trail's level of detail: 32 points from farther away, drawing every n-th point (trailDetailPx 3, the
    // default) against every point (0).
    ...LOD_HEIGHTS_M.flatMap((cameraHeightM) =>
      [3, 0].map((trailDetailPx) => ({
        particleCount: 4096,
        integrator: "rk2",
        trailLength: 32,
        smoothTrails: false,
        trailDetailPx,
        cameraHeightM,
      })),
    ),
  ];
  /** @param {object[]} list @param {number} repeats */
  const run = (list, repeats) =>
    runInBenchPage({
      browser: chromium.browser,
      serverUrl: server.url,
      width: 320,
      height: 240,
      label: "bench:particles",
      pageModule: "/test/bench/particles/page.js",
      exportName: "runParticleCosts",
      spec: {
        manifest: `${server.url}/examples/data/tiles/manifest.json`,
        width: 320,
        height: 240,
        time: "2017-08-22T12:00:00Z",
        camera: { longitude: 114.5, latitude: 19, height: 3_500_000, pitch: -90 },
        configs: list,
        repeats,
      },
    });
  try {
    const result = await run(configs, quick ? 3 : 5);
    if (MILLION.length > 0) result.results.push(...(await run(MILLION, 3)).results);
    return result;
  } finally {
    await chromium.close();
    await server.close();
  }
}

const started = performance.now();
const accuracyRows = await accuracy();
const typhoonRows = await typhoonAccuracy();
const cost = await costs();
const report = {
  date: new Date().toISOString(),
  machine: machineDescription(),
  timer: cost.timer,
  seconds: (performance.now() - started) / 1000,
  accuracy: { flow: "solid-body rotation, one 48-hour turn, 1°–6° from the centre", rows: accuracyRows },
  typhoon: {
    flow: `the sample typhoon, lowest level, ${TYPHOON_HOURS} h from ${TYPHOON_START}, rings at ${TYPHOON_RINGS_KM.join(", ")} km from the eye`,
    reference: "rk4, 10 s steps",
    rows: typhoonRows,
  },
  cost: { resolution: "320×240", empty: cost.empty, rows: cost.results },
};
mkdirSync(OUT, { recursive: true });
writeFileSync(path.join(OUT, "particles.json"), `${JSON.stringify(report, null, 1)}\n`);

/** @param {any} r */
const ms = (r) => r.gpuMs ?? r.wallMs;
const perStepMs = Object.fromEntries(
  INTEGRATORS.map((integrator) => {
    const row = cost.results.find(
      (/** @type {any} */ r) =>
        r.config.integrator === integrator &&
        r.config.particleCount === 16384 &&
        r.config.trailLength === SHORTEST_TRAIL,
    );
    return [integrator, row ? ms(row) : NaN];
  }),
);
writeFileSync(
  path.join(OUT, "particles-accuracy.svg"),
  scatterChart({
    title: "Particles: error after one turn of solid-body rotation against cost",
    xLabel: "cost of one 48-hour turn: steps × frame cost of 16,384 particles (trail 2), ms",
    yLabel: "median position error, km",
    series: INTEGRATORS.map((integrator) => ({
      name: integrator,
      line: true,
      points: accuracyRows
        .filter((r) => r.integrator === integrator)
        .map((r) => ({ x: r.steps * perStepMs[integrator], y: r.medianKm, label: `${integrator} dt ${r.dtS} s` }))
        .sort((a, b) => a.x - b.x),
    })),
    logX: true,
    logY: true,
    pareto: true,
  }),
);
writeFileSync(
  path.join(OUT, "particles-typhoon.svg"),
  scatterChart({
    title: `Particles on the sample typhoon: error in the core after ${TYPHOON_HOURS} h against cost`,
    xLabel: `cost of ${TYPHOON_HOURS} h: steps × frame cost of 16,384 particles (trail 2), ms`,
    yLabel: "median distance from RK4 with 10 s steps, km (core, within 150 km of the eye)",
    series: INTEGRATORS.map((integrator) => ({
      name: integrator,
      line: true,
      points: typhoonRows
        .filter((r) => r.integrator === integrator)
        .map((r) => ({ x: r.steps * perStepMs[integrator], y: r.coreMedianKm, label: `${integrator} dt ${r.dtS} s` }))
        .sort((a, b) => a.x - b.x),
    })),
    logX: true,
    logY: true,
    pareto: true,
  }),
);
/** A drawn ribbon configuration of this integrator (not heads alone, not the simulation alone). */
const ribbonOf = (/** @type {string} */ integrator) => (/** @type {any} */ c) =>
  c.integrator === integrator && c.trailStyle !== "head" && !c.simulationOnly;
writeFileSync(
  path.join(OUT, "particles-count.svg"),
  scatterChart({
    title: "Particles: frame cost against count (320×240, trail 2)",
    xLabel: "particles",
    yLabel: "cost per frame, ms",
    series: [
      ...INTEGRATORS.map((integrator) => ({ name: `ribbon, ${integrator}`, kind: ribbonOf(integrator) })),
      { name: "heads alone, rk4", kind: (/** @type {any} */ c) => c.trailStyle === "head" },
      { name: "simulation alone, rk4", kind: (/** @type {any} */ c) => c.simulationOnly },
    ].map(({ name, kind }) => ({
      name,
      line: true,
      points: cost.results
        .filter((/** @type {any} */ r) => r.config.trailLength === SHORTEST_TRAIL && kind(r.config))
        .map((/** @type {any} */ r) => ({ x: r.config.particleCount, y: ms(r) })),
    })),
    logX: true,
    logY: true,
  }),
);
const lodRows = cost.results.filter((/** @type {any} */ r) => r.config.cameraHeightM !== undefined);
const lodCost = (/** @type {number} */ height, /** @type {number} */ detail) =>
  lodRows.find((/** @type {any} */ r) => r.config.cameraHeightM === height && r.config.trailDetailPx === detail);
const lines = [
  "# Particles: cost and accuracy",
  "",
  `Measured by \`npm run bench:particles\` on ${report.date.slice(0, 10)}: ${report.machine}, timer: ${report.timer}.`,
  "",
  "## Accuracy: solid-body rotation, one turn",
  "",
  "![accuracy](particles-accuracy.svg)",
  "",
  "| integrator | step s | steps | particles | median error km | 95th percentile km |",
  "| --- | --- | --- | --- | --- | --- |",
  ...accuracyRows.map(
    (r) =>
      `| ${r.integrator} | ${r.dtS} | ${r.steps} | ${r.particles} | ${r.medianKm.toFixed(2)} | ${r.p95Km.toFixed(2)} |`,
  ),
  "",
  "## Accuracy: the sample typhoon, against RK4 with 10 s steps",
  "",
  `${report.typhoon.flow}, 16 particles per ring; core: the rings within 150 km. Lost: particles the method let ` +
    "leave the domain or reach missing data while the reference kept them.",
  "",
  "![typhoon](particles-typhoon.svg)",
  "",
  "| integrator | step s | steps | core median km | core 95th percentile km | outer median km | outer 95th percentile km | lost |",
  "| --- | --- | --- | --- | --- | --- | --- | --- |",
  ...typhoonRows.map(
    (r) =>
      `| ${r.integrator} | ${r.dtS} | ${r.steps} | ${r.coreMedianKm.toFixed(2)} | ${r.coreP95Km.toFixed(2)} | ` +
      `${r.outerMedianKm.toFixed(2)} | ${r.outerP95Km.toFixed(2)} | ${r.lost} |`,
  ),
  "",
  "## Cost against count",
  "",
  "![count](particles-count.svg)",
  "",
  'Drawn: `ribbon` (head and trail), `heads` (`trailStyle: "head"`) or `none` (the simulation alone: the same ' +
    "primitive with its draw never queued).",
  "",
  "| particles | integrator | drawn | trail | smooth | cost ms | µs per particle |",
  "| --- | --- | --- | --- | --- | --- | --- |",
  ...cost.results
    .filter((/** @type {any} */ r) => r.config.cameraHeightM === undefined)
    .map(
      (/** @type {any} */ r) =>
        `| ${r.config.particleCount} | ${r.config.integrator} | ` +
        `${r.config.simulationOnly ? "none" : (r.config.trailStyle ?? "ribbon")} | ${r.config.trailLength} | ` +
        `${r.config.smoothTrails ? "yes" : "no"} | ${ms(r).toFixed(2)} | ${((1000 * ms(r)) / r.config.particleCount).toFixed(2)} |`,
    ),
  "",
  "## The trail's level of detail",
  "",
  "4,096 particles, rk2, 32 stored points, looking down from farther away: `trailDetailPx` 3 (the default: every " +
    "n-th point, so that a drawn segment at the field's fastest wind is at most 3 px) against 0 (every point).",
  "",
  "| camera height km | stride drawn | cost ms, every n-th point | cost ms, every point | ratio |",
  "| --- | --- | --- | --- | --- |",
  ...LOD_HEIGHTS_M.map((height) => {
    const lod = lodCost(height, 3);
    const every = lodCost(height, 0);
    return (
      `| ${height / 1000} | ${lod.drawnPointStride} | ${ms(lod).toFixed(1)} | ${ms(every).toFixed(1)} | ` +
      `${(ms(lod) / ms(every)).toFixed(2)} |`
    );
  }),
  "",
];
await writeMarkdown(path.join(OUT, "particles.md"), lines);
console.log(
  `bench:particles: wrote docs/bench/particles.json, particles.md and two charts in ${report.seconds.toFixed(0)} s`,
);
