// Browser side of the volume baseline: Cesium's own VoxelPrimitive against TyphoonVolumePrimitive on one view of
// the sample typhoon, the same speed field, bounds, transfer function and opacity model, in one page.
// The VoxelPrimitive gets a single-tile provider on the ELLIPSOID shape. Its heights are uniform, so the field's
// irregular pressure levels are resampled onto nz evenly spaced heights (each value is what our volume samples there).
// Its custom shader reads the same half-float transfer-function table and corrects opacity for each step's length in
// metres, as our shader does; a second custom shader counts its samples per ray.
// Both images are compared with the same reference (ours, manual trilinear in float32, a 16 times smaller step).
/* global Cesium, CesiumTyphoon */
import { setView } from "/examples/shared/offline-viewer.js";
import { bareViewer, readCanvas, waitForVolume } from "/test/support/page/viewer.js";
import { forEveryPixelRay, layoutOf } from "/test/support/page/cpu-twin.js";
import { createFrameTimer, overEmpty, rendererName } from "/test/bench/shared/frame-timer.js";
import { maskOf, rmse, ssim } from "/test/bench/shared/image-metrics.js";

const REFERENCE = { interpolation: "trilinear-manual", stepVoxels: 0.5 / 16, maximumSamples: 4096, jitter: false };
// Opacity of one sample in the counting shader: low enough that 1,000 samples (Cesium's cap) stay below its 0.98
// early termination, high enough that the 8-bit canvas resolves the count.
const COUNT_ALPHA = 0.002;

/** Fractional level index of data height `h` (metres) on the irregular levels `heights` (piecewise linear). */
function levelAt(heights, h) {
  let k = 0;
  while (k < heights.length - 2 && heights[k + 1] < h) k++;
  return Math.min(heights.length - 1, Math.max(0, k + (h - heights[k]) / (heights[k + 1] - heights[k])));
}

/** The nx·ny·nzUniform field on evenly spaced heights from the first level to the last, x fastest, south first. */
function resampleUniform(values, [nx, ny, nz], heights, nzUniform) {
  const out = new Float32Array(nx * ny * nzUniform);
  for (let k = 0; k < nzUniform; k++) {
    const h = heights[0] + ((heights[nz - 1] - heights[0]) * k) / (nzUniform - 1);
    const level = levelAt(heights, h);
    const k0 = Math.min(nz - 2, Math.floor(level));
    const f = level - k0;
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const a = values[i + nx * (j + ny * k0)];
        const b = values[i + nx * (j + ny * (k0 + 1))];
        out[i + nx * (j + ny * k)] = a + (b - a) * f;
      }
    }
  }
  return out;
}

/**
 * Fragment shader of the VoxelPrimitive: our transfer function, and our opacity correction. Our shader lets a step
 * of ℓ opacity lengths through (1 − α)^ℓ, ℓ = the step's metres / opacityLengthM; the VoxelPrimitive's step
 * (travelDistance) is in metres too.
 */
const SHADING_SHADER = `
void fragmentMain(FragmentInput fsInput, inout czm_modelMaterial material) {
    float x = clamp((fsInput.metadata.speed - u_valueRange.x) * u_valueRange.y, 0.0, 1.0);
    vec4 tf = texture(u_table, vec2((x * 255.0 + 0.5) / 256.0, 0.5));
    material.diffuse = tf.rgb;
    material.alpha = 1.0 - pow(max(1.0 - tf.a, 0.0), fsInput.voxel.travelDistance * u_inverseOpacityLength);
}`;

const COUNTING_SHADER = `
void fragmentMain(FragmentInput fsInput, inout czm_modelMaterial material) {
    material.diffuse = vec3(1.0);
    material.alpha = ${COUNT_ALPHA};
}`;

/** Renders until the VoxelPrimitive's tile is in and two frames in a row give the same, non-empty picture. */
async function waitForVoxels(viewer) {
  let previous;
  for (let frame = 0; frame < 200; frame++) {
    viewer.render();
    const image = readCanvas(viewer);
    const drawn = image.some((v, i) => i % 4 !== 3 && v > 0);
    if (drawn && previous && image.every((v, i) => v === previous[i])) return;
    previous = image;
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
  throw new Error("the VoxelPrimitive drew nothing stable within 200 frames");
}

/** Mean samples per ray from the counting shader's picture: 1 − (1 − COUNT_ALPHA)^n of white over black. */
function meanCount(image) {
  let sum = 0;
  let rays = 0;
  for (let p = 0; p < image.length / 4; p++) {
    const a = image[4 * p] / 255;
    if (a === 0) continue;
    sum += Math.log(1 - Math.min(a, 0.999)) / Math.log(1 - COUNT_ALPHA);
    rays++;
  }
  return rays === 0 ? 0 : sum / rays;
}

/**
 * @param {{ manifest: string, width: number, height: number, time: string, camera: object, base: object,
 *   ours: object[], voxelLevels: number[], voxelSteps: number[], pictureStep: number, repeats: number }} spec
 */
export async function runVolumeBaseline(spec) {
  const viewer = bareViewer(spec.width, spec.height);
  viewer.clock.currentTime = Cesium.JulianDate.fromIso8601(spec.time);
  setView(viewer, spec.camera);
  const scene = viewer.scene;
  const gl = scene.context._gl;
  const timer = createFrameTimer(gl);
  const field = await CesiumTyphoon.TyphoonField.fromUrl(spec.manifest);
  const volume = scene.primitives.add(new CesiumTyphoon.TyphoonVolumePrimitive({ field, ...spec.base }));
  const textures = await waitForVolume(viewer, field, volume.variable);
  if (textures.weight !== 0) throw new Error(`bench time ${spec.time} must be one of the field's time steps`);
  const size = [...textures.size];
  const values = await field.loadVolume(volume.variable, textures.timeIndex0, textures.level);
  const heights = field.grid.heights;
  const render = () => viewer.render();
  // One frame first, so that no change of options is timed.
  const timed = async () => {
    render();
    return timer.median(render, spec.repeats);
  };
  const image = () => {
    render();
    return readCanvas(viewer);
  };
  // One picture per primitive at the picture step, for the side-by-side figure.
  const pictures = {};
  const measure = async (truth, key) => {
    const cost = await timed();
    const picture = image();
    if (key) pictures[key] = Array.from(picture);
    return {
      frameWallMs: cost.wallMs,
      ...overEmpty(cost, empty),
      rmse: rmse(picture, truth),
      ssim: ssim(picture, truth, spec.width, spec.height),
    };
  };

  volume.show = false;
  const empty = await timed();
  volume.show = true;
  Object.assign(volume, REFERENCE);
  const reference = image();
  pictures.reference = Array.from(reference);
  let covered = 0;
  for (const m of maskOf(reference, 2)) covered += m;

  // Our CPU ray caster on the pixel rays, the field read as 0 (clear) so that no ray ends early: calls
  // visit(samples) for each ray that meets the volume.
  const layout = layoutOf(viewer, field, volume, textures);
  const clearSource = { value: () => 0 };
  const marchPixels = (stepVoxels, every, visit) => {
    const settings = {
      interpolation: "trilinear",
      hybridSpacing: 3,
      stepVoxels,
      maximumSamples: 1e6,
      earlyTerminationAlpha: 2,
      valueRange: volume.valueRange,
      table: volume.transferFunctionTable,
      opacityLengthM: volume.opacityLengthM,
      sampleOffset: 0.5,
    };
    const pixel = new Float64Array(4);
    forEveryPixelRay(viewer.camera, spec.width, spec.height, every, (_x, _y, ray) => {
      const samples = CesiumTyphoon.marchRay(ray, layout, clearSource, settings, pixel);
      if (samples > 0) visit(samples);
    });
  };
  /** Our mean samples per ray at `stepVoxels`, from every fourth pixel of every fourth row. */
  const ourSamplesPerRay = (stepVoxels) => {
    let sum = 0;
    let rays = 0;
    marchPixels(stepVoxels, 4, (samples) => {
      sum += samples;
      rays++;
    });
    return rays === 0 ? 0 : sum / rays;
  };
  const ours = [];
  for (const config of spec.ours) {
    Object.assign(volume, config);
    const key = config.stepVoxels === spec.pictureStep ? config.interpolation : undefined;
    ours.push({ config, samplesPerRay: ourSamplesPerRay(config.stepVoxels), ...(await measure(reference, key)) });
  }
  volume.show = false;

  const [vMin, vMax] = volume.valueRange;
  const table = volume.transferFunctionTable;
  const rad = Cesium.Math.toRadians;
  const { west, south, east, north } = textures.bounds;
  const exaggeration = volume.heightExaggeration;
  const voxels = [];
  for (const nz of spec.voxelLevels) {
    const spacing = (exaggeration * (heights.at(-1) - heights[0])) / (nz - 1);
    const bottom = exaggeration * heights[0];
    const top = exaggeration * heights.at(-1);
    const provider = {
      shape: Cesium.VoxelShapeType.ELLIPSOID,
      // Without it the ellipsoid shape is the unit sphere at the Earth's centre and nothing is requested.
      shapeTransform: Cesium.Matrix4.fromScale(Cesium.Ellipsoid.WGS84.radii),
      minBounds: new Cesium.Cartesian3(rad(west), rad(south), bottom - spacing / 2),
      maxBounds: new Cesium.Cartesian3(rad(east), rad(north), top + spacing / 2),
      dimensions: new Cesium.Cartesian3(size[0], size[1], nz),
      names: ["speed"],
      types: [Cesium.MetadataType.SCALAR],
      componentTypes: [Cesium.MetadataComponentType.FLOAT32],
      minimumValues: [[vMin]],
      maximumValues: [[vMax]],
      maximumTileCount: 1,
      availableLevels: 1,
      requestData: ({ tileLevel = 0 } = {}) =>
        tileLevel === 0
          ? Promise.resolve(Cesium.VoxelContent.fromMetadataArray([resampleUniform(values, size, heights, nz)]))
          : undefined,
    };
    const shading = new Cesium.CustomShader({
      fragmentShaderText: SHADING_SHADER,
      uniforms: {
        u_table: {
          type: Cesium.UniformType.SAMPLER_2D,
          value: new Cesium.TextureUniform({
            typedArray: table,
            width: table.length / 4,
            height: 1,
            pixelDatatype: Cesium.PixelDatatype.HALF_FLOAT,
            minificationFilter: Cesium.TextureMinificationFilter.LINEAR,
            magnificationFilter: Cesium.TextureMagnificationFilter.LINEAR,
            repeat: false,
          }),
        },
        u_inverseOpacityLength: { type: Cesium.UniformType.FLOAT, value: 1 / volume.opacityLengthM },
        u_valueRange: { type: Cesium.UniformType.VEC2, value: new Cesium.Cartesian2(vMin, 1 / (vMax - vMin)) },
      },
    });
    const counting = new Cesium.CustomShader({ fragmentShaderText: COUNTING_SHADER });
    const primitive = scene.primitives.add(new Cesium.VoxelPrimitive({ provider, customShader: shading }));
    // The drawn box is the one our volume draws: level centres at the ends, not the half voxel beyond them.
    primitive.minClippingBounds = new Cesium.Cartesian3(rad(west), rad(south), bottom);
    primitive.maxClippingBounds = new Cesium.Cartesian3(rad(east), rad(north), top);
    await waitForVoxels(viewer);
    for (const stepSize of spec.voxelSteps) {
      primitive.stepSize = stepSize;
      const key = stepSize === spec.pictureStep ? `voxel${nz}` : undefined;
      voxels.push({ config: { levels: nz, stepSize }, ...(await measure(reference, key)) });
    }
    primitive.customShader = counting;
    await waitForVoxels(viewer);
    for (const row of voxels.filter((r) => r.config.levels === nz)) {
      primitive.stepSize = row.config.stepSize;
      row.samplesPerRay = meanCount(image());
    }
    scene.primitives.remove(primitive);
  }

  // Drift check: our picture-step trilinear again, after the VoxelPrimitive's runs.
  volume.show = true;
  Object.assign(volume, { interpolation: "trilinear", stepVoxels: spec.pictureStep });
  const oursAgain = await measure(reference);

  const glError = gl.getError();
  viewer.destroy();
  field.destroy();
  return {
    timer: timer.source,
    renderer: rendererName(gl),
    empty,
    coveredRatio: covered / (spec.width * spec.height),
    ours,
    voxels,
    oursAgain,
    pictures,
    glError,
  };
}
