import { DeveloperError } from "cesium";
import type { Context } from "../cesium/types";
import type { TyphoonField } from "../field/TyphoonField";
import type { VolumeBounds, VolumeTextures } from "../field/fieldTypes";
import type { FieldView } from "../field/viewMetrics";
import { viewRectangleDegreesOf } from "../field/viewMetrics";

/** Names of the field's wind components, found by role. */
export interface WindVariables {
  readonly u: string;
  readonly v: string;
  /** Undefined when the field has no vertical wind. */
  readonly w: string | undefined;
}

/** The field's u, v and (optional) w variables; a DeveloperError naming what the field has when u or v is missing. */
export function windVariablesOf(field: TyphoonField): WindVariables {
  const byRole = (role: string): string | undefined =>
    Object.keys(field.variables).find((name) => field.variables[name].role === role);
  const u = byRole("u");
  const v = byRole("v");
  if (u === undefined || v === undefined) {
    const has = Object.keys(field.variables)
      .map((name) => `${name} (${field.variables[name].role})`)
      .join(", ");
    throw new DeveloperError(
      `WindParticlePrimitive: the field must have variables with roles "u" and "v" (eastward and northward wind), ` +
        `but it has ${has || "none"}.`,
    );
  }
  return { u, v, w: byRole("w") };
}

function samePair(a: VolumeTextures, b: VolumeTextures): boolean {
  return a.level === b.level && a.timeIndex0 === b.timeIndex0 && a.timeIndex1 === b.timeIndex1;
}

/** This frame's wind textures, all at the same level and times. */
export interface FrameWind {
  u: VolumeTextures | undefined;
  v: VolumeTextures | undefined;
  w: VolumeTextures | undefined;
  /** Time weight of the later step per simulated second; 0 at the ends of the time range. */
  weightPerS: number;
}

/**
 * Fetches this frame's u, v (and w when `withW`) textures into `out`; false until all are on the GPU at one
 * level and pair of times (they may briefly differ while a new level streams in).
 * Performance: no allocation; may upload arriving tiles (TyphoonField.getVolumeTextures).
 */
export function frameWindInto(
  field: TyphoonField,
  frameState: FieldView & { readonly context: Context },
  names: WindVariables,
  withW: boolean,
  time: Parameters<TyphoonField["getVolumeTextures"]>[2],
  out: FrameWind,
): boolean {
  out.u = field.getVolumeTextures(frameState, names.u, time);
  out.v = field.getVolumeTextures(frameState, names.v, time);
  out.w = withW && names.w !== undefined ? field.getVolumeTextures(frameState, names.w, time) : undefined;
  const { u, v, w } = out;
  if (u === undefined || v === undefined || (withW && names.w !== undefined && w === undefined)) return false;
  if (!samePair(v, u) || (w !== undefined && !samePair(w, u))) return false;
  const spanS = (field.timesMs[u.timeIndex1] - field.timesMs[u.timeIndex0]) / 1000;
  out.weightPerS = spanS > 0 ? 1 / spanS : 0;
  return true;
}

/** Writes [west, south, east, north] of `bounds` into `out` (a uniform value), degrees. */
export function boundsInto(bounds: VolumeBounds, out: { x: number; y: number; z: number; w: number }): void {
  out.x = bounds.west;
  out.y = bounds.south;
  out.z = bounds.east;
  out.w = bounds.north;
}

const scratchView = new Float64Array(4);

/**
 * The part of the domain the camera sees, [west, south, east, north] degrees into `out` (east ≥ west, in the
 * domain's longitudes): where respawned particles go, so the density stays even in view. The whole domain when
 * the view is unknown or misses it.
 */
export function spawnRectangleInto(
  view: FieldView,
  bounds: VolumeBounds,
  out: { x: number; y: number; z: number; w: number },
): void {
  boundsInto(bounds, out);
  if (!viewRectangleDegreesOf(view, scratchView)) return;
  const south = Math.max(bounds.south, scratchView[1]);
  const north = Math.min(bounds.north, scratchView[3]);
  let viewWest = scratchView[0];
  let viewEast = scratchView[2];
  if (viewEast < viewWest) viewEast += 360;
  if (viewEast - viewWest >= 359.999) {
    viewWest = bounds.west;
    viewEast = bounds.east;
  }
  // Shift the view by whole turns to the domain's longitudes and keep the widest overlap.
  let bestWest = 0;
  let bestEast = -1;
  for (let turns = -1; turns <= 1; turns++) {
    const west = Math.max(bounds.west, viewWest + 360 * turns);
    const east = Math.min(bounds.east, viewEast + 360 * turns);
    if (east - west > bestEast - bestWest) {
      bestWest = west;
      bestEast = east;
    }
  }
  if (bestEast <= bestWest || north <= south) return;
  out.x = bestWest;
  out.y = south;
  out.z = bestEast;
  out.w = north;
}
