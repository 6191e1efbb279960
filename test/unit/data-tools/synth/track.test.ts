import { HATO_TRACK, stormAtTime } from "../../../../data-tools/synth/track.js";

const KT = 1852 / 3600;

describe("Hato best track", () => {
  test("holds the 19 JTWC fixes in order, winds in m/s", () => {
    expect(HATO_TRACK).toHaveLength(19);
    for (let index = 1; index < HATO_TRACK.length; index++) {
      expect(HATO_TRACK[index].timeMs).toBeGreaterThan(HATO_TRACK[index - 1].timeMs);
    }
    const peak = HATO_TRACK.find((fix) => fix.timeMs === Date.UTC(2017, 7, 23, 3));
    expect(peak).toMatchObject({ latitudeDeg: 21.9, longitudeDeg: 113.6, centralPressureHpa: 948 });
    expect(peak?.maxWindMps).toBeCloseTo(100 * KT, 10);
  });

  test("at a fix the state is the fix", () => {
    const state = stormAtTime(Date.UTC(2017, 7, 22, 12));
    expect(state.latitudeDeg).toBeCloseTo(20.6, 12);
    expect(state.longitudeDeg).toBeCloseTo(117.3, 12);
    expect(state.maxWindMps).toBeCloseTo(75 * KT, 12);
    expect(state.centralPressureHpa).toBeCloseTo(967, 12);
  });

  test("between fixes it is linear in time (23/01:00 is a third of the way from 23/00 to 23/03)", () => {
    const state = stormAtTime(Date.UTC(2017, 7, 23, 1));
    expect(state.latitudeDeg).toBeCloseTo(21.5 + (21.9 - 21.5) / 3, 12);
    expect(state.longitudeDeg).toBeCloseTo(114.5 + (113.6 - 114.5) / 3, 12);
    expect(state.maxWindMps).toBeCloseTo((90 + 10 / 3) * KT, 12);
    expect(state.centralPressureHpa).toBeCloseTo(956 - 8 / 3, 12);
  });

  test("is clamped to the first and last fix outside the track", () => {
    const before = stormAtTime(Date.UTC(2017, 7, 1));
    expect(before).toMatchObject({ latitudeDeg: 19.8, longitudeDeg: 127.0, centralPressureHpa: 1007 });
    const after = stormAtTime(Date.UTC(2017, 8, 1));
    expect(after).toMatchObject({ latitudeDeg: 24.1, longitudeDeg: 104.2, centralPressureHpa: 1007 });
    expect(after.translationEastMps).toBe(stormAtTime(HATO_TRACK[18].timeMs).translationEastMps);
  });

  test("motion at 23/03 is the centred difference 23/00 → 23/06 (west-north-west at about 9 m/s)", () => {
    const state = stormAtTime(Date.UTC(2017, 7, 23, 3));
    const seconds = 6 * 3600;
    const radiusM = 6_371_000;
    const eastMps = ((112.8 - 114.5) * Math.PI * radiusM * Math.cos((21.85 * Math.PI) / 180)) / 180 / seconds;
    const northMps = ((22.2 - 21.5) * Math.PI * radiusM) / 180 / seconds;
    expect(state.translationEastMps).toBeCloseTo(eastMps, 9);
    expect(state.translationNorthMps).toBeCloseTo(northMps, 9);
    expect(Math.hypot(eastMps, northMps)).toBeGreaterThan(8);
    expect(Math.hypot(eastMps, northMps)).toBeLessThan(10);
  });

  test("motion is continuous across a fix", () => {
    const fixMs = Date.UTC(2017, 7, 22, 6);
    const justBefore = stormAtTime(fixMs - 1000);
    const justAfter = stormAtTime(fixMs + 1000);
    expect(Math.abs(justAfter.translationEastMps - justBefore.translationEastMps)).toBeLessThan(1e-3);
    expect(Math.abs(justAfter.translationNorthMps - justBefore.translationNorthMps)).toBeLessThan(1e-3);
  });
});
