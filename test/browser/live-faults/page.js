// Browser side of the live-scene fault tests (issue 9): tiles that fail in every way a network and a server can
// fail them, a lost WebGL context, clocks outside the data's times or running backwards. Each function builds its
// own small viewer over the sample typhoon's tiles and reports what happened.
/* global Cesium, CesiumTyphoon */
import { canvasPixels, renderUntilGlobeLoaded, steadyViewer, wait } from "/test/support/page/viewer.js";

const CAMERA = { longitude: 114, latitude: 14, height: 700000, pitch: -35 };

const at = (iso) => Cesium.JulianDate.fromIso8601(iso);

/** A viewer over the sample domain whose picture does not follow the clock, recording what goes wrong. */
const makeViewer = (width, height) => steadyViewer(width, height, CAMERA);

/**
 * Renders until the globe's imagery is all in, then reads the canvas back: two pictures of the same state compare
 * equal only once neither is still refining, however long that takes on this machine.
 */
async function pixels(viewer) {
  await renderUntilGlobeLoaded(viewer);
  return canvasPixels(viewer);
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
    await wait(waitMs);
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
 * A response from memory whose bytes are there at once: the loader's per-try timeout (a timer, a task) can never
 * fire before it, however slow the machine, because every step from the fetch call to the bytes is a microtask.
 */
function inMemory(status, bytes = new Uint8Array(0)) {
  return {
    ok: status >= 200 && status < 300,
    status,
    statusText: status === 200 ? "OK" : "Not Found",
    arrayBuffer: async () => bytes.slice().buffer,
  };
}

/**
 * Time index 2 fails for every variable, each in its own way (404, corrupted bytes, a PNG of the wrong size, a
 * connection that hangs past the timeout); time index 1 of `speed` drops the connection twice and then arrives.
 * The good tiles (`tilePaths`: every tile but the hung one, relative to the manifest, fetched before the fields
 * exist) and the broken ones come from memory, so no good tile races the loader's 300 ms timeout; only the hung
 * tile goes to the network, where the test server holds it unanswered until the timeout aborts it.
 */
export async function runTileFailures({ manifestUrl, tilePaths }) {
  const { viewer, trouble } = makeViewer(160, 120);
  const wrongSize = await wrongSizePng();
  const good = new Map();
  const base = new URL(manifestUrl, location.href);
  for (const tilePath of tilePaths) {
    const url = new URL(tilePath, base).href;
    const response = await fetch(url);
    if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
    good.set(url, new Uint8Array(await response.arrayBuffer()));
  }
  const TILE = /\/(\w+)\/(\d+)\/\d+\/\d+_\d+\.png$/;
  // The manifest goes over the network (the field fetches it once, with no timeout); a tile comes from memory.
  const fromMemory = async (url, init) => {
    if (!TILE.test(url)) return fetch(url, init);
    const bytes = good.get(new URL(url, location.href).href);
    if (!bytes) throw new Error(`${url} is not among the tiles fetched before the test`);
    return inMemory(200, bytes);
  };
  const requests = {};
  const faultyFetch = async (url, init) => {
    const match = TILE.exec(url);
    const key = match ? `${match[1]}/${match[2]}` : "other";
    requests[key] = (requests[key] ?? 0) + 1;
    if (key === "speed/1" && requests[key] <= 2) throw new TypeError("Failed to fetch (connection dropped)");
    if (match?.[2] === "2") {
      const variable = match[1];
      if (variable === "speed") return inMemory(404);
      if (variable === "u") return inMemory(200, new Uint8Array(512).fill(0x42));
      if (variable === "v") return inMemory(200, wrongSize);
      // w: the test server holds the request unanswered; the loader's timeout aborts it.
      return fetch(url, init);
    }
    return fromMemory(url, init);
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

  // Into the failing step: 4 tries per tile, 20 + 40 + 80 ms apart, the hung one 300 ms per try; however long that
  // takes here (a test that never gets its reports is ended by jest's timeout). The reports are taken now: a tile
  // that failed is asked for again after the loader's 30 s cooldown, which a slow machine may reach later on.
  viewer.clock.currentTime = at("2017-08-23T04:30:00Z");
  const stepsBefore = particles.stepCount;
  await renderUntil(viewer, () => reports.length >= 4, Infinity, 100);
  const failureReports = [...reports];
  phase("failures");
  particles.show = false;
  for (let i = 0; i < 3; i++) viewer.render();
  const faultyImage = await pixels(viewer);
  const shownTimes = showing() && [showing().timeIndex0, showing().timeIndex1, showing().weight];

  // The same view from a clean field at 03:00, where the last good step (index 1) is shown alone.
  viewer.scene.primitives.remove(volume);
  viewer.scene.primitives.remove(particles);
  const clean = await CesiumTyphoon.TyphoonField.fromUrl(manifestUrl, { fetch: fromMemory });
  const cleanVolume = new CesiumTyphoon.TyphoonVolumePrimitive({ field: clean, valueRange: [0, 40] });
  viewer.scene.primitives.add(cleanVolume);
  viewer.clock.currentTime = at("2017-08-23T03:00:00Z");
  const cleanShown = await renderUntil(
    viewer,
    () => clean.getVolumeTextures(viewer.scene.frameState, "speed", viewer.clock.currentTime) !== undefined,
  );
  for (let i = 0; i < 3; i++) viewer.render();
  const cleanImage = await pixels(viewer);
  phase("clean");
  const result = {
    phases,
    firstPair,
    reportsAboutRecovered,
    speedOneRequests,
    reports: failureReports.map((r) => ({
      kind: r.kind,
      url: r.url.replace(/^.*\/tiles\//, ""),
      attempts: r.attempts,
      message: r.message,
    })),
    shownTimes,
    cleanShown,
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
  const lost = new Promise((resolve) =>
    viewer.scene.canvas.addEventListener("webglcontextlost", resolve, { once: true }),
  );
  lose.loseContext();
  await lost;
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
    const bare = await pixels(viewer);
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
