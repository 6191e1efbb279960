// Browser side: what the CPU twin of the ray-march shader (CesiumTyphoon.marchRay, renderReferenceImage) needs to
// trace the view a page renders: the layout of the textures the volume draws, and each pixel's camera ray. Shared by
// the GPU-versus-CPU test and the benchmarks that count samples or peaks along rays.
/* global Cesium, CesiumTyphoon */

/**
 * The layout of the level texture `textures` (from field.getVolumeTextures) as `volume` draws it in this scene;
 * `clip` defaults to the volume's own.
 */
export function layoutOf(viewer, field, volume, textures, clip = volume.clip) {
  const layout = CesiumTyphoon.createLayout();
  const scene = viewer.scene;
  CesiumTyphoon.updateLayout(
    layout,
    textures.bounds,
    [textures.texture0.width, textures.texture0.height, textures.texture0.depth],
    field.grid.heights,
    clip,
    volume.heightExaggeration,
    scene.verticalExaggeration,
    scene.verticalExaggerationRelativeHeight,
  );
  return layout;
}

/** The MarchSettings (cpuRayCaster.ts) of `volume`'s options as they are now, segment midpoints, with `overrides`. */
export function marchSettingsOf(volume, overrides = {}) {
  return {
    interpolation: volume.interpolation,
    hybridSpacing: volume.hybridSpacing,
    stepVoxels: volume.stepVoxels,
    maximumSamples: volume.maximumSamples,
    earlyTerminationAlpha: volume.earlyTerminationAlpha,
    valueRange: volume.valueRange,
    table: volume.transferFunctionTable,
    opacityLengthM: volume.opacityLengthM,
    sampleOffset: 0.5,
    ...overrides,
  };
}

/** A RayAt (cpuRayCaster.ts) for the camera: the ray through the centre of pixel (x, y), y from the top. */
export function pixelRays(camera) {
  const pickRay = new Cesium.Ray();
  const position = new Cesium.Cartesian2();
  return (x, y, ray) => {
    camera.getPickRay(Cesium.Cartesian2.fromElements(x + 0.5, y + 0.5, position), pickRay);
    ray.origin = [pickRay.origin.x, pickRay.origin.y, pickRay.origin.z];
    ray.direction = [pickRay.direction.x, pickRay.direction.y, pickRay.direction.z];
    return true;
  };
}

/** Calls visit(x, y, ray) for the pixel rays of every `every`-th pixel of every `every`-th row. */
export function forEveryPixelRay(camera, width, height, every, visit) {
  const rayAt = pixelRays(camera);
  const ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
  for (let y = every >> 1; y < height; y += every) {
    for (let x = every >> 1; x < width; x += every) {
      rayAt(x, y, ray);
      visit(x, y, ray);
    }
  }
}
