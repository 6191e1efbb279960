// Browser side of the volume's lifecycle test: GPU objects alive across
// create/destroy cycles, draw calls per frame (hidden, off screen, pick passes),
// pick(), the legend, and resolution changes.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { countDrawCalls, countGlObjects } from "/test/support/page/gl-objects.js";
import { readableOptions, testViewer, wait, waitForVolume } from "/test/support/page/viewer.js";

/** Renders until two frames in a row make the same number of draw calls; returns that number. */
async function stableDraws(viewer, counts) {
  let previous = -1;
  for (let i = 0; i < 100; i++) {
    counts.draws = 0;
    viewer.render();
    if (counts.draws === previous && viewer.scene.globe.tilesLoaded) return previous;
    previous = counts.draws;
    await wait(20);
  }
  throw new Error("draw calls never settled");
}

export async function runLifecycle(spec) {
  const viewer = testViewer(spec.width, spec.height, readableOptions());
  const gl = viewer.scene.context._gl;
  const live = countGlObjects(gl, ["Texture", "Framebuffer", "Program", "Buffer", "Renderbuffer"]).live;
  const counts = countDrawCalls(gl);
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  const primitives = viewer.scene.primitives;
  const out = {};

  // Draw calls: nothing, hidden, shown, with edges, off screen, and in a pick pass.
  const withoutVolume = await stableDraws(viewer, counts);
  let volume = primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, show: false, ...spec.volume }));
  out.drawsHidden = (await stableDraws(viewer, counts)) - withoutVolume;
  volume.show = true;
  await waitForVolume(viewer, field, "speed");
  out.drawsShown = (await stableDraws(viewer, counts)) - withoutVolume;
  volume.edges = { enabled: true };
  out.drawsEdges = (await stableDraws(viewer, counts)) - withoutVolume;
  volume.edges = { enabled: false };
  const centre = new Cesium.Cartesian2(spec.width / 2, spec.height / 2);
  counts.draws = 0;
  viewer.scene.pick(centre);
  const pickDrawsWith = counts.draws;
  volume.show = false;
  counts.draws = 0;
  viewer.scene.pick(centre);
  out.pickPassExtraDraws = pickDrawsWith - counts.draws;
  volume.show = true;

  // pick(): over the storm, and over open sea outside the domain.
  await field.prepareSample("speed", viewer.clock.currentTime);
  viewer.render();
  out.pickCentre = volume.pick(centre);
  out.pickOutside = volume.pick(new Cesium.Cartesian2(2, 2)) ?? null;
  if (out.pickCentre) {
    const p = out.pickCentre;
    out.sampleAtPick = field.sample("speed", p.longitude, p.latitude, p.height, viewer.clock.currentTime);
  }

  // The legend: the ramp's ends and the labels.
  const canvas = document.createElement("canvas");
  canvas.width = 200;
  canvas.height = 40;
  volume.drawLegend(canvas);
  const ctx = canvas.getContext("2d");
  out.legendLeft = Array.from(ctx.getImageData(8, 4, 1, 1).data);
  out.legendRight = Array.from(ctx.getImageData(192, 4, 1, 1).data);
  const labels = ctx.getImageData(0, 26, 200, 14).data;
  out.legendLabelPixels = labels.filter((_, i) => i % 4 === 3 && labels[i] > 128).length;

  // Off screen: the camera turned to the sky over the Atlantic.
  setView(viewer, { longitude: -30, latitude: 0, height: 2e6, pitch: -90 });
  const offWith = await stableDraws(viewer, counts);
  volume.show = false;
  out.drawsOffScreen = offWith - (await stableDraws(viewer, counts));
  volume.show = true;
  setView(viewer, spec.camera);

  // Resolution: half-scale drawing buffer with the edge pass (its target follows the size).
  volume.edges = { enabled: true };
  viewer.resolutionScale = 0.5;
  viewer.resize();
  viewer.render();
  out.halfBuffer = [gl.drawingBufferWidth, gl.drawingBufferHeight];
  viewer.resolutionScale = 1;
  viewer.resize();
  viewer.render();
  primitives.remove(volume);
  viewer.render();

  // GPU objects: ten warm-up cycles (Cesium frees some objects of its own a few frames after first use), then 100
  // cycles of create, draw (edges on every other one), destroy.
  const cycle = async (i) => {
    volume = primitives.add(
      new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...spec.volume, edges: { enabled: i % 2 === 1 } }),
    );
    viewer.render();
    primitives.remove(volume);
  };
  // Cesium frees released shader programs at the end of a frame: settle a few frames before each count.
  const settle = () => [0, 1, 2].forEach(() => viewer.render());
  for (let i = 0; i < 10; i++) await cycle(i);
  settle();
  out.liveBefore = live();
  for (let i = 0; i < spec.cycles; i++) await cycle(i);
  settle();
  out.liveAfter = live();
  for (let i = 0; i < 50; i++) await cycle(i);
  settle();
  out.liveAfterMore = live();
  out.destroyed = volume.isDestroyed();
  out.glError = gl.getError();
  viewer.destroy();
  field.destroy();
  return out;
}
