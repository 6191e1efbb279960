// Browser side of the soak run (test/browser/soak/ in CI, `npm run soak` for the long run): the sample scene
// animating for thousands of frames while the clock is scrubbed, options change and the primitives are made anew,
// with the JS heap, the live WebGL objects and the field's memory sampled as it goes.
/* global Cesium, CesiumTyphoon */
import { countGlObjects } from "/test/support/page/gl-objects.js";
import { steadyViewer, wait } from "/test/support/page/viewer.js";

const CAMERA = { longitude: 114, latitude: 14, height: 700000, pitch: -35 };

const at = (iso) => Cesium.JulianDate.fromIso8601(iso);

/**
 * Sets up `window.soak`: the sample scene animating, `soak.run(frames)` at a time, while the clock is scrubbed back
 * and forth and jumps, options change every `changeEvery` frames and both primitives are destroyed and made again
 * every `remakeEvery`. Samples the JS heap, the live WebGL objects and the field's resident bytes every
 * `sampleEvery` frames. The canvas is small and rays are short (48 samples): the soak is about resources over time,
 * not about the picture.
 */
export async function startSoak({ manifestUrl, sampleEvery, changeEvery, remakeEvery }) {
  const { viewer, trouble } = steadyViewer(64, 48, CAMERA);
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
      await wait(10);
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
        await wait(0);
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
