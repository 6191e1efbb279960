// Track files fuzzed as the NetCDF readers are: seeded random corruptions of a plain CSV, an ATCF b-deck and an
// IBTrACS CSV of Hato's best track. Whatever comes in, readBestTrack either returns a track that makes sense
// (fixes strictly in time order, positions inside the world, winds finite) or throws a DataError naming the file:
// no other exception, no hang.
import { DataError } from "../../../../data-tools/errors.js";
import { HATO_TRACK } from "../../../../data-tools/synth/track.js";
import { readBestTrack } from "../../../../data-tools/track/best-track.js";
import { prng } from "../../../support/fuzz/cases.js";

const CASES_PER_FORMAT = 700;

const stamp = (ms: number) => new Date(ms).toISOString().replace(/[-T:]/g, "").slice(0, 10);
const SOURCES = {
  "t.csv": [
    "time,latitude,longitude,max_wind_mps,pressure_hpa",
    ...HATO_TRACK.map(
      (f) =>
        `${new Date(f.timeMs).toISOString()},${f.latitudeDeg},${f.longitudeDeg},${f.maxWindMps},${f.centralPressureHpa}`,
    ),
  ].join("\n"),
  "b.dat": HATO_TRACK.map(
    (f) =>
      `WP, 15, ${stamp(f.timeMs)},   , BEST,   0, ${Math.round(f.latitudeDeg * 10)}N, ${Math.round(f.longitudeDeg * 10)}E, 90, ${f.centralPressureHpa}, TY, 34, NEQ`,
  ).join("\n"),
  "i.csv": [
    "SID,SEASON,NAME,ISO_TIME,LAT,LON,WMO_WIND,WMO_PRES,USA_WIND,USA_PRES",
    " ,Year, , ,degrees_north,degrees_east,kts,mb,kts,mb",
    ...HATO_TRACK.map(
      (f) =>
        `2017229N19130,2017,HATO,${new Date(f.timeMs).toISOString().replace("T", " ").slice(0, 19)},${f.latitudeDeg},${f.longitudeDeg}, , ,90,${f.centralPressureHpa}`,
    ),
  ].join("\n"),
};
const ALPHABET = '0123456789,.-+:TZNSEW \n"aZ';

function mutate(text: string, next: () => number): string {
  let out = text;
  const edits = 1 + Math.floor(next() * 4);
  for (let e = 0; e < edits; e++) {
    const at = Math.floor(next() * out.length);
    const kind = Math.floor(next() * 6);
    const char = ALPHABET[Math.floor(next() * ALPHABET.length)];
    if (kind === 0) out = out.slice(0, at) + out.slice(at + 1);
    else if (kind === 1) out = out.slice(0, at) + char + out.slice(at);
    else if (kind === 2) out = out.slice(0, at) + char + out.slice(at + 1);
    else if (kind === 3) out = out.slice(0, at);
    else if (kind === 4) {
      const lines = out.split("\n");
      const line = Math.floor(next() * lines.length);
      lines.splice(line, 0, lines[Math.floor(next() * lines.length)]);
      out = lines.join("\n");
    } else
      out =
        out.slice(0, at) +
        out
          .slice(at, at + 40)
          .split("")
          .reverse()
          .join("") +
        out.slice(at + 40);
  }
  return out;
}

test.each(Object.keys(SOURCES))("%s corrupted: a sensible track or a DataError, nothing else", (file) => {
  const next = prng(20170823 + file.length);
  const outcomes = { read: 0, refused: 0 };
  for (let n = 0; n < CASES_PER_FORMAT; n++) {
    const text = mutate(SOURCES[file as keyof typeof SOURCES], next);
    let track;
    try {
      track = readBestTrack(file, text);
    } catch (error) {
      if (!(error instanceof DataError)) throw new Error(`case ${n}: ${String(error)} for\n${text}`);
      expect((error as DataError).file).toBe(file);
      outcomes.refused++;
      continue;
    }
    outcomes.read++;
    track.fixes.forEach((fix, i) => {
      expect(Number.isFinite(fix.timeMs)).toBe(true);
      if (i > 0) expect(fix.timeMs).toBeGreaterThan(track.fixes[i - 1].timeMs);
      expect(Math.abs(fix.latitudeDeg)).toBeLessThanOrEqual(90);
      expect(fix.longitudeDeg).toBeGreaterThanOrEqual(-180);
      expect(fix.longitudeDeg).toBeLessThanOrEqual(360);
      if (fix.maxWindMps !== undefined) expect(Number.isFinite(fix.maxWindMps)).toBe(true);
    });
  }
  console.log(`${file}: ${outcomes.read} read, ${outcomes.refused} refused`);
  // Both outcomes happen: the corruptions reach past what the reader shrugs off.
  expect(outcomes.read).toBeGreaterThan(0);
  expect(outcomes.refused).toBeGreaterThan(0);
});
