// Browser side of the baseline benchmark (loaded in test/bench/baseline-particles/page.html): cesium-wind-layer's
// WindLayer against our WindParticlePrimitive in one viewer, one Cesium. runCosts times frames of both on the sample
// typhoon; runTracking reads back where one library's particles go in an analytic flow.
// cesium-wind-layer keeps its particles in internal textures (particleSystem.computing.particlesTextures, lon/lat
// degrees in .rg) and ties its step to the zoom and the frame rate; both are reached through those internals,
// read from its dist/index.mjs (0.10.1).
import * as Cesium from "cesium";
import * as CesiumTyphoon from "cesium-typhoon";
import { WindLayer } from "cesium-wind-layer";
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, readCanvas } from "/test/support/page/viewer.js";
import { createFrameTimer, median, rendererName } from "/test/bench/shared/frame-timer.js";

// The shared helpers above were written for the UMD build and read the global Cesium.
globalThis.Cesium = Cesium;

/**
 * Our settings for the costs: the library's integrator (rk4) and the shortest trail (1 stored point: the head and
 * one segment), nearest to the wind layer's one quad per particle.
 */
const OURS = { integrator: "rk4", trailLength: 1, widthPx: 1.5, headLengthPx: 3, levels: [0] };
/** The tracking runs compare steps: ours with rk2, the midpoint rule that the wind layer uses. */
const TRACKING_INTEGRATOR = "rk2";

/** One level of the field at one time step as cesium-wind-layer takes it; rows run south to north, as ours. */
async function windData(field, timeIndex, level) {
  const { longitude, latitude } = field.grid;
  const n = longitude.count * latitude.count;
  const component = async (name) => {
    const array = (await field.loadVolume(name, timeIndex)).slice(level * n, (level + 1) * n);
    if (array.some(Number.isNaN)) throw new Error(`baseline: ${name} has missing values on level ${level}`);
    return { array, min: array.reduce((a, b) => Math.min(a, b)), max: array.reduce((a, b) => Math.max(a, b)) };
  };
  return {
    u: await component("u"),
    v: await component("v"),
    width: longitude.count,
    height: latitude.count,
    // Its shader maps west/east and south/north onto the first and last grid points (interval = span / (n - 1)).
    bounds: {
      west: longitude.start,
      south: latitude.start,
      east: longitude.start + (longitude.count - 1) * longitude.step,
      north: latitude.start + (latitude.count - 1) * latitude.step,
    },
  };
}

/**
 * A WindLayer whose frames each advance `dtS` simulated seconds, drawn like our particles: quads `widthPx` wide at
 * the bright end and reaching `headLengthPx` past the particle, at `heightM`.
 * Its calculateSpeed shader steps 0.5 · (pixelSize + 50) · speedFactor · frameRateAdjustment seconds; its segment
 * shader offsets the quad's sides by pixelSize · a² and its end by pixelSize · lineLength in clip units when
 * lineWidth = { min: a, max: a } (width factor min..max times lineWidth.max), so on screen the width is
 * 2 · pixelSize · a² / w · (height / 2) pixels at clip w ≈ the camera's height above the particles.
 */
function windLayer(viewer, data, { size, dtS, widthPx, headLengthPx, heightM }, extra = {}) {
  const layer = new WindLayer(viewer, data, {
    particlesTextureSize: size,
    particleHeight: heightM,
    colors: CesiumTyphoon.PARTICLE_DEFAULTS.colorRamp.map((stop) => stop.color),
    domain: { min: 0, max: 60 },
    // Draw every particle (the default hides those at the data's minimum and maximum speed).
    displayRange: { min: -1, max: 1000 },
    ...extra,
  });
  const { pixelSize } = layer.viewerParameters;
  const w = viewer.camera.positionCartographic.height - heightM;
  const a = Math.sqrt((widthPx * w) / (pixelSize * viewer.canvas.height));
  const length = (2 * headLengthPx * w) / (pixelSize * viewer.canvas.height);
  layer.updateOptions({
    speedFactor: (2 * dtS) / (pixelSize + 50),
    lineWidth: { min: a, max: a },
    lineLength: { min: length, max: length },
  });
  return layer;
}

/** Holds the layer's next step at its nominal length: above 20 FPS it scales the step by 60 / measured FPS. */
function pinStep(layer) {
  layer.particleSystem.computing.frameRateAdjustment = 1;
}

/** Fraction of the canvas's pixels that are not black (the background): how much each library draws. */
function litFraction(viewer) {
  const image = readCanvas(viewer);
  let lit = 0;
  for (let i = 0; i < image.length; i += 4) if (image[i] + image[i + 1] + image[i + 2] > 0) lit++;
  return lit / (image.length / 4);
}

const nextTask = () => new Promise((resolve) => setTimeout(resolve, 5));

/**
 * A fetch for the field that counts its requests in flight, and `settled()`, which resolves once none is: the
 * field is destroyed only then, as destroying it aborts its requests (which the harness reports as failures).
 */
function countingFetch() {
  let inFlight = 0;
  /** @type {(() => void)[]} */
  let waiting = [];
  const settle = () => {
    if (inFlight > 0) return;
    for (const resolve of waiting) resolve();
    waiting = [];
  };
  return {
    fetch: (/** @type {any[]} */ ...args) => {
      inFlight++;
      return fetch(...args).finally(() => {
        inFlight--;
        settle();
      });
    },
    settled: () =>
      new Promise((resolve) => {
        waiting.push(resolve);
        settle();
      }),
  };
}

/**
 * Frame times of our configurations, theirs and the empty scene with `size²` particles, in blocks that take turns
 * so that machine noise hits all of them: per round, each shows alone for one settling frame and `framesPerBlock`
 * timed ones, the order rotating. All are built once and warmed up together.
 * `ours` names our configurations (options over OURS). Theirs reaches as far as our head; with `matchTrail` as far
 * as our head and a trail of that many points that far apart at the median wind speed (the matched-trail row).
 * @param {{ manifest: string, width: number, height: number, time: string, dtS: number, camera: any,
 *   size: number, rounds: number, framesPerBlock: number, ours: Record<string, object>,
 *   matchTrail?: { points: number, intervalS: number }, warmupSteps?: number }} spec
 */
export async function runCosts(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  setView(viewer, spec.camera);
  const gl = viewer.scene.context._gl;
  const timer = createFrameTimer(gl);
  const requests = countingFetch();
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest, { fetch: requests.fetch });
  const data = await windData(field, field.times.indexOf(spec.time), OURS.levels[0]);
  const heightM = field.grid.heights[OURS.levels[0]] * CesiumTyphoon.PARTICLE_DEFAULTS.heightExaggeration;
  const start = Cesium.JulianDate.fromIso8601(spec.time);
  viewer.clock.currentTime = start.clone();
  /** @type {Record<string, { show: boolean }>} */
  const shown = {};
  const ours = Object.entries(spec.ours).map(([name, options]) => {
    const primitive = viewer.scene.primitives.add(
      new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: spec.size * spec.size, ...OURS, ...options }),
    );
    shown[name] = primitive;
    return primitive;
  });
  const metresPerPixel = viewer.camera.getPixelSize(
    new Cesium.BoundingSphere(Cesium.Cartesian3.fromDegrees(spec.camera.longitude, spec.camera.latitude, heightM), 1),
    viewer.scene.drawingBufferWidth,
    viewer.scene.drawingBufferHeight,
  );
  const medianSpeedMps = median(data.u.array.map((u, i) => Math.hypot(u, data.v.array[i])));
  // Theirs reaches past the particle as far as our head does, and with matchTrail as far as our head and trail.
  const headLengthPx =
    OURS.headLengthPx +
    (spec.matchTrail ? (medianSpeedMps * spec.matchTrail.points * spec.matchTrail.intervalS) / metresPerPixel : 0);
  const theirs = windLayer(viewer, data, { size: spec.size, dtS: spec.dtS, ...OURS, headLengthPx, heightM });
  shown.theirs = theirs;
  let frame = 0;
  const render = () => {
    frame++;
    viewer.clock.currentTime = Cesium.JulianDate.addSeconds(start, spec.dtS * frame, new Cesium.JulianDate());
    pinStep(theirs);
    viewer.render();
  };
  // Warm-up: shaders compiled, the field's textures loaded (asynchronously) and `warmupSteps` steps of each (by
  // default 3; as many as a trail has points for the steady state, where every stored point is drawn).
  const warmupSteps = spec.warmupSteps ?? 3;
  for (let i = 0; i < 300 + warmupSteps && (ours.some((o) => o.stepCount < warmupSteps) || i < 5); i++) {
    render();
    await nextTask();
  }
  const order = [...Object.keys(shown), "empty"];
  /** @type {Record<string, number[]>} */
  const frames = Object.fromEntries(order.map((name) => [name, []]));
  /** @type {Record<string, number>} */
  const lit = {};
  for (let round = 0; round < spec.rounds; round++) {
    const shift = round % order.length;
    for (const which of [...order.slice(shift), ...order.slice(0, shift)]) {
      for (const [name, layer] of Object.entries(shown)) layer.show = name === which;
      // The field's tiles for the clock's time steps arrive between blocks (a timed frame never yields to them).
      await requests.settled();
      await nextTask();
      // A settling frame, waited for like the timed ones (SwiftShader finishes a frame in the background, and the
      // next frame's pixel read would wait for it too): ours steps 0 s on the frame it is shown again.
      await timer.time(render);
      const primitive = ours.find((o) => o === shown[which]);
      const stepsBefore = primitive?.stepCount ?? 0;
      for (let i = 0; i < spec.framesPerBlock; i++) frames[which].push((await timer.time(render)).wallMs);
      // Every timed frame of ours must have stepped (u and v at one time step), or it timed a lighter frame.
      if (primitive !== undefined && primitive.stepCount - stepsBefore !== spec.framesPerBlock) {
        throw new Error(
          `baseline: ${which} stepped ${primitive.stepCount - stepsBefore} of ${spec.framesPerBlock} timed frames`,
        );
      }
      lit[which] = litFraction(viewer);
    }
  }
  const { speedFactor, lineWidth, lineLength, particleHeight } = theirs.options;
  const result = {
    timer: timer.source,
    renderer: rendererName(gl),
    cesium: Cesium.VERSION,
    frames,
    lit,
    theirsOptions: { particlesTextureSize: spec.size, speedFactor, lineWidth, lineLength, particleHeight },
    pixelSize: theirs.viewerParameters.pixelSize,
    metresPerPixel,
    medianSpeedMps,
    theirLengthPx: headLengthPx,
  };
  for (const primitive of ours) viewer.scene.primitives.remove(primitive);
  theirs.destroy();
  result.glError = gl.getError();
  await requests.settled();
  await nextTask();
  field.destroy();
  viewer.destroy();
  return result;
}

/** Their particles' lon/lat after the last frame: postProcessingPosition (the next frame's current), .rg. */
function readTheirs(layer, context) {
  const texture = layer.particleSystem.computing.particlesTextures.postProcessingPosition;
  const framebuffer = new Cesium.Framebuffer({ context, colorTextures: [texture], destroyAttachments: false });
  const pixels = context.readPixels({ framebuffer, width: texture.width, height: texture.height });
  framebuffer.destroy();
  const lonLat = [];
  for (let i = 0; i < pixels.length; i += 4) lonLat.push(pixels[i], pixels[i + 1]);
  return lonLat;
}

/**
 * Where one library's `size²` particles are after each of `snapshots` steps of `dtS` on level 0 of an analytic
 * flow's tile set, from the same start read back first. No drops, no lifetimes, one step per frame.
 * @param {{ library: "ours" | "theirs", manifest: string, camera: object, size: number, dtS: number,
 *   snapshots: number[] }} spec
 * @returns {Promise<{ start: number[], snapshots: number[][], alive: boolean[] }>} lon, lat pairs
 */
export async function runTracking(spec) {
  const viewer = bareViewer(160, 120);
  setView(viewer, spec.camera);
  const context = viewer.scene.context;
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest, { preferFloatTextures: true });
  const start = Cesium.JulianDate.fromIso8601(field.times[0]);
  viewer.clock.currentTime = start.clone();
  const last = Math.max(...spec.snapshots);
  const out = { start: [], snapshots: [], alive: [] };
  if (spec.library === "theirs") {
    const data = await windData(field, 0, 0);
    const drawn = { size: spec.size, dtS: spec.dtS, ...OURS, heightM: 0 };
    const layer = windLayer(viewer, data, drawn, { dropRate: 0, dropRateBump: 0 });
    // The first frame moves every particle from (0, 0), outside the data, to a random place in it.
    pinStep(layer);
    viewer.render();
    out.start = readTheirs(layer, context);
    for (let k = 1; k <= last; k++) {
      pinStep(layer);
      viewer.render();
      if (spec.snapshots.includes(k)) out.snapshots.push(readTheirs(layer, context));
    }
    out.alive = out.start.filter((_, i) => i % 2 === 0).map(() => true);
    layer.destroy();
  } else {
    const particles = viewer.scene.primitives.add(
      new CesiumTyphoon.WindParticlePrimitive({
        field,
        particleCount: spec.size * spec.size,
        integrator: TRACKING_INTEGRATOR,
        speedFactor: 0,
        lifetimeRangeS: [1e9, 1e9],
        dropRatePerHour: 0,
        densityRelaxationS: 0,
        maximumStepS: 1e5,
        trailLength: 2,
        levels: [0],
      }),
    );
    for (let i = 0; i < 300 && particles.stepCount === 0; i++) {
      viewer.render();
      await nextTask();
    }
    const lonLat = (snapshot) => Array.from(snapshot.position).filter((_, i) => i % 4 < 2);
    out.start = lonLat(particles.readParticles());
    let snapshot;
    for (let k = 1; k <= last; k++) {
      viewer.clock.currentTime = Cesium.JulianDate.addSeconds(start, k * spec.dtS, new Cesium.JulianDate());
      viewer.render();
      if (!spec.snapshots.includes(k)) continue;
      snapshot = particles.readParticles();
      out.snapshots.push(lonLat(snapshot));
    }
    out.alive = Array.from(snapshot.state)
      .filter((_, i) => i % 4 === 3)
      .map((alive) => alive === 1);
    viewer.scene.primitives.remove(particles);
  }
  out.glError = context._gl.getError();
  field.destroy();
  viewer.destroy();
  return out;
}
