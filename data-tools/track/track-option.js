// @ts-check
// `typhoon-tiles build --track auto | FILE`: the track the manifest carries, one point per time of the tile set.
// A file is read and checked before any tile is written; `auto` finds the centre as the wind slabs pass on their
// way to the tiles, so it reads nothing twice.
import { readFile } from "node:fs/promises";
import { basename } from "node:path";
import { DataError, UsageError } from "../errors.js";
import { trackAtTimes } from "./along-times.js";
import { readBestTrack } from "./best-track.js";
import { createCentreFinder } from "./find.js";

/**
 * @typedef {object} TrackPlan
 * @property {(variable: string, timeIndex: number, slab: Float32Array) => void} [onSlab] what sees each slab
 * @property {() => import("./along-times.js").ManifestTrack} track the manifest's track, once every slab was seen
 */

/**
 * @typedef {object} TrackField
 * @property {import("../dataset/types.js").Grid} grid
 * @property {string[]} times ISO-8601 UTC
 * @property {import("../dataset/types.js").FieldVariable[]} variables
 */

/**
 * The track plan for `--track` (`"auto"` or a file path), `--track-level` (a level in the file's vertical units;
 * default the lowest) and `--track-storm` (one storm of an IBTrACS file).
 * @param {{ track: string, level?: number, storm?: string }} flags
 * @param {TrackField} field
 * @returns {Promise<TrackPlan>}
 * @throws {UsageError} for a --track-level the data does not have; {DataError} for an unreadable or unusable file
 */
export async function planTrack(flags, field) {
  const { grid } = field;
  const timesMs = field.times.map((time) => Date.parse(time));
  if (flags.track === "auto") return foundTrack(field, levelIndex(grid, flags.level), timesMs);
  if (flags.level !== undefined) throw new UsageError("build: --track-level goes with --track auto, not a track file");
  let text;
  try {
    text = await readFile(flags.track, "utf8");
  } catch (error) {
    throw new DataError(flags.track, `cannot read the track file (${/** @type {Error} */ (error).message})`, {
      cause: error,
    });
  }
  const best = readBestTrack(flags.track, text, { storm: flags.storm });
  const bounds = {
    west: grid.longitude.start,
    east: grid.longitude.start + grid.longitude.step * (grid.longitude.count - 1),
    south: grid.latitude.start,
    north: grid.latitude.start + grid.latitude.step * (grid.latitude.count - 1),
  };
  const points = trackAtTimes(best.fixes, timesMs, bounds);
  if (points.every((point) => point === null)) {
    const span = (/** @type {number} */ a, /** @type {number} */ b) =>
      `${new Date(a).toISOString()} … ${new Date(b).toISOString()}`;
    throw new DataError(
      flags.track,
      `no time of the data (${span(timesMs[0], timesMs[timesMs.length - 1])}) has a track point inside the grid ` +
        `(${bounds.west}…${bounds.east}° E, ${bounds.south}…${bounds.north}° N): the track covers ` +
        `${span(best.fixes[0].timeMs, best.fixes[best.fixes.length - 1].timeMs)}`,
    );
  }
  const storm = best.storm === "" ? "" : `, ${best.storm}`;
  return { track: () => ({ source: `${basename(flags.track)} (${best.format}${storm})`, points }) };
}

/**
 * The index of `level` (file units) in the grid's levels; 0, the lowest, when none is given.
 * @param {import("../dataset/types.js").Grid} grid
 * @param {number | undefined} level
 */
function levelIndex(grid, level) {
  if (level === undefined) return 0;
  const index = grid.vertical.values.findIndex(
    (value) => Math.abs(value - level) <= 1e-6 * Math.max(1, Math.abs(level)),
  );
  if (index < 0) {
    throw new UsageError(
      `build: --track-level ${level} is not a level of the data (${grid.vertical.values.join(", ")} ${grid.vertical.units})`,
    );
  }
  return index;
}

/**
 * `--track auto`: the centre found at `level` from each time's u, v and speed slabs as the writer reads them.
 * @param {TrackField} field
 * @param {number} level
 * @param {number[]} timesMs
 * @returns {TrackPlan}
 */
function foundTrack(field, level, timesMs) {
  const { grid } = field;
  const byRole = (/** @type {string} */ role) => field.variables.find((v) => v.role === role)?.name;
  const names = { u: byRole("u"), v: byRole("v"), speed: byRole("speed") };
  const finder = createCentreFinder(grid);
  const cells = grid.longitude.count * grid.latitude.count;
  /** @type {(import("./along-times.js").TrackPoint | null)[]} */
  const points = timesMs.map(() => null);
  /** @type {Map<string, Float32Array>} */
  let pending = new Map();
  let pendingTime = -1;
  /** @type {TrackPlan["onSlab"]} */
  const onSlab = (variable, timeIndex, slab) => {
    const role = Object.entries(names).find(([, name]) => name === variable)?.[0];
    if (role === undefined) return;
    if (timeIndex !== pendingTime) {
      pending = new Map();
      pendingTime = timeIndex;
    }
    // Copied: the slab is the writer's, released once its tiles are cut.
    pending.set(role, slab.slice(level * cells, (level + 1) * cells));
    const [u, v, speed] = ["u", "v", "speed"].map((r) => pending.get(r));
    if (u === undefined || v === undefined || speed === undefined) return;
    const found = finder.next({ u, v, speed }, timesMs[timeIndex]);
    points[timeIndex] =
      found === null
        ? null
        : {
            longitude: found.longitude,
            latitude: found.latitude,
            maxWindMps: found.peakWindMps,
            ringPoints: found.ringPoints,
          };
    pending = new Map();
  };
  const at = `${grid.vertical.values[level]} ${grid.vertical.units}`.trim();
  const source =
    `found in the grid at ${at}: the circulation's centre around the ring of strongest wind (data-tools/track/find.js); ` +
    "maxWindMps is the strongest gridded wind there";
  return { onSlab, track: () => ({ source, points }) };
}
