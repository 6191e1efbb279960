// Browser side of the package test, shared by the bundled (ESM) page and the script-tag (UMD) page: renders the
// scene a page builds deterministically (useDefaultRenderLoop: false, a fake wall clock that advances 1/30 s per
// frame only in the counted frames, a fixed seed) and returns the fused image plus one with each primitive
// hidden, so the test can tell that both draw. Needs no import: each page passes in how it builds the scene.

/**
 * The Viewer options of both pages: driven by hand, no widgets that animate, the canvas read back as drawn (no MSAA,
 * the drawing buffer kept). A fresh object each call: Cesium writes its defaults into the WebGL options.
 */
export function stillViewerOptions() {
  return {
    useDefaultRenderLoop: false,
    animation: false,
    timeline: false,
    msaaSamples: 1,
    contextOptions: { webgl: { preserveDrawingBuffer: true } },
  };
}

/**
 * @typedef {{ viewer: any, field: any, volume: any, particles: any }} BuiltScene
 * @param {{ width: number, height: number, frames: number }} spec
 * @param {(container: HTMLElement, wallClockMs: () => number) => Promise<BuiltScene>} build
 */
export async function renderStill(spec, build) {
  /** @type {string[]} */
  const errors = [];
  const container = document.getElementById("viewer");
  container.style.width = `${spec.width}px`;
  container.style.height = `${spec.height}px`;
  let wallMs = 0;
  const { viewer, field, volume, particles } = await build(container, () => wallMs);
  window.viewer = viewer;
  viewer.scene.renderError.addEventListener((_scene, error) => errors.push(`render error: ${error?.stack ?? error}`));
  field.errorEvent.addEventListener((error) => errors.push(`field error: ${error.message}`));
  const gl = viewer.scene.context._gl;
  const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
  const frame = () => {
    phaseFrames++;
    viewer.resize();
    viewer.render();
    for (let error = gl.getError(); error !== gl.NO_ERROR; error = gl.getError()) {
      errors.push(`WebGL error 0x${error.toString(16)}`);
    }
  };
  const capture = () => viewer.scene.canvas.toDataURL("image/png");
  /** Frames rendered and milliseconds spent in each phase, for the test's timing log. */
  const phases = {};
  let phaseStart = performance.now();
  let phaseFrames = 0;
  const endPhase = (name) => {
    phases[name] = { frames: phaseFrames, ms: Math.round(performance.now() - phaseStart) };
    phaseStart = performance.now();
    phaseFrames = 0;
  };

  // The volume's first textures (tiles stream in over frames), then the globe until no tile is left to load.
  for (
    let tries = 0;
    field.getVolumeTextures(viewer.scene.frameState, volume.variable, viewer.clock.currentTime) === undefined;
    tries++
  ) {
    if (tries >= 300) throw new Error("the volume's textures did not arrive within 300 frames");
    frame();
    await sleep(20);
  }
  endPhase("volume");
  // The globe's tiles load with both primitives hidden: a software-rendered frame is then far cheaper.
  volume.show = false;
  particles.show = false;
  for (let settled = 0, tries = 0; settled < 3; tries++) {
    if (tries >= 200) throw new Error("globe tiles still loading after 200 frames");
    frame();
    settled = viewer.scene.globe.tilesLoaded ? settled + 1 : 0;
    await sleep(30);
  }
  endPhase("globe");
  volume.show = true;
  particles.show = true;
  // The particles' first (spawning) step, then the counted frames.
  for (let tries = 0; particles.stepCount === 0; tries++) {
    if (tries >= 300) throw new Error("the particles never started");
    frame();
    await sleep(20);
  }
  endPhase("particles");
  for (let i = 0; i < spec.frames; i++) {
    wallMs += 1000 / 30;
    frame();
  }
  const fused = capture();
  endPhase("counted");
  const stepCount = particles.stepCount;

  // The same frame with each primitive hidden (the wall clock stands still, so the particles do not move).
  particles.show = false;
  frame();
  const volumeOnly = capture();
  particles.show = true;
  volume.show = false;
  frame();
  const particlesOnly = capture();
  volume.show = true;
  endPhase("hidden");
  return { fused, volumeOnly, particlesOnly, stepCount, errors, phases };
}

/** Rethrows with message and stack: Cesium's minified errors reach puppeteer as a bare class name. */
export async function reportErrors(run) {
  try {
    return await run();
  } catch (error) {
    throw new Error(`${error?.name}: ${error?.message}\n${error?.stack ?? ""}`);
  }
}
