// Browser side of the particle life-cycle tests: density over a long run, 100 create/destroy cycles with every
// WebGL object counted, run-time option changes with the shader programs and textures they create counted, and the
// frames while u and v change time steps apart.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { countGlObjects } from "/test/support/page/gl-objects.js";
import { readCanvas, testViewer, wait } from "/test/support/page/viewer.js";

async function makeViewer(manifestUrl, camera, time) {
  const viewer = testViewer(160, 120);
  viewer.clock.shouldAnimate = false;
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(time);
  setView(viewer, camera);
  // These tests look at the state textures and WebGL objects, not the image.
  viewer.scene.globe.show = false;
  viewer.scene.skyBox.show = false;
  viewer.scene.skyAtmosphere.show = false;
  const counter = countGlObjects(viewer.scene.context._gl);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl);
  return { viewer, field, counter };
}

async function start(viewer, particles) {
  for (let frame = 0; frame < 300 && particles.stepCount === 0; frame++) {
    viewer.render();
    await wait(10);
  }
  if (particles.stepCount === 0) throw new Error("the particles never started");
}

/** Live particles per cell of a cells × cells grid over the domain, divided by the count the cell's area predicts. */
function densityRatios(snapshot, domain, cells) {
  const counts = new Float64Array(cells * cells);
  let alive = 0;
  for (let i = 0; i < snapshot.count; i++) {
    if (snapshot.state[4 * i + 3] !== 1) continue;
    alive++;
    const x = Math.min(
      cells - 1,
      Math.floor(((snapshot.position[4 * i] - domain.west) / (domain.east - domain.west)) * cells),
    );
    const y = Math.min(
      cells - 1,
      Math.floor(((snapshot.position[4 * i + 1] - domain.south) / (domain.north - domain.south)) * cells),
    );
    counts[x + cells * y]++;
  }
  const rad = Math.PI / 180;
  const sinS = Math.sin(domain.south * rad);
  const sinN = Math.sin(domain.north * rad);
  const ratios = [];
  for (let y = 0; y < cells; y++) {
    const lat0 = domain.south + ((domain.north - domain.south) * y) / cells;
    const lat1 = domain.south + ((domain.north - domain.south) * (y + 1)) / cells;
    const share = (Math.sin(lat1 * rad) - Math.sin(lat0 * rad)) / (sinN - sinS) / cells;
    for (let x = 0; x < cells; x++) ratios.push(counts[x + cells * y] / (alive * share));
  }
  return { alive, ratios };
}

/** The sample typhoon over a long run of wall-clock steps: density per cell at the start and after `steps`. */
export async function runDensity({ manifestUrl, steps, count }) {
  // The camera looks at the horizon: the particles' draw is culled (software rendering of 8192 trails would
  // dominate the run) and, with the domain out of view, respawns cover all of it.
  const { viewer, field } = await makeViewer(
    manifestUrl,
    { longitude: 117.5, latitude: 20, height: 9.0e6, pitch: 0 },
    "2017-08-23T04:00:00Z",
  );
  let wallMs = 0;
  const particles = new CesiumTyphoon.WindParticlePrimitive({
    field,
    particleCount: count,
    seed: 3,
    levels: [0, 1, 2, 3],
    speedFactor: 30000,
    trailLength: 2,
    wallClockMs: () => wallMs,
  });
  viewer.scene.primitives.add(particles);
  await start(viewer, particles);
  const level = field.manifest.tiles.levels[field.manifest.tiles.levels.length - 1];
  const domain = {
    west: level.longitude.start - level.longitude.step / 2,
    east: level.longitude.start + (level.longitude.count - 0.5) * level.longitude.step,
    south: level.latitude.start - level.latitude.step / 2,
    north: level.latitude.start + (level.latitude.count - 0.5) * level.latitude.step,
  };
  const first = densityRatios(particles.readParticles(), domain, 4);
  const t0 = performance.now();
  for (let k = 0; k < steps; k++) {
    wallMs += 1000 / 30;
    viewer.render();
  }
  const last = densityRatios(particles.readParticles(), domain, 4);
  const msPerFrame = (performance.now() - t0) / steps;
  const result = {
    first,
    last,
    msPerFrame,
    steps: particles.stepCount,
    domain,
    glError: viewer.scene.context._gl.getError(),
  };
  viewer.scene.primitives.remove(particles);
  field.destroy();
  viewer.destroy();
  return result;
}

/** Live particles per cell of a cells × cells grid over the canvas, and how many are alive and how many on it. */
function screenCounts(viewer, snapshot, exaggeration, cells) {
  const counts = new Array(cells * cells).fill(0);
  const canvas = viewer.scene.canvas;
  const window = new Cesium.Cartesian2();
  let alive = 0;
  let onScreen = 0;
  for (let i = 0; i < snapshot.count; i++) {
    if (snapshot.state[4 * i + 3] !== 1) continue;
    alive++;
    const [lon, lat, height] = snapshot.position.subarray(4 * i, 4 * i + 3);
    const world = Cesium.Cartesian3.fromDegrees(lon, lat, height * exaggeration);
    if (!Cesium.SceneTransforms.worldToWindowCoordinates(viewer.scene, world, window)) continue;
    const x = Math.floor((window.x / canvas.clientWidth) * cells);
    const y = Math.floor((window.y / canvas.clientHeight) * cells);
    if (x < 0 || y < 0 || x >= cells || y >= cells) continue;
    onScreen++;
    counts[x + cells * y]++;
  }
  const mean = counts.reduce((a, b) => a + b, 0) / counts.length;
  const sd = Math.sqrt(counts.reduce((a, c) => a + (c - mean) ** 2, 0) / counts.length);
  return { counts, alive, onScreen, cv: sd / mean };
}

/**
 * The density on screen over a long run in a view of part of the domain: the sample typhoon's calm eye and weak
 * outer winds seen from above (about 500 km across), `frames` frames of 1,000 simulated s, particles drawn
 * (ribbons), with the default lifetimes (2 to 6 h, in which a particle crosses much of the view).
 */
export async function runScreenDensity({ manifestUrl, frames, count, options = {} }) {
  const { viewer, field } = await makeViewer(
    manifestUrl,
    { longitude: 114.5, latitude: 21.5, height: 5.0e5, pitch: -90 },
    "2017-08-23T04:00:00Z",
  );
  let wallMs = 0;
  const particles = new CesiumTyphoon.WindParticlePrimitive({
    field,
    particleCount: count,
    seed: 5,
    speedFactor: 30000,
    trailLength: 2,
    wallClockMs: () => wallMs,
    ...options,
  });
  viewer.scene.primitives.add(particles);
  await start(viewer, particles);
  const exaggeration = particles.options.heightExaggeration;
  const first = screenCounts(viewer, particles.readParticles(), exaggeration, 4);
  for (let k = 0; k < frames; k++) {
    wallMs += 1000 / 30;
    viewer.render();
  }
  const last = screenCounts(viewer, particles.readParticles(), exaggeration, 4);
  const result = { first, last, steps: particles.stepCount, glError: viewer.scene.context._gl.getError() };
  viewer.scene.primitives.remove(particles);
  field.destroy();
  viewer.destroy();
  return result;
}

/** 100 create / render / destroy cycles: WebGL objects alive after each cycle. */
export async function runCycles({ manifestUrl, cycles }) {
  const { viewer, field, counter } = await makeViewer(
    manifestUrl,
    { longitude: 117.5, latitude: 20, height: 9.0e6 },
    "2017-08-23T04:00:00Z",
  );
  const liveAfter = [];
  let destroyedAll = true;
  for (let c = 0; c < cycles; c++) {
    const particles = new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 256, smoothTrails: c % 2 === 1 });
    viewer.scene.primitives.add(particles);
    await start(viewer, particles);
    viewer.render();
    viewer.scene.primitives.remove(particles);
    destroyedAll &&= particles.isDestroyed();
    // Cesium frees released shader programs in a later frame.
    viewer.render();
    viewer.render();
    liveAfter.push(counter.live());
  }
  const result = { liveAfter, destroyedAll, glError: viewer.scene.context._gl.getError() };
  field.destroy();
  viewer.destroy();
  return result;
}

/** Each run-time option change, with the WebGL programs and textures it created. */
export async function runOptionChanges({ manifestUrl, changes }) {
  const { viewer, field, counter } = await makeViewer(
    manifestUrl,
    { longitude: 117.5, latitude: 20, height: 9.0e6 },
    "2017-08-23T04:00:00Z",
  );
  let wallMs = 0;
  const particles = new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 256, wallClockMs: () => wallMs });
  viewer.scene.primitives.add(particles);
  await start(viewer, particles);
  viewer.render();
  const results = [];
  for (const change of changes) {
    const before = counter.created();
    const stepBefore = particles.stepCount;
    particles.setOptions(change);
    wallMs += 1000 / 30;
    viewer.render();
    wallMs += 1000 / 30;
    viewer.render();
    const after = counter.created();
    const snapshot = particles.readParticles();
    results.push({
      change: Object.keys(change)[0],
      programs: after.Program - before.Program,
      textures: after.Texture - before.Texture,
      steps: particles.stepCount - stepBefore,
      count: snapshot.count,
      alive: Array.from({ length: snapshot.count }, (_, i) => snapshot.state[4 * i + 3]).filter((w) => w === 1).length,
    });
  }
  // While hidden nothing advances, and showing again does not jump.
  const hiddenStart = particles.stepCount;
  particles.show = false;
  for (let k = 0; k < 5; k++) {
    wallMs += 1000;
    viewer.render();
  }
  const hiddenSteps = particles.stepCount - hiddenStart;
  const result = { results, hiddenSteps, glError: viewer.scene.context._gl.getError() };
  viewer.scene.primitives.remove(particles);
  field.destroy();
  viewer.destroy();
  return result;
}

/** requestRenderMode: frames are requested while the field loads and while the particles move, and only then. */
export async function runRequestRender({ manifestUrl }) {
  const { viewer, field } = await makeViewer(
    manifestUrl,
    { longitude: 117.5, latitude: 20, height: 9.0e6 },
    "2017-08-23T04:00:00Z",
  );
  const scene = viewer.scene;
  scene.requestRenderMode = true;
  scene.maximumRenderTimeChange = Infinity;
  let wallMs = 0;
  const particles = new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 64, wallClockMs: () => wallMs });
  scene.primitives.add(particles);
  // Only requested frames render: the particles start because they ask for frames while the field loads.
  for (let frame = 0; frame < 300 && particles.stepCount === 0; frame++) {
    scene.requestRender();
    viewer.render();
    await wait(10);
  }
  const started = particles.stepCount > 0;
  const stepsWithoutAsking = [];
  const requested = [];
  for (const options of [{}, { speedFactor: 0 }, { speedFactor: 1800, requestRenderWhileAnimating: false }]) {
    particles.setOptions(options);
    scene.requestRender();
    viewer.render();
    const before = particles.stepCount;
    // Five frames nobody else asks for: they render only if the particles asked.
    for (let k = 0; k < 5; k++) {
      wallMs += 1000 / 30;
      viewer.render();
    }
    requested.push(scene._renderRequested === true);
    stepsWithoutAsking.push(particles.stepCount - before);
  }
  scene.primitives.remove(particles);
  field.destroy();
  viewer.destroy();
  return { started, requested, stepsWithoutAsking };
}

/**
 * The frames while u and v are at different time steps (each keeps its last pair until its next one is in, so at a
 * time step's change one may be a frame or more ahead): here v is held a pair ahead of u for three frames in which
 * the wall clock runs. Returns the canvas before (a frame that did not step), whether each held frame showed
 * exactly that, the steps taken while held and after.
 */
export async function runPairSwitch({ manifestUrl }) {
  const { viewer, field } = await makeViewer(
    manifestUrl,
    { longitude: 117.5, latitude: 20, height: 9.0e6 },
    "2017-08-23T04:00:00Z",
  );
  let wallMs = 0;
  const particles = new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 256, wallClockMs: () => wallMs });
  viewer.scene.primitives.add(particles);
  await start(viewer, particles);
  for (let k = 0; k < 3; k++) {
    wallMs += 1000 / 30;
    viewer.render();
  }
  // A frame without wall-clock time: no step, the particles where they are.
  viewer.render();
  const before = readCanvas(viewer);
  const lit = before.filter((value, i) => i % 4 !== 3 && value > 0).length;
  const getVolumeTextures = field.getVolumeTextures.bind(field);
  field.getVolumeTextures = (view, variable, time) => {
    const textures = getVolumeTextures(view, variable, time);
    if (variable !== "v" || textures === undefined) return textures;
    return { ...textures, timeIndex0: textures.timeIndex0 + 1, timeIndex1: textures.timeIndex1 + 1 };
  };
  const heldSteps = particles.stepCount;
  const heldFramesSame = [];
  for (let k = 0; k < 3; k++) {
    wallMs += 1000 / 30;
    viewer.render();
    const now = readCanvas(viewer);
    heldFramesSame.push(now.every((value, i) => value === before[i]));
  }
  const stepsWhileHeld = particles.stepCount - heldSteps;
  field.getVolumeTextures = getVolumeTextures;
  const afterSteps = particles.stepCount;
  for (let k = 0; k < 3; k++) {
    wallMs += 1000 / 30;
    viewer.render();
  }
  const stepsAfter = particles.stepCount - afterSteps;
  viewer.scene.primitives.remove(particles);
  field.destroy();
  viewer.destroy();
  return { lit, heldFramesSame, stepsWhileHeld, stepsAfter };
}
