// Browser side of the scene-mode tests: particles placed at known places and their drawn heads found in the
// picture, against where the scene's map projection puts those places; and every mode, camera and morph rendered
// with both primitives, counting errors, warnings and live WebGL objects.
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { countGlObjects } from "/test/support/page/gl-objects.js";
import {
  bareViewer,
  canvasPixels,
  readableOptions,
  sceneModeOptions,
  testViewer,
  wait,
} from "/test/support/page/viewer.js";

const WHITE_RAMP = [
  { speedMps: 0, color: "#ffffff" },
  { speedMps: 100, color: "#ffffff" },
];
/** The heads drawn: a triangle of this length (pixels) ahead of the particle, twice HEAD_WIDTH_PX wide at its base. */
const HEAD_LENGTH_PX = 12;
const HEAD_WIDTH_PX = 6;
const EXAGGERATION = 30;

/**
 * The window pixel (CSS, from the top left) of (lon, lat) at a drawn height, placed on the map by `projection`:
 * Cesium's map world is (height, easting, northing), seen through the camera's own view and projection matrices.
 */
function windowOnMap(scene, projection, lon, lat, drawnHeightM) {
  const projected = projection.project(Cesium.Cartographic.fromDegrees(lon, lat, drawnHeightM));
  const world = new Cesium.Cartesian4(projected.z, projected.x, projected.y, 1);
  const camera = scene.camera;
  const viewProjection = Cesium.Matrix4.multiply(
    camera.frustum.projectionMatrix,
    camera.viewMatrix,
    new Cesium.Matrix4(),
  );
  if (scene.mode === Cesium.SceneMode.SCENE2D) {
    // 2D repeats the map sideways: the copy of the point nearest the camera is the one on screen.
    const mapWidth = 2 * projection.project(new Cesium.Cartographic(Math.PI, 0)).x;
    world.y -= mapWidth * Math.round((world.y - camera.positionWC.y) / mapWidth);
  }
  const clip = Cesium.Matrix4.multiplyByVector(viewProjection, world, new Cesium.Cartesian4());
  const canvas = scene.canvas;
  return [((clip.x / clip.w + 1) / 2) * canvas.clientWidth, ((1 - clip.y / clip.w) / 2) * canvas.clientHeight];
}

/** The brightness-weighted centre of the white pixels within `radius` of (x, y), and how many there are. */
function centroidNear(pixels, width, height, [x, y], radius) {
  let sum = 0;
  let sx = 0;
  let sy = 0;
  let count = 0;
  for (let py = Math.max(0, Math.floor(y - radius)); py <= Math.min(height - 1, Math.ceil(y + radius)); py++) {
    for (let px = Math.max(0, Math.floor(x - radius)); px <= Math.min(width - 1, Math.ceil(x + radius)); px++) {
      const i = 4 * (py * width + px);
      const w = (pixels[i] + pixels[i + 1] + pixels[i + 2]) / 765;
      if (w < 0.2) continue;
      sum += w;
      sx += w * (px + 0.5);
      sy += w * (py + 0.5);
      count++;
    }
  }
  return { centre: sum > 0 ? [sx / sum, sy / sum] : [Number.NaN, Number.NaN], count };
}

/**
 * Particles held still at `points` ([lon, lat, data height m]) in a viewer of `sceneMode` and `mapProjection`,
 * drawn as heads (their velocity east): per point, the centre of its drawn head, where the scene's projection
 * says it is (the head's centroid, a third of its length ahead of the particle), Cesium's own
 * SceneTransforms.worldToWindowCoordinates of the particle, and where the other projection would have put it.
 * @param {{ manifestUrl: string, sceneMode: string, mapProjection: string, camera: any, time: string,
 *   points: number[][] }} spec
 */
export async function measurePlacedHeads(spec) {
  const width = 240;
  const height = 180;
  const modeOptions = sceneModeOptions(spec);
  const projection = modeOptions.mapProjection;
  const viewer = bareViewer(width, height, modeOptions);
  const scene = viewer.scene;
  const errors = [];
  scene.renderError.addEventListener((_s, error) => errors.push(String(error?.stack ?? error)));
  viewer.clock.shouldAnimate = false;
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifestUrl);
  const particles = new CesiumTyphoon.WindParticlePrimitive({
    field,
    particleCount: spec.points.length,
    speedFactor: 0,
    lifetimeRangeS: [1e9, 1e9],
    dropRatePerHour: 0,
    trailLength: 2,
    trailStyle: "head",
    widthPx: HEAD_WIDTH_PX,
    headLengthPx: HEAD_LENGTH_PX,
    heightExaggeration: EXAGGERATION,
    colorRamp: WHITE_RAMP,
  });
  scene.primitives.add(particles);
  for (let frame = 0; frame < 300 && particles.stepCount === 0; frame++) {
    viewer.render();
    await wait(10);
  }
  if (particles.stepCount === 0) throw new Error("the particles never started");
  particles.placeParticles(spec.points.flat());
  for (let frame = 0; frame < 2; frame++) viewer.render();
  const pixels = canvasPixels(viewer);
  const other = sceneModeOptions({
    mapProjection: spec.mapProjection === "web-mercator" ? "geographic" : "web-mercator",
  }).mapProjection;
  const heads = spec.points.map(([lon, lat, dataHeightM]) => {
    const drawnHeightM = dataHeightM * EXAGGERATION;
    const at = (p) => windowOnMap(scene, p, lon, lat, drawnHeightM);
    // The head points east: its window direction from a point 0.01° east of the particle.
    const headCentroid = (p) => {
      const here = at(p);
      const east = windowOnMap(scene, p, lon + 0.01, lat, drawnHeightM);
      const length = Math.hypot(east[0] - here[0], east[1] - here[1]);
      const k = HEAD_LENGTH_PX / 3 / length;
      return [here[0] + (east[0] - here[0]) * k, here[1] + (east[1] - here[1]) * k];
    };
    const expected = headCentroid(projection);
    const cesium = Cesium.SceneTransforms.worldToWindowCoordinates(
      scene,
      Cesium.Cartesian3.fromDegrees(lon, lat, drawnHeightM),
    );
    const measured = centroidNear(pixels, width, height, expected, HEAD_LENGTH_PX);
    return {
      point: [lon, lat, dataHeightM],
      expected,
      particleWindow: at(projection),
      cesiumWindow: cesium ? [cesium.x, cesium.y] : undefined,
      otherProjection: headCentroid(other),
      measured: measured.centre,
      pixels: measured.count,
    };
  });
  const litPixels = pixels.reduce((n, _v, i) => (i % 4 === 0 && pixels[i] > 50 ? n + 1 : n), 0);
  const mode = scene.mode;
  scene.primitives.remove(particles);
  field.destroy();
  viewer.destroy();
  return { heads, litPixels, errors, mode };
}

/** The cameras every mode is rendered from: the domain in view, off view, straight above, at the map's edge. */
const CAMERAS = {
  domain: { longitude: 114, latitude: 21.6, height: 1.2e6, pitch: -90 },
  tilted: { longitude: 114, latitude: 14, height: 1.2e6, pitch: -40 },
  offView: { longitude: -60, latitude: -30, height: 2.5e6, pitch: -90 },
  wholeWorldAbove: { longitude: 0, latitude: 0, height: 4e7, pitch: -90 },
  mapEdge: { longitude: 179.9, latitude: 84, height: 3e6, pitch: -90 },
};

function morphTo(scene, mode, durationS) {
  if (mode === "2D") scene.morphTo2D(durationS);
  else if (mode === "columbus") scene.morphToColumbusView(durationS);
  else scene.morphTo3D(durationS);
}

/**
 * Both primitives over the sample typhoon in `mapProjection`: every mode from every camera above, then `morphs`
 * morphs among the three modes (each `morphDurationS` long) with the clock animating, rendered until each is done.
 * Returns Cesium's render errors, the console warnings, the frames drawn mid-morph, the particles' steps before
 * and after the morphs, and the live WebGL objects after the first cycle of three morphs and after the last.
 * @param {{ manifestUrl: string, mapProjection: string, time: string, morphs: number, morphDurationS: number }} spec
 */
export async function everyModeAndMorph(spec) {
  const viewer = testViewer(160, 120, {
    ...readableOptions(),
    mapProjection: sceneModeOptions(spec).mapProjection,
  });
  const scene = viewer.scene;
  const counter = countGlObjects(scene.context._gl);
  const errors = [];
  scene.renderError.addEventListener((_s, error) => errors.push(String(error?.stack ?? error)));
  const warnings = [];
  const warn = console.warn;
  console.warn = (...args) => {
    warnings.push(args.map(String).join(" "));
    warn.apply(console, args);
  };
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  viewer.clock.shouldAnimate = false;
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifestUrl);
  field.errorEvent.addEventListener((error) => errors.push(`field: ${error.message}`));
  await field.prepareSample("speed", viewer.clock.currentTime);
  const volume = scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field }));
  const particles = scene.primitives.add(new CesiumTyphoon.WindParticlePrimitive({ field, particleCount: 256 }));
  const render = async (frames) => {
    for (let i = 0; i < frames; i++) {
      viewer.resize();
      viewer.render();
      await wait(5);
    }
  };
  const views = [];
  const started = performance.now();
  for (const mode of ["2D", "columbus", "3D"]) {
    morphTo(scene, mode, 0);
    for (const [name, camera] of Object.entries(CAMERAS)) {
      setView(viewer, camera);
      await render(3);
      // pick() in every mode: the storm under the view's centre.
      const picked = volume.pick(new Cesium.Cartesian2(80, 60));
      views.push({ mode, name, sceneMode: scene.mode, picked: picked !== undefined });
    }
  }
  const viewsMs = performance.now() - started;
  setView(viewer, CAMERAS.domain);
  viewer.clock.shouldAnimate = true;
  const modes = ["2D", "columbus", "3D"];
  let morphFrames = 0;
  let afterFirstCycle;
  const stepsBefore = particles.stepCount;
  const timeBefore = Cesium.JulianDate.clone(viewer.clock.currentTime);
  for (let morph = 0; morph < spec.morphs; morph++) {
    const target = modes[morph % 3];
    morphTo(scene, target, spec.morphDurationS);
    const targetMode = sceneModeOptions({ sceneMode: target }).sceneMode;
    for (let frame = 0; frame < 200 && scene.mode !== targetMode; frame++) {
      if (scene.mode === Cesium.SceneMode.MORPHING) morphFrames++;
      await render(1);
    }
    await render(2);
    if (morph === 2) afterFirstCycle = counter.live();
  }
  const result = {
    views,
    errors,
    warnings,
    morphFrames,
    stepsBefore,
    stepsAfter: particles.stepCount,
    clockAdvanced: Cesium.JulianDate.greaterThan(viewer.clock.currentTime, timeBefore),
    afterFirstCycle,
    afterLast: counter.live(),
    finalMode: scene.mode,
    viewsMs,
    morphsMs: performance.now() - started - viewsMs,
  };
  console.warn = warn;
  scene.primitives.remove(volume);
  scene.primitives.remove(particles);
  field.destroy();
  viewer.destroy();
  return result;
}
