// Scene setup of the particle golden images (scene.json "setup"): the sample typhoon's tile set written by
// particles.test.js, and a WindParticlePrimitive with a fixed seed and a fake wall clock that advances 1/30 s
// per rendered frame only in the case's frames, so every run simulates exactly the same steps.
/** @param {any} viewer @param {any} CesiumTyphoon @param {Record<string, any>} options */
export async function setup(viewer, CesiumTyphoon, options) {
  const field = await CesiumTyphoon.TyphoonField.fromUrl(options.manifestUrl);
  let wallMs = 0;
  const particles = new CesiumTyphoon.WindParticlePrimitive({
    field,
    wallClockMs: () => wallMs,
    ...options.particles,
  });
  viewer.scene.primitives.add(particles);
  window.particles = particles;
  return {
    // Hidden particles ask the field for nothing, so there is nothing to wait for.
    field: particles.show ? field : undefined,
    report: () => ({ drawnPointStride: particles.drawnPointStride }),
    async beforeFrame(frame) {
      // The first frame waits for the field's textures and the particles' first (spawning) step.
      const waiting = frame === 0 && particles.show;
      for (let tries = 0; waiting && particles.stepCount === 0 && tries < 300; tries++) {
        viewer.render();
        await new Promise((resolve) => setTimeout(resolve, 20));
      }
      if (particles.show && particles.stepCount === 0) throw new Error("the particles never started");
      wallMs += 1000 / 30;
    },
  };
}
