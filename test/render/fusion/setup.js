// Scene setup of the fusion golden images (scene.json "setup"): the sample typhoon's volume and particles over
// one field, fused through the default group of the scene, with a fixed seed and a fake wall clock that
// advances 1/30 s per rendered frame only in the case's frames, so every run simulates the same steps.
// scene.json passes { manifest, volume: { ...options }, particles: { ...options } }.
import { waitForVolume } from "/test/support/page/viewer.js";

/** @param {any} viewer @param {any} CesiumTyphoon @param {Record<string, any>} options */
export async function setup(viewer, CesiumTyphoon, options) {
  const field = await CesiumTyphoon.TyphoonField.fromUrl(options.manifest);
  let wallMs = 0;
  const volume = new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...options.volume });
  const particles = new CesiumTyphoon.WindParticlePrimitive({ field, wallClockMs: () => wallMs, ...options.particles });
  viewer.scene.primitives.add(volume);
  viewer.scene.primitives.add(particles);
  await waitForVolume(viewer, field, volume.variable);
  return {
    field,
    async beforeFrame(frame) {
      if (!particles.show) return;
      for (let tries = 0; frame === 0 && particles.stepCount === 0 && tries < 300; tries++) {
        viewer.render();
        await new Promise((resolve) => setTimeout(resolve, 20));
      }
      if (particles.stepCount === 0) throw new Error("the particles never started");
      wallMs += 1000 / 30;
    },
  };
}
