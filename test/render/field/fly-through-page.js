// Browser side of the fly-through: the volume and particles over a global tile set while the camera flies from the
// whole globe to the storm, across the antimeridian and back, with the field's GPU memory and the live WebGL objects
// sampled as it goes.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { countGlObjects } from "/test/support/page/gl-objects.js";
import { bareViewer, wait } from "/test/support/page/viewer.js";

/** The legs' ends: the globe, the storm (oblique), across the antimeridian, the globe again. */
const STOPS = [
  { longitude: 120, latitude: 15, height: 20_000_000, pitch: -90 },
  { longitude: 114, latitude: 12, height: 1_200_000, pitch: -40 },
  { longitude: 180, latitude: 0, height: 2_500_000, pitch: -50 },
  { longitude: 120, latitude: 15, height: 20_000_000, pitch: -90 },
];

function cameraAt(frame, frames) {
  const legs = STOPS.length - 1;
  const f = Math.min(frame / frames, 1) * legs;
  const leg = Math.min(Math.floor(f), legs - 1);
  const t = f - leg;
  const a = STOPS[leg];
  const b = STOPS[leg + 1];
  const mix = (x, y) => x + (y - x) * t;
  // Heights blend geometrically: a zoom is as many frames per halving from 20,000 km as near the storm.
  return {
    longitude: mix(a.longitude, b.longitude),
    latitude: mix(a.latitude, b.latitude),
    height: a.height * (b.height / a.height) ** t,
    pitch: mix(a.pitch, b.pitch),
  };
}

/** @param {{ manifest: string, frames: number, sampleEvery: number, budgetBytes: number }} spec */
export async function runFlyThrough(spec) {
  const viewer = bareViewer(64, 48);
  const gl = viewer.scene.context._gl;
  const counter = countGlObjects(gl);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest, {
    gpuMemoryBudgetBytes: spec.budgetBytes,
    // At this small canvas the storm needs a fine error to ask for the finest level.
    maximumScreenSpaceError: 1,
  });
  const errors = [];
  field.errorEvent.addEventListener((error) => errors.push(error.message));
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(field.times[0]);
  viewer.scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, maximumSamples: 32 }));
  viewer.scene.primitives.add(new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 256 }));
  const samples = [];
  /** The level drawn at each stop once everything the view wants there has arrived. */
  const stopLevels = [];
  let worstBytes = 0;
  const legs = STOPS.length - 1;
  const stopFrames = new Set(STOPS.map((_, k) => Math.round((k * spec.frames) / legs)));
  for (let frame = 0; frame <= spec.frames; frame++) {
    setView(viewer, cameraAt(frame, spec.frames));
    viewer.render();
    worstBytes = Math.max(worstBytes, field.residentBytes.gpu);
    // Let tiles arrive (fetch and decode resolve between frames).
    if (frame % 5 === 0) await wait(0);
    if (stopFrames.has(frame)) {
      // At a stop, wait for the field itself (not for a time): what the view wants is then on the GPU.
      for (let i = 0; i < 500 && !field.tilesLoaded; i++) {
        viewer.render();
        worstBytes = Math.max(worstBytes, field.residentBytes.gpu);
        await wait(10);
      }
      const textures = field.getVolumeTextures(viewer.scene.frameState, "speed", viewer.clock.currentTime);
      stopLevels.push({ loaded: field.tilesLoaded, level: textures?.level ?? -1 });
    }
    if (frame % spec.sampleEvery === 0) {
      const textures = field.getVolumeTextures(viewer.scene.frameState, "speed", viewer.clock.currentTime);
      samples.push({ frame, gpu: field.residentBytes.gpu, live: counter.live(), level: textures?.level ?? -1 });
    }
  }
  const result = { samples, stopLevels, worstBytes, errors, glError: gl.getError() };
  viewer.destroy();
  field.destroy();
  return result;
}
