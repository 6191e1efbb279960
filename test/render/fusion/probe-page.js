// Browser side of the fusion probes: a uniform red slab of volume (3–10 km of data height, ×30 drawn) over a
// grey globe, white particles placed on the camera rays of chosen pixels in front of, inside and behind it and
// beside it, and a yellow polyline entity at a height inside the slab. Renders the scene in the variants the
// expectations need and returns the colour at each probe pixel. Every expected colour is computed from other
// renders of the same page: the slab's opacity in front of a point is read from a render of the volume alone,
// clipped at that point's height, over the bare globe.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { countGlObjects } from "/test/support/page/gl-objects.js";
import { canvasPixels, readableOptions, sceneModeOptions, testViewer, wait } from "/test/support/page/viewer.js";

const EXAGGERATION = 30;
const CENTER = [125, 20];
const SLAB_BOTTOM_M = 3000;
/** Data heights of the placed particles, m. */
const HEIGHT = { front: 12000, inside: 6500, behind: 1000 };
const POLYLINE_HEIGHT_M = 6500;
const WHITE_RAMP = [
  { speedMps: 0, color: "#ffffff" },
  { speedMps: 100, color: "#ffffff" },
];

/** The point at `drawnHeightM` above the ellipsoid (or the map) on the camera ray through window pixel (x, y). */
function pointOnRay(scene, x, y, drawnHeightM) {
  const ray = scene.camera.getPickRay(new Cesium.Cartesian2(x, y));
  if (scene.mode !== Cesium.SceneMode.SCENE3D) {
    // The ray is in map coordinates (height, easting, northing): where its height is drawnHeightM.
    const point = Cesium.Ray.getPoint(ray, (drawnHeightM - ray.origin.x) / ray.direction.x);
    const c = scene.mapProjection.unproject(new Cesium.Cartesian3(point.y, point.z, point.x));
    return [Cesium.Math.toDegrees(c.longitude), Cesium.Math.toDegrees(c.latitude)];
  }
  const heightAt = (t) => Cesium.Cartographic.fromCartesian(Cesium.Ray.getPoint(ray, t)).height;
  let near = 0;
  let far = 2 * Cesium.Cartesian3.magnitude(scene.camera.positionWC);
  for (let i = 0; i < 80; i++) {
    const mid = (near + far) / 2;
    if (heightAt(mid) > drawnHeightM) near = mid;
    else far = mid;
  }
  const c = Cesium.Cartographic.fromCartesian(Cesium.Ray.getPoint(ray, near));
  return [Cesium.Math.toDegrees(c.longitude), Cesium.Math.toDegrees(c.latitude)];
}

function windowOf(scene, lon, lat, dataHeightM) {
  const world = Cesium.Cartesian3.fromDegrees(lon, lat, dataHeightM * EXAGGERATION);
  const p = Cesium.SceneTransforms.worldToWindowCoordinates(scene, world);
  return [Math.round(p.x), Math.round(p.y)];
}

/** A viewer over a plain grey globe (no imagery, atmosphere or fog), so that colours are exact. */
function makeViewer(spec) {
  const viewer = testViewer(spec.width, spec.height, {
    ...readableOptions(spec.msaaSamples ?? 1),
    ...sceneModeOptions(spec),
  });
  const scene = viewer.scene;
  const errors = [];
  scene.renderError.addEventListener((_s, error) => errors.push(String(error?.stack ?? error)));
  viewer.imageryLayers.removeAll();
  scene.globe.baseColor = new Cesium.Color(0.5, 0.5, 0.5, 1);
  scene.globe.showGroundAtmosphere = false;
  scene.skyAtmosphere.show = false;
  scene.fog.enabled = false;
  scene.logarithmicDepthBuffer = spec.logarithmicDepthBuffer ?? true;
  if (spec.farToNearRatio !== undefined) {
    scene.farToNearRatio = spec.farToNearRatio;
    scene.logarithmicDepthFarToNearRatio = spec.farToNearRatio;
  }
  viewer.clock.shouldAnimate = false;
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601("2017-08-22T03:00:00Z");
  setView(viewer, { longitude: CENTER[0], latitude: CENTER[1], height: spec.cameraHeightM ?? 2.5e6 });
  return { viewer, errors };
}

function makeVolume(field, fusionGroup) {
  return new CesiumTyphoon.TyphoonVolumePrimitive({
    field,
    fusionGroup,
    interpolation: "trilinear",
    valueRange: [0, 20],
    colorStops: [
      { position: 0, color: [1, 0, 0] },
      { position: 1, color: [1, 0, 0] },
    ],
    opacityStops: [
      { position: 0, opacity: 0.35 },
      { position: 1, opacity: 0.35 },
    ],
    clip: { minimumHeightM: SLAB_BOTTOM_M },
  });
}

function makeParticles(field, fusionGroup) {
  return new CesiumTyphoon.WindParticlePrimitive({
    field,
    fusionGroup,
    particleCount: 16,
    speedFactor: 0,
    lifetimeRangeS: [1e9, 1e9],
    dropRatePerHour: 0,
    trailLength: 2,
    widthPx: 5,
    headLengthPx: 10,
    opacity: 1,
    colorRamp: WHITE_RAMP,
  });
}

async function renderUntilStarted(viewer, particles) {
  for (let frame = 0; frame < 300 && (particles.stepCount === 0 || !viewer.scene.globe.tilesLoaded); frame++) {
    viewer.resize();
    viewer.render();
    await wait(10);
  }
  if (particles.stepCount === 0) throw new Error("the particles never started");
}

/**
 * @param {{ manifestUrl: string, width: number, height: number, cameraHeightM: number,
 *   logarithmicDepthBuffer: boolean, farToNearRatio?: number, msaaSamples?: number }} spec
 */
export async function runProbes(spec) {
  const { viewer, errors } = makeViewer(spec);
  const scene = viewer.scene;
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifestUrl);
  const volume = makeVolume(field);
  const particles = makeParticles(field);
  scene.primitives.add(volume);
  scene.primitives.add(particles);
  await renderUntilStarted(viewer, particles);

  // Probe pixels around the slab's centre, and places beside it and on the polyline.
  const [cx, cy] = windowOf(scene, CENTER[0], CENTER[1], 6500);
  const polylineLat = 16.5;
  const probes = {
    front: [cx - 25, cy - 20],
    inside: [cx, cy],
    behind: [cx + 25, cy + 20],
    onlyVolume: [cx - 25, cy + 20],
    onlyParticle: windowOf(scene, 134, 20, 5000),
    neither: windowOf(scene, 137, 24, 0),
    polylineOutside: windowOf(scene, 116.5, polylineLat, POLYLINE_HEIGHT_M),
    polylineInside: windowOf(scene, 126, polylineLat, POLYLINE_HEIGHT_M),
    behindPolyline: windowOf(scene, 117.5, polylineLat, POLYLINE_HEIGHT_M),
    overPolyline: windowOf(scene, 118.5, polylineLat, POLYLINE_HEIGHT_M),
  };
  // Particles are placed so that the middle of their head lands on the probe pixel (heads point east, their
  // tips headLengthPx ahead of the particle).
  const placed = [
    ["front", HEIGHT.front],
    ["inside", HEIGHT.inside],
    ["behind", HEIGHT.behind],
    ["onlyParticle", 5000],
    ["behindPolyline", HEIGHT.behind],
    ["overPolyline", HEIGHT.front],
  ];
  const positions = [];
  for (const [name, h] of placed) {
    const [x, y] = probes[name];
    positions.push(...pointOnRay(scene, x - 5, y, h * EXAGGERATION), h);
  }
  particles.placeParticles(positions);
  const polyline = viewer.entities.add({
    polyline: {
      positions: Cesium.Cartesian3.fromDegreesArrayHeights([
        114,
        polylineLat,
        POLYLINE_HEIGHT_M * EXAGGERATION,
        128,
        polylineLat,
        POLYLINE_HEIGHT_M * EXAGGERATION,
      ]),
      width: 8,
      material: Cesium.Color.YELLOW,
      // Along the ellipsoid at constant height (a straight chord would sag ~25 km below it over the slab).
      arcType: Cesium.ArcType.GEODESIC,
      granularity: Cesium.Math.toRadians(0.1),
    },
  });
  // Entity geometry is built in web workers over a few frames.
  for (let frame = 0; frame < 300; frame++) {
    viewer.render();
    if (viewer.dataSourceDisplay.update(viewer.clock.currentTime)) break;
    await wait(10);
  }

  const read = document.createElement("canvas");
  read.width = scene.canvas.width;
  read.height = scene.canvas.height;
  const read2d = read.getContext("2d", { willReadFrequently: true });
  async function render(setup) {
    setup();
    for (let i = 0; i < 3; i++) {
      viewer.resize();
      viewer.render();
      await wait(10);
    }
    read2d.clearRect(0, 0, read.width, read.height);
    read2d.drawImage(scene.canvas, 0, 0);
    const out = {};
    for (const [name, [x, y]] of Object.entries(probes)) {
      out[name] = Array.from(read2d.getImageData(x, y, 1, 1).data.slice(0, 3));
    }
    return out;
  }
  const showParticles = (on) => particles.setOptions({ opacity: on ? 1 : 0 });
  const variants = {};
  variants.fused = await render(() => {});
  variants.lambda1 = await render(() => (volume.fusionLambda = 1));
  variants.unfused = await render(() => {
    volume.fusionLambda = 0;
    volume.fusion = false;
  });
  variants.volumeOnly = await render(() => {
    volume.fusion = true;
    showParticles(false);
    polyline.show = false;
  });
  variants.background = await render(() => (volume.show = false));
  variants.frontOfInside = await render(() => {
    volume.show = true;
    volume.clip = { minimumHeightM: HEIGHT.inside };
  });
  const frustums = scene.numberOfFrustums;
  const glError = scene.context._gl.getError();
  scene.primitives.remove(particles);
  scene.primitives.remove(volume);
  field.destroy();
  viewer.destroy();
  return { probes, variants, frustums, glError, errors };
}

/**
 * The fusion group's life cycle: the image does not depend on which primitive Cesium updates first; an explicit
 * group holds its framebuffer while either primitive lives and frees it with the last; `cycles` create / render /
 * destroy cycles of both primitives leave the live WebGL objects level.
 * @param {{ manifestUrl: string, width: number, height: number, cycles: number }} spec
 */
export async function runLifecycle(spec) {
  const { viewer, errors } = makeViewer(spec);
  const scene = viewer.scene;
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifestUrl);
  const images = [];
  for (const order of ["volume first", "particles first"]) {
    const volume = makeVolume(field);
    const particles = makeParticles(field);
    const first = order === "volume first" ? volume : particles;
    scene.primitives.add(first);
    scene.primitives.add(first === volume ? particles : volume);
    await renderUntilStarted(viewer, particles);
    const [cx, cy] = windowOf(scene, CENTER[0], CENTER[1], 6500);
    particles.placeParticles([...pointOnRay(scene, cx, cy, 12000 * EXAGGERATION), 12000]);
    viewer.render();
    viewer.render();
    images.push(Array.from(canvasPixels(viewer)));
    scene.primitives.remove(volume);
    scene.primitives.remove(particles);
  }
  const differing = images[0].filter((value, i) => value !== images[1][i]).length;

  const group = new CesiumTyphoon.ParticleVolumeFusion();
  const volume = makeVolume(field, group);
  const particles = makeParticles(field, group);
  scene.primitives.add(volume);
  scene.primitives.add(particles);
  await renderUntilStarted(viewer, particles);
  const groupCounts = { bothAlive: group.counts() };
  // The shared framebuffer follows the drawing buffer: resolutionScale halves it.
  const sizeOf = () => [group.particleColorTexture.width, group.particleColorTexture.height];
  const sizes = { full: sizeOf(), drawingBuffer: [scene.drawingBufferWidth, scene.drawingBufferHeight] };
  viewer.resolutionScale = 0.5;
  viewer.resize();
  viewer.render();
  sizes.half = sizeOf();
  sizes.halfDrawingBuffer = [scene.drawingBufferWidth, scene.drawingBufferHeight];
  viewer.resolutionScale = 1;
  viewer.resize();
  viewer.render();
  // Cost of fusion: median frame time fused and unfused, alternating, same scene (SwiftShader: relative only).
  const timings = { fused: [], unfused: [] };
  const gl = scene.context._gl;
  const pixel = new Uint8Array(4);
  for (let i = 0; i < 12; i++) {
    for (const fused of [true, false]) {
      volume.fusion = fused;
      const start = performance.now();
      viewer.render();
      // Reading a pixel waits for the GPU (gl.finish does not, across Chromium's GPU process).
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      timings[fused ? "fused" : "unfused"].push(performance.now() - start);
    }
  }
  volume.fusion = true;
  const median = (list) => list.sort((a, b) => a - b)[Math.floor(list.length / 2)];
  const frameMs = { fused: median(timings.fused), unfused: median(timings.unfused) };
  scene.primitives.remove(volume);
  viewer.render();
  groupCounts.particlesAlive = group.counts();
  scene.primitives.remove(particles);
  groupCounts.noneAlive = group.counts();

  const counter = countGlObjects(scene.context._gl);
  const liveAfter = [];
  for (let c = 0; c < spec.cycles; c++) {
    const v = makeVolume(field);
    const p = makeParticles(field);
    scene.primitives.add(v);
    scene.primitives.add(p);
    await renderUntilStarted(viewer, p);
    viewer.render();
    scene.primitives.remove(v);
    scene.primitives.remove(p);
    // Cesium frees released shader programs in a later frame.
    viewer.render();
    viewer.render();
    liveAfter.push(counter.live());
  }
  const glError = scene.context._gl.getError();
  field.destroy();
  viewer.destroy();
  return {
    differing,
    pixels: images[0].length,
    groupCounts,
    sizes,
    frameMs,
    liveAfter,
    created: counter.created(),
    glError,
    errors,
  };
}
