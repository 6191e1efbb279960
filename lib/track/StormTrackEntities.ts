/**
 * The storm's track drawn as Cesium entities, from a tile set's `track` (docs/tiles.md, `typhoon-tiles build
 * --track`): the path on the ground, a point per time step coloured by intensity, and the storm's position now,
 * following the clock. Entities, not a primitive: they pick, show an InfoBox, and draw in every scene mode through
 * Cesium's own machinery, and a track is a few dozen points.
 */
import {
  Cartesian3,
  Color,
  ConstantProperty,
  DeveloperError,
  type Entity,
  type EntityCollection,
  HeightReference,
  JulianDate,
  SampledPositionProperty,
  TimeInterval,
  TimeIntervalCollection,
} from "cesium";
import type { ManifestTrack, TrackPoint } from "../data/manifestTypes";
import type { TyphoonField } from "../field/TyphoonField";

/** Options of {@link addStormTrack}. */
export interface StormTrackOptions {
  /** Width of the path on the ground, pixels. Default 2. */
  readonly pathWidthPx?: number;
  /** The colour of the path. Default white at 0.8 opacity. */
  readonly pathColor?: Color;
  /** Side of a step's point, pixels. Default 8; the position now is 1.6 times it. */
  readonly pointSizePx?: number;
}

/** What {@link addStormTrack} added, and how to take it away again. */
export interface StormTrackEntities {
  /** The path through every step with a point, on the ground. */
  readonly path: Entity;
  /** One per step with a point, in time order. */
  readonly steps: readonly Entity[];
  /** The storm's position at the clock's time, interpolated between steps; shown only within the track's times. */
  readonly now: Entity;
  /** Removes every entity above from the collection. */
  remove(): void;
}

/**
 * The intensity classes the points are coloured by, by maximum sustained wind (m/s): the Saffir–Simpson scale's
 * categories with tropical depression and storm below them, colours as the JTWC and NHC track maps draw them.
 */
export const TRACK_INTENSITY_CLASSES: readonly {
  readonly name: string;
  readonly minimumMps: number;
  readonly color: string;
}[] = Object.freeze([
  { name: "tropical depression", minimumMps: 0, color: "#5ebaff" },
  { name: "tropical storm", minimumMps: 17.5, color: "#00faf4" },
  { name: "category 1", minimumMps: 33, color: "#ffffcc" },
  { name: "category 2", minimumMps: 43, color: "#ffe775" },
  { name: "category 3", minimumMps: 50, color: "#ffc140" },
  { name: "category 4", minimumMps: 58, color: "#ff8f20" },
  { name: "category 5", minimumMps: 70, color: "#ff6060" },
]);

/** The intensity class of a wind, m/s (undefined: no wind known). */
export function intensityClassOf(maxWindMps: number | undefined): (typeof TRACK_INTENSITY_CLASSES)[number] | undefined {
  if (maxWindMps === undefined || !Number.isFinite(maxWindMps)) return undefined;
  let found = TRACK_INTENSITY_CLASSES[0];
  for (const c of TRACK_INTENSITY_CLASSES) if (maxWindMps >= c.minimumMps) found = c;
  return found;
}

/**
 * Adds the track of `field` (its manifest's `track`) to `entities` (a viewer's `viewer.entities`).
 * @throws DeveloperError when the tile set has no track (build it with `typhoon-tiles build --track`), or no step
 *   of it has a point.
 */
export function addStormTrack(
  entities: EntityCollection,
  field: Pick<TyphoonField, "manifest" | "times">,
  options: StormTrackOptions = {},
): StormTrackEntities {
  const track: ManifestTrack | undefined = field.manifest.track;
  if (track === undefined) {
    throw new DeveloperError(
      "addStormTrack: this tile set has no track; build it with `typhoon-tiles build … --track auto` or `--track FILE`.",
    );
  }
  const steps = track.points
    .map((point, i) => ({ point, time: JulianDate.fromIso8601(field.times[i]), iso: field.times[i] }))
    .filter((s): s is { point: TrackPoint; time: JulianDate; iso: string } => s.point !== null);
  if (steps.length === 0) throw new DeveloperError("addStormTrack: the tile set's track has no point at any time.");
  const positionOf = (p: TrackPoint) => Cartesian3.fromDegrees(p.longitude, p.latitude);
  const pointSize = options.pointSizePx ?? 8;
  const added: Entity[] = [];
  const path = entities.add({
    name: "Storm track",
    description: `Source: ${escapeHtml(track.source)}`,
    polyline: {
      positions: steps.map((s) => positionOf(s.point)),
      clampToGround: true,
      width: options.pathWidthPx ?? 2,
      material: options.pathColor ?? Color.WHITE.withAlpha(0.8),
    },
  });
  added.push(path);
  const stepEntities = steps.map(({ point, iso }) => {
    const intensity = intensityClassOf(point.maxWindMps);
    const entity = entities.add({
      name: `Storm centre ${iso}`,
      description: describe(point, iso, intensity?.name, track.source),
      position: positionOf(point),
      point: {
        pixelSize: pointSize,
        color: Color.fromCssColorString(intensity?.color ?? "#ffffff"),
        outlineColor: Color.BLACK,
        outlineWidth: 1,
        heightReference: HeightReference.CLAMP_TO_GROUND,
        // Drawn over the terrain and the volume they sit under, never hidden behind a hill.
        disableDepthTestDistance: Number.POSITIVE_INFINITY,
      },
    });
    added.push(entity);
    return entity;
  });
  const position = new SampledPositionProperty();
  for (const s of steps) position.addSample(s.time, positionOf(s.point));
  const now = entities.add({
    name: "Storm centre now",
    availability: new TimeIntervalCollection([
      new TimeInterval({ start: steps[0].time, stop: steps[steps.length - 1].time }),
    ]),
    position,
    point: {
      pixelSize: pointSize * 1.6,
      color: Color.WHITE,
      outlineColor: Color.RED,
      outlineWidth: 2,
      heightReference: HeightReference.CLAMP_TO_GROUND,
      disableDepthTestDistance: Number.POSITIVE_INFINITY,
    },
    description: new ConstantProperty(
      `The storm's centre at the clock's time, between the steps. Source: ${escapeHtml(track.source)}`,
    ),
  });
  added.push(now);
  return {
    path,
    steps: stepEntities,
    now,
    remove: () => {
      for (const entity of added) entities.remove(entity);
    },
  };
}

/** Text from a tile set, made safe to show in the InfoBox's HTML. */
function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

/** The InfoBox text of a step. */
function describe(point: TrackPoint, iso: string, intensity: string | undefined, source: string): string {
  const rows = [
    `Time: ${escapeHtml(iso)}`,
    `Centre: ${point.latitude.toFixed(2)}° N, ${point.longitude.toFixed(2)}° E`,
    point.maxWindMps === undefined ? undefined : `Maximum wind: ${point.maxWindMps.toFixed(1)} m/s (${intensity})`,
    point.pressureHpa === undefined ? undefined : `Central pressure: ${point.pressureHpa.toFixed(0)} hPa`,
    `Source: ${escapeHtml(source)}`,
  ];
  return rows.filter((row) => row !== undefined).join("<br>");
}
