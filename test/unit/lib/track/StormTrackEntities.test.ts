// The storm track's entities without a viewer: a real EntityCollection, the path through the steps that have a
// point, a point per step coloured by intensity, the position now interpolated between steps and shown only within
// the track's times, remove() taking every one away, and clear errors for a tile set without a track.
import { Cartesian3, Cartographic, Color, EntityCollection, JulianDate } from "cesium";
import type { ManifestTrack } from "../../../../lib/data/manifestTypes";
import { addStormTrack, intensityClassOf } from "../../../../lib/track/StormTrackEntities";

const TIMES = ["2017-08-22T18:00:00Z", "2017-08-23T00:00:00Z", "2017-08-23T06:00:00Z", "2017-08-23T12:00:00Z"];
const TRACK: ManifestTrack = {
  source: "bwp152017.dat (ATCF b-deck, WP15) <b>",
  points: [
    { longitude: 115.9, latitude: 21.0, maxWindMps: 41.2, pressureHpa: 963 },
    { longitude: 114.5, latitude: 21.5, maxWindMps: 46.3 },
    { longitude: 112.8, latitude: 22.2, maxWindMps: 10 },
    null,
  ],
};
const field = (track: ManifestTrack | undefined) => ({ manifest: { track } as never, times: TIMES });

test("a path, a point per step with a point, and the storm now following the clock", () => {
  const entities = new EntityCollection();
  const added = addStormTrack(entities, field(TRACK));
  expect(entities.values).toHaveLength(1 + 3 + 1);
  expect(added.steps).toHaveLength(3);
  const time = JulianDate.fromIso8601(TIMES[0]);
  expect(added.path.polyline!.positions!.getValue(time)).toHaveLength(3);
  // Colours by intensity: category 1 (41.2 m/s), category 2 (46.3), tropical depression (10).
  const colors = added.steps.map((e) => e.point!.color!.getValue(time) as Color);
  expect(colors.map((c) => c.toCssHexString())).toEqual(["#ffffcc", "#ffe775", "#5ebaff"]);
  // Halfway between the first two steps the position now is halfway along (linear in ECEF, close to it on the map).
  const half = JulianDate.fromIso8601("2017-08-22T21:00:00Z");
  const now = Cartographic.fromCartesian(added.now.position!.getValue(half) as Cartesian3);
  expect((now.longitude * 180) / Math.PI).toBeCloseTo(115.2, 1);
  expect((now.latitude * 180) / Math.PI).toBeCloseTo(21.25, 1);
  // Shown only within the track's times: not after its last point (12Z has none).
  expect(added.now.isAvailable(half)).toBe(true);
  expect(added.now.isAvailable(JulianDate.fromIso8601(TIMES[3]))).toBe(false);
  // Text from the tile set is escaped in the InfoBox.
  expect(added.path.description!.getValue(time)).toBe("Source: bwp152017.dat (ATCF b-deck, WP15) &#60;b&#62;");
  expect(added.steps[0].description!.getValue(time)).toMatch(
    /Maximum wind: 41\.2 m\/s \(category 1\)<br>Central pressure: 963 hPa/,
  );
  added.remove();
  expect(entities.values).toHaveLength(0);
});

test("intensity classes by maximum wind, and a tile set without a track refused", () => {
  expect(intensityClassOf(17.4)?.name).toBe("tropical depression");
  expect(intensityClassOf(17.5)?.name).toBe("tropical storm");
  expect(intensityClassOf(72)?.name).toBe("category 5");
  expect(intensityClassOf(undefined)).toBeUndefined();
  const entities = new EntityCollection();
  expect(() => addStormTrack(entities, field(undefined))).toThrow(
    /no track; build it with `typhoon-tiles build … --track auto`/,
  );
  expect(() => addStormTrack(entities, field({ source: "x", points: [null, null, null, null] }))).toThrow(
    /no point at any time/,
  );
  expect(entities.values).toHaveLength(0);
});
