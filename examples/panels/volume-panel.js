// The volume panel: variable, transfer function, interpolation, step, hybrid spacing, edges, sections and height
// exaggeration, each a TyphoonVolumePrimitive property set at run time (docs/volume.md), except the variable,
// which is fixed at construction: changing it replaces the primitive by one with the same settings.
/* global CesiumTyphoon */
import { fillSelect } from "./controls.js";
import { TRANSFER_FUNCTIONS, transferFunctionOf } from "./transfer-functions.js";

const HEIGHT_STEP_M = 100;

/**
 * The value range a variable is drawn over: wind speed on 0–50 m/s, where the sample's eyewall turns red;
 * signed variables (u, v, w) symmetric about zero so the diverging transfer function puts zero in its middle.
 */
export function valueRangeOf(field, variable) {
  const { role, min, max } = field.variables[variable];
  if (role === "speed") return [0, 50];
  const extent = Math.max(Math.abs(min), Math.abs(max));
  return [-extent, extent];
}

/** Puts a volume of `variable` in place of `layers.volume`, with all of its run-time settings. */
function replaceVolume(viewer, layers, variable) {
  const old = layers.volume;
  const next = new CesiumTyphoon.TyphoonVolumePrimitive({
    field: old.field,
    variable,
    valueRange: valueRangeOf(old.field, variable),
    show: old.show,
    interpolation: old.interpolation,
    hybridSpacing: old.hybridSpacing,
    stepVoxels: old.stepVoxels,
    maximumSamples: old.maximumSamples,
    earlyTerminationAlpha: old.earlyTerminationAlpha,
    jitter: old.jitter,
    heightExaggeration: old.heightExaggeration,
    colorStops: old.colorStops,
    opacityStops: old.opacityStops,
    clip: old.clip,
    edges: old.edges,
    silhouette: old.silhouette,
    fusion: old.fusion,
    fusionLambda: old.fusionLambda,
  });
  const primitives = viewer.scene.primitives;
  let index = 0;
  while (primitives.get(index) !== old) index++;
  primitives.add(next, index);
  primitives.remove(old); // the collection destroys it
  layers.volume = next;
  window.volume = next;
}

/**
 * The domain's outer edges: longitude and latitude of the outer cell faces (whole grid steps apart, so a slider
 * reaches both), heights of the first and last levels rounded out to the height sliders' 100 m step.
 */
function domainOf(field) {
  const { longitude, latitude, heights } = field.grid;
  return {
    west: longitude.start - longitude.step / 2,
    east: longitude.start + (longitude.count - 0.5) * longitude.step,
    south: latitude.start - latitude.step / 2,
    north: latitude.start + (latitude.count - 0.5) * latitude.step,
    minimumHeightM: Math.floor(heights[0] / HEIGHT_STEP_M) * HEIGHT_STEP_M,
    maximumHeightM: Math.ceil(heights[heights.length - 1] / HEIGHT_STEP_M) * HEIGHT_STEP_M,
  };
}

/** One axis of the sections: a pair of sliders whose lower and upper values bound the volume's clip on that axis. */
function sectionControls(layers, domain, [low, high], [lowId, highId], step, format) {
  for (const id of [lowId, highId])
    Object.assign(document.getElementById(id), { min: domain[low], max: domain[high], step });
  const value = (id) => Number(document.getElementById(id).value);
  const apply = () => {
    const [from, to] = [value(lowId), value(highId)].sort((a, b) => a - b);
    // A side at the data's edge is left out of the clip, which then keeps the data's own edge.
    const clip = { ...layers.volume.clip, [low]: from, [high]: to };
    if (from <= domain[low]) delete clip[low];
    if (to >= domain[high]) delete clip[high];
    layers.volume.clip = clip;
  };
  return [
    { id: lowId, param: lowId, read: () => String(layers.volume.clip[low] ?? domain[low]), apply, format },
    { id: highId, param: highId, read: () => String(layers.volume.clip[high] ?? domain[high]), apply, format },
  ];
}

/**
 * @param {import("cesium").Viewer} viewer
 * @param {{ volume: any, particles: any }} layers the primitives shown; `volume` is replaced when the variable changes
 * @returns {import("./controls.js").Control[]}
 */
export function volumeControls(viewer, layers) {
  const field = layers.volume.field;
  const domain = domainOf(field);
  fillSelect(
    "volume-variable",
    Object.entries(field.variables).map(([name, meta]) => ({ value: name, label: `${name}: ${meta.longName}` })),
  );
  fillSelect(
    "volume-transfer-function",
    Object.entries(TRANSFER_FUNCTIONS).map(([name, { label }]) => ({ value: name, label })),
  );
  fillSelect(
    "volume-interpolation",
    Object.keys(CesiumTyphoon.INTERPOLATION_CODES).map((mode) => ({ value: mode })),
  );
  const degrees = (value) => `${Number(value).toFixed(2)}°`;
  const kilometres = (value) => `${(Number(value) / 1000).toFixed(1)} km`;
  return [
    {
      id: "volume-show",
      param: "volume",
      read: () => String(layers.volume.show),
      apply: (value) => (layers.volume.show = value === "true"),
    },
    {
      id: "volume-variable",
      param: "variable",
      read: () => layers.volume.variable,
      apply: (value) => value !== layers.volume.variable && replaceVolume(viewer, layers, value),
    },
    {
      id: "volume-transfer-function",
      param: "tf",
      read: () => transferFunctionOf(layers.volume),
      apply: (value) => {
        layers.volume.colorStops = TRANSFER_FUNCTIONS[value].colorStops;
        layers.volume.opacityStops = TRANSFER_FUNCTIONS[value].opacityStops;
      },
    },
    {
      id: "volume-interpolation",
      param: "interpolation",
      read: () => layers.volume.interpolation,
      apply: (value) => (layers.volume.interpolation = value),
    },
    {
      id: "volume-step",
      param: "step",
      read: () => String(layers.volume.stepVoxels),
      apply: (value) => (layers.volume.stepVoxels = Number(value)),
      format: (value) => `${value} voxel`,
    },
    {
      id: "volume-hybrid-spacing",
      param: "spacing",
      read: () => String(layers.volume.hybridSpacing),
      apply: (value) => (layers.volume.hybridSpacing = Number(value)),
      enabled: () => layers.volume.interpolation === "hybrid",
    },
    {
      id: "volume-edges",
      param: "edges",
      read: () => String(layers.volume.edges.enabled),
      apply: (value) => (layers.volume.edges = { enabled: value === "true" }),
    },
    {
      id: "volume-edge-threshold",
      param: "edgeThreshold",
      read: () => String(layers.volume.edges.threshold),
      apply: (value) => (layers.volume.edges = { threshold: Number(value) }),
      enabled: () => layers.volume.edges.enabled,
    },
    ...sectionControls(
      layers,
      domain,
      ["west", "east"],
      ["clip-west", "clip-east"],
      field.grid.longitude.step,
      degrees,
    ),
    ...sectionControls(
      layers,
      domain,
      ["south", "north"],
      ["clip-south", "clip-north"],
      field.grid.latitude.step,
      degrees,
    ),
    ...sectionControls(
      layers,
      domain,
      ["minimumHeightM", "maximumHeightM"],
      ["clip-bottom", "clip-top"],
      HEIGHT_STEP_M,
      kilometres,
    ),
    {
      id: "height-exaggeration",
      param: "exaggeration",
      read: () => String(layers.volume.heightExaggeration),
      // Both layers take the same factor, or the particles would fly above or below the volume they fuse with.
      apply: (value) => {
        layers.volume.heightExaggeration = Number(value);
        layers.particles.setOptions({ heightExaggeration: Number(value) });
      },
      format: (value) => `${value}×`,
    },
  ];
}
