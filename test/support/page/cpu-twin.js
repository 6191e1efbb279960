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
    [...textures.size],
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

/**
 * What the CPU twin reads for `textures` (field.getVolumeTextures), as CesiumTyphoon.VolumeValues: both steps of the
 * drawn level, the blend weight, the storm motion in the level's texture coordinates and, where the page tables draw
 * bricks of coarser levels or none (missing there), the pages with those levels (`pages`, as CesiumTyphoon.BrickPages;
 * absent when the drawn level draws every brick), loaded from the field's tiles. The page tables are copied first: they follow the view.
 */
export async function volumeValuesOf(field, variable, textures) {
  const { level, timeIndex0, timeIndex1 } = textures;
  const levels0 = Int8Array.from(textures.pageLevels0);
  const levels1 = Int8Array.from(textures.pageLevels1);
  const motion = CesiumTyphoon.motionInTextureUnitsInto(
    textures.motion,
    textures.bounds,
    CesiumTyphoon.createStormMotion(),
  );
  const values = {
    values0: await field.loadVolume(variable, timeIndex0, level),
    values1: await field.loadVolume(variable, timeIndex1, level),
    weight: textures.weight,
    size: [...textures.size],
    motion,
    pages: undefined,
  };
  // Pages are needed where some brick of the view is drawn by a coarser level or by none (read as missing).
  const coarser = levelsDrawn(textures).filter((l) => l !== level);
  const whole = [...levels0, ...levels1].every((l) => l === level);
  if (whole) return values;
  const sizes = field.manifest.tiles.levels.map((l) => [
    l.longitude.count,
    l.latitude.count,
    field.grid.heights.length,
  ]);
  values.pages = { levels0, levels1, drawnLevel: level, values0: [], values1: [], sizes };
  for (const l of coarser) {
    values.pages.values0[l] = await field.loadVolume(variable, timeIndex0, l);
    values.pages.values1[l] = await field.loadVolume(variable, timeIndex1, l);
  }
  return values;
}

/**
 * What the CPU twin's empty-space skipping reads for `values` (from volumeValuesOf) of `field` under `volume`'s
 * transfer function, as CesiumTyphoon's EmptySpace: the cell ranges of the drawn level and of each coarser level a
 * page draws, with the GPU's R16F rounding as slack, as the GPU's range atlases hold them. Undefined where the table
 * leaves no cell clear (`mayHaveEmptyCells`, as the primitive decides): the GPU's shader then has no check and skips
 * nothing.
 */
export function emptySpaceOf(field, values, volume) {
  const opaqueAhead = CesiumTyphoon.buildOpaqueAhead(volume.transferFunctionTable, new Uint16Array(256));
  const meta = field.variables[volume.variable];
  if (!CesiumTyphoon.mayHaveEmptyCells(opaqueAhead, meta.min, meta.max, volume.valueRange)) return undefined;
  const slack = 2 ** -11;
  const rangesOf = (levelValues, size) => CesiumTyphoon.levelCellRanges(levelValues, size, slack);
  const emptySpace = {
    ranges0: rangesOf(values.values0, values.size),
    ranges1: rangesOf(values.values1, values.size),
    opaqueAhead,
    volume: values,
  };
  const pages = values.pages;
  if (pages === undefined) return emptySpace;
  emptySpace.pageRanges0 = pages.values0.map((v, level) => v && rangesOf(v, pages.sizes[level]));
  emptySpace.pageRanges1 = pages.values1.map((v, level) => v && rangesOf(v, pages.sizes[level]));
  return emptySpace;
}

/** The levels `textures`' page tables draw from (either step), ascending. */
export function levelsDrawn(textures) {
  const levels = new Set([...textures.pageLevels0, ...textures.pageLevels1].filter((l) => l >= 0));
  return [...levels].sort((a, b) => a - b);
}
