// Browser side of the live-scene reliability tests (issue 9): tiles that fail in every way a network and a
// server can fail them, a lost WebGL context, clocks outside the data's times or running backwards, and a soak
// run. Each function builds its own small viewer over the sample typhoon's tiles and reports what happened.
/* global Cesium, CesiumTyphoon */
import { createOfflineViewer, setView } from "/examples/shared/offline-viewer.js";
import { countGlObjects } from "/test/render/particles/lifecycle-page.js";

const CAMERA = { longitude: 114, latitude: 14, height: 700000, pitch: -35 };

function nextFrame(ms = 20) {
  return new Promise((resolve) => setTimeout(resolve, ms));
}

/** A viewer that records unhandled rejections, page errors and Cesium render errors. */
function makeViewer(width, height) {
  const container = document.getElementById("viewer");
  container.style.width = `${width}px`;
  container.style.height = `${height}px`;
  const viewer = createOfflineViewer(container, {
    useDefaultRenderLoop: false,
    animation: false,
    timeline: false,
    msaaSamples: 1,
    contextOptions: { webgl: { preserveDrawingBuffer: true } },
  });
  const trouble = { unhandledRejections: [], renderErrors: [] };
  window.addEventListener("unhandledrejection", (event) => trouble.unhandledRejections.push(String(event.reason)));
  viewer.scene.renderError.addEventListener((_scene, error) =>
    trouble.renderErrors.push(String(error?.stack ?? error)),
  );
  viewer.clock.shouldAnimate = false;
  // Images taken at different clock times are compared: no sun-dependent shading, no stars turning with the clock.
  viewer.scene.globe.showGroundAtmosphere = false;
  viewer.scene.globe.dynamicAtmosphereLighting = false;
  viewer.scene.skyAtmosphere.show = false;
  viewer.scene.skyBox.show = false;
  viewer.scene.sun.show = false;
  viewer.scene.moon.show = false;
  setView(viewer, CAMERA);
  return { viewer, trouble };
}

const at = (iso) => Cesium.JulianDate.fromIso8601(iso);

function pixels(viewer) {
  viewer.render();
  const canvas = viewer.scene.canvas;
  const read = document.createElement("canvas");
  read.width = canvas.width;
  read.height = canvas.height;
  const context = read.getContext("2d", { willReadFrequently: true });
  context.drawImage(canvas, 0, 0);
  return context.getImageData(0, 0, read.width, read.height).data;
}

/** Largest channel difference between two images, and how many pixels differ by more than 8. */
function compare(a, b) {
  let largest = 0;
  let differing = 0;
  for (let i = 0; i < a.length; i += 4) {
    const d = Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]), Math.abs(a[i + 2] - b[i + 2]));
    largest = Math.max(largest, d);
    if (d > 8) differing++;
  }
  return { largest, differing };
}

/**
 * Renders a frame every `waitMs` until `condition` holds. The wait matters: SwiftShader draws in the GPU process
 * behind the page, and hundreds of frames queued without a wait make the next read-back wait for all of them.
 */
async function renderUntil(viewer, condition, frames = 300, waitMs = 20) {
  for (let frame = 0; frame < frames && !condition(); frame++) {
    viewer.render();
    await nextFrame(waitMs);
  }
  return condition();
}

/** A tiny valid PNG of the wrong size (2 × 2 RGBA): the decoder must refuse it. */
async function wrongSizePng() {
  const canvas = document.createElement("canvas");
  canvas.width = 2;
  canvas.height = 2;
  const blob = await new Promise((resolve) => canvas.toBlob(resolve, "image/png"));
  return new Uint8Array(await blob.arrayBuffer());
}

/**
 * Time index 2 fails for every variable, each in its own way (404, corrupted bytes, a PNG of the wrong size, a
 * connection that hangs past the timeout); time index 1 of `speed` drops the connection twice and then arrives.
 */
export async function runTileFailures({ manifestUrl }) {
  const { viewer, trouble } = makeViewer(160, 120);
  const wrongSize = await wrongSizePng();
  const requests = {};
  const faultyFetch = async (url, init) => {
    const match = /\/(\w+)\/(\d+)\/\d+\/\d+_\d+\.png$/.exec(url);
    const key = match ? `${match[1]}/${match[2]}` : "other";
    requests[key] = (requests[key] ?? 0) + 1;
    if (key === "speed/1" && requests[key] <= 2) throw new TypeError("Failed to fetch (connection dropped)");
    if (match?.[2] === "2") {
      const variable = match[1];
      if (variable === "speed") return new Response("not found", { status: 404 });
      if (variable === "u") return new Response(new Uint8Array(512).fill(0x42), { status: 200 });
      if (variable === "v") return new Response(wrongSize, { status: 200 });
      // w: a connection that never delivers; the loader's timeout aborts it.
      return new Promise((_resolve, reject) =>
        init?.signal?.addEventListener("abort", () => reject(new DOMException("aborted", "AbortError"))),
      );
    }
    return fetch(url, init);
  };
  const options = { tileTimeoutMs: 300, tileRetryDelayMs: 20 };
  const faulty = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl, { ...options, fetch: faultyFetch });
  const reports = [];
  faulty.errorEvent.addEventListener((error) => reports.push(error));
  const volume = new CesiumTyphoon.TyphoonVolumePrimitive({ field: faulty, valueRange: [0, 40] });
  // verticalMotion: the particles read w too, so every variable's tiles are requested.
  const particles = new CesiumTyphoon.WindParticlePrimitive({
    field: faulty,
    particleCount: 256,
    speedFactor: 0,
    verticalMotion: true,
  });
  viewer.scene.primitives.add(volume);
  viewer.scene.primitives.add(particles);
  const showing = () => faulty.getVolumeTextures(viewer.scene.frameState, "speed", viewer.clock.currentTime);

  const phases = {};
  let phaseStart = performance.now();
  const phase = (name) => {
    phases[name] = Math.round(performance.now() - phaseStart);
    phaseStart = performance.now();
  };
  viewer.clock.currentTime = at("2017-08-23T01:30:00Z");
  const firstPair = await renderUntil(viewer, () => showing() !== undefined && particles.stepCount > 0);
  phase("firstPair");
  const reportsAboutRecovered = reports.filter((r) => r.url.includes("/speed/1/")).length;
  const speedOneRequests = requests["speed/1"];

  // Into the failing step: 4 tries per tile, 20 + 40 + 80 ms apart, the hung one 300 ms per try.
  viewer.clock.currentTime = at("2017-08-23T04:30:00Z");
  const stepsBefore = particles.stepCount;
  const start = performance.now();
  await renderUntil(viewer, () => reports.length >= 4 || performance.now() - start > 20000, 400, 100);
  phase("failures");
  particles.show = false;
  for (let i = 0; i < 3; i++) viewer.render();
  const faultyImage = pixels(viewer);
  const shownTimes = showing() && [showing().timeIndex0, showing().timeIndex1, showing().weight];

  // The same view from a clean field at 03:00, where the last good step (index 1) is shown alone.
  viewer.scene.primitives.remove(volume);
  viewer.scene.primitives.remove(particles);
  const clean = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl);
  const cleanVolume = new CesiumTyphoon.TyphoonVolumePrimitive({ field: clean, valueRange: [0, 40] });
  viewer.scene.primitives.add(cleanVolume);
  viewer.clock.currentTime = at("2017-08-23T03:00:00Z");
  await renderUntil(
    viewer,
    () => clean.getVolumeTextures(viewer.scene.frameState, "speed", viewer.clock.currentTime) !== undefined,
  );
  for (let i = 0; i < 3; i++) viewer.render();
  const cleanImage = pixels(viewer);
  phase("clean");
  const result = {
    phases,
    firstPair,
    reportsAboutRecovered,
    speedOneRequests,
    reports: reports.map((r) => ({
      kind: r.kind,
      url: r.url.replace(/^.*\/tiles\//, ""),
      attempts: r.attempts,
      message: r.message,
    })),
    shownTimes,
    particlesKeptStepping: particles.stepCount >= stepsBefore,
    difference: compare(faultyImage, cleanImage),
    trouble,
    glError: viewer.scene.context._gl.getError(),
  };
  faulty.destroy();
  clean.destroy();
  viewer.destroy();
  return result;
}

/** Volume and particles draw; then the context is lost and the viewer keeps rendering. */
export async function runContextLoss({ manifestUrl }) {
  const { viewer, trouble } = makeViewer(160, 120);
  viewer.clock.currentTime = at("2017-08-23T01:30:00Z");
  const field = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl);
  const reports = [];
  field.errorEvent.addEventListener((error) => reports.push(error));
  const volume = new CesiumTyphoon.TyphoonVolumePrimitive({ field, valueRange: [0, 40] });
  const particles = new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 256 });
  viewer.scene.primitives.add(volume);
  viewer.scene.primitives.add(particles);
  const drawing = await renderUntil(
    viewer,
    () =>
      particles.stepCount > 0 &&
      field.getVolumeTextures(viewer.scene.frameState, "speed", viewer.clock.currentTime) !== undefined,
  );
  const lose = viewer.scene.context._gl.getExtension("WEBGL_lose_context");
  lose.loseContext();
  await nextFrame(50);
  const thrown = [];
  let lastSteps = particles.stepCount;
  let stepsAfterLoss = 0;
  for (let i = 0; i < 20; i++) {
    viewer.clock.currentTime = Cesium.JulianDate.addSeconds(viewer.clock.currentTime, 60, new Cesium.JulianDate());
    try {
      // Our update() alone, as Cesium would call it: it must neither throw nor push commands.
      const frameState = viewer.scene.frameState;
      frameState.commandList.length = 0;
      volume.update(frameState);
      particles.update(frameState);
      if (frameState.commandList.length > 0) thrown.push(`pushed ${frameState.commandList.length} commands`);
      viewer.render();
    } catch (error) {
      thrown.push(String(error?.stack ?? error));
    }
    stepsAfterLoss += particles.stepCount - lastSteps;
    lastSteps = particles.stepCount;
  }
  const result = {
    drawing,
    contextLost: viewer.scene.context._gl.isContextLost(),
    reports: reports.map((r) => ({ kind: r.kind, primitive: r.primitive, message: r.message })),
    thrown,
    stepsAfterLoss,
    ourRenderErrors: trouble.renderErrors.filter((e) => e.includes("cesium-typhoon")),
    unhandledRejections: trouble.unhandledRejections,
  };
  return result;
}

/**
 * The clock before the first and after the last step, with the field's timeMode "clamp" and "hide", a clock
 * running backwards and a jump across the whole time range.
 */
export async function runTimeEdges({ manifestUrl }) {
  const { viewer, trouble } = makeViewer(160, 120);
  const out = {};
  for (const timeMode of ["clamp", "hide"]) {
    const field = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl, { timeMode });
    const volume = new CesiumTyphoon.TyphoonVolumePrimitive({ field, valueRange: [0, 40] });
    viewer.scene.primitives.add(volume);
    const ready = (iso) => async () => {
      viewer.clock.currentTime = at(iso);
      await renderUntil(
        viewer,
        () => field.getVolumeTextures(viewer.scene.frameState, "speed", at(iso)) !== undefined,
        200,
      );
      for (let i = 0; i < 3; i++) viewer.render();
      return pixels(viewer);
    };
    const first = await ready("2017-08-23T00:00:00Z")();
    const last = await ready("2017-08-23T06:00:00Z")();
    const before = await ready("2017-08-22T12:00:00Z")();
    const after = await ready("2017-08-24T00:00:00Z")();
    volume.show = false;
    const bare = pixels(viewer);
    volume.show = true;
    out[timeMode] = {
      beforeVsFirst: compare(before, first),
      afterVsLast: compare(after, last),
      beforeVsBare: compare(before, bare),
      afterVsBare: compare(after, bare),
      firstVsBare: compare(first, bare),
    };
    viewer.scene.primitives.remove(volume);
    field.destroy();
  }
  // Backwards and a jump, with particles: no error, and the particles keep stepping and alive.
  const field = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl);
  const particles = new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 256 });
  viewer.scene.primitives.add(particles);
  viewer.clock.currentTime = at("2017-08-23T05:00:00Z");
  await renderUntil(viewer, () => particles.stepCount > 0);
  const steps = [];
  for (let k = 1; k <= 10; k++) {
    viewer.clock.currentTime = at("2017-08-23T05:00:00Z");
    viewer.clock.currentTime = Cesium.JulianDate.addSeconds(
      viewer.clock.currentTime,
      -600 * k,
      new Cesium.JulianDate(),
    );
    viewer.render();
    steps.push(particles.stepCount);
  }
  viewer.clock.currentTime = at("2017-08-22T00:00:00Z");
  viewer.render();
  viewer.clock.currentTime = at("2017-08-25T00:00:00Z");
  viewer.render();
  viewer.render();
  const snapshot = particles.readParticles();
  let alive = 0;
  for (let i = 0; i < snapshot.count; i++) alive += snapshot.state[4 * i + 3] === 1 ? 1 : 0;
  out.backwards = { steps, aliveAfterJump: alive, count: snapshot.count };
  out.trouble = trouble;
  out.glError = viewer.scene.context._gl.getError();
  field.destroy();
  viewer.destroy();
  return out;
}

/**
 * Sets up `window.soak`: the sample scene animating, `soak.run(frames)` at a time, while the clock is scrubbed back and forth and jumps, options
 * change every `changeEvery` frames and both primitives are destroyed and made again every `remakeEvery`. Samples
 * the JS heap, the live WebGL objects and the field's resident bytes every `sampleEvery` frames. The canvas is
 * small and rays are short (48 samples): the soak is about resources over time, not about the picture.
 */
export async function startSoak({ manifestUrl, sampleEvery, changeEvery, remakeEvery }) {
  const { viewer, trouble } = makeViewer(64, 48);
  // The soak is about the library's resources: the globe's imagery would only add its own cost and churn.
  viewer.scene.globe.show = false;
  const gl = viewer.scene.context._gl;
  const pixel = new Uint8Array(4);
  const counter = countGlObjects(gl);
  let wallMs = 0;
  const make = (field) => {
    const volume = new CesiumTyphoon.TyphoonVolumePrimitive({ field, valueRange: [0, 40], maximumSamples: 48 });
    const particles = new CesiumTyphoon.WindParticlePrimitive({
      field,
      particleCount: 512,
      wallClockMs: () => wallMs,
    });
    viewer.scene.primitives.add(volume);
    viewer.scene.primitives.add(particles);
    return { volume, particles };
  };
  const modes = ["hybrid", "trilinear", "nearest", "trilinear-manual"];
  // Option set k: 12 sets go through every interpolation × edges × fusion variant once.
  const change = (layers, k) => {
    layers.volume.interpolation = modes[k % modes.length];
    layers.volume.edges = { enabled: k % 2 === 1 };
    layers.volume.fusion = k % 3 !== 2;
    layers.particles.setOptions({ trailLength: 8 + (k % 3) * 4, smoothTrails: k % 2 === 0 });
  };
  const tearDown = (layers, field) => {
    viewer.scene.primitives.remove(layers.volume);
    viewer.scene.primitives.remove(layers.particles);
    field.destroy();
    viewer.render();
  };
  // Warm-up: one field and pair of primitives through every variant, then destroyed. What stays is Cesium's own
  // (objects it makes once, when a scene first has such commands); the last destroy() must come back to it.
  {
    const field = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl);
    viewer.clock.currentTime = at(field.times[1]);
    const layers = make(field);
    for (let frame = 0; frame < 300 && layers.particles.stepCount < 2; frame++) {
      wallMs += 1000 / 30;
      viewer.render();
      await nextFrame(10);
    }
    for (let k = 0; k < 12; k++) {
      change(layers, k);
      for (let frame = 0; frame < 2; frame++) {
        wallMs += 1000 / 30;
        viewer.render();
      }
    }
    tearDown(layers, field);
  }
  const liveBefore = counter.live();
  const field = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl);
  const start = at(field.times[0]);
  const spanS = Cesium.JulianDate.secondsDifference(at(field.times[field.times.length - 1]), start);
  let layers = make(field);
  const samples = [];
  let frame = 0;
  let renderMs = 0;
  /** Runs the next `count` frames (the Node side calls it in chunks, each well within the protocol's timeout). */
  const run = async (count) => {
    const t0 = performance.now();
    for (const end = frame + count; frame < end; frame++) {
      // Scrubbed back and forth over the whole range, with a jump every 97 frames.
      const phase = frame % 97 === 0 ? (frame * 0.618) % 1 : 0.5 + 0.5 * Math.sin(frame / 150);
      viewer.clock.currentTime = Cesium.JulianDate.addSeconds(
        start,
        phase * spanS * 1.2 - 0.1 * spanS,
        new Cesium.JulianDate(),
      );
      wallMs += 1000 / 30;
      if (frame % changeEvery === Math.floor(changeEvery / 2)) change(layers, Math.floor(frame / changeEvery));
      if (frame % remakeEvery === remakeEvery - 1) {
        viewer.scene.primitives.remove(layers.volume);
        viewer.scene.primitives.remove(layers.particles);
        layers = make(field);
      }
      viewer.render();
      // Wait for the GPU every 10 frames (a one-pixel read), so that the frame time is the GPU's and no backlog
      // of queued frames builds up behind the page.
      if (frame % 10 === 9) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      if (frame % sampleEvery === sampleEvery - 1) {
        await nextFrame(0);
        samples.push({
          frame: frame + 1,
          elapsedMs: renderMs + performance.now() - t0,
          heapBytes: performance.memory?.usedJSHeapSize ?? null,
          live: counter.live(),
          field: field.residentBytes,
        });
      }
    }
    renderMs += performance.now() - t0;
    return frame;
  };
  /** Tears down, checks what is left, and returns the run's figures. */
  const finish = () => {
    const msPerFrame = renderMs / frame;
    tearDown(layers, field);
    const result = {
      frames: frame,
      msPerFrame,
      samples,
      liveBefore,
      liveAfter: counter.live(),
      trouble,
      glError: gl.getError(),
    };
    viewer.destroy();
    return result;
  };
  window.soak = { run, finish };
}
