// typhoon-tiles build --track: the manifest carries the storm's track, found in the wind (auto) or read from a best
// track and interpolated to the tile set's times; the library's manifest reader reads it; a track file that cannot
// be used stops the build before anything is written.
import { existsSync } from "node:fs";
import { mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { run } from "../../../../data-tools/cli/build.js";
import { main } from "../../../../data-tools/cli/main.js";
import { HATO_TRACK, stormAtTime } from "../../../../data-tools/synth/track.js";
import { parseManifest } from "../../../../lib/data/manifest";
import { checkSchema } from "../tiles/schema-check.js";

const HOUR = 3_600_000;
const KM_PER_DEG = (6371 * Math.PI) / 180;
let scratch: string;
let nc: string;

function quiet() {
  return { stdout: { write: () => true }, stderr: { isTTY: false, write: () => true } };
}

beforeAll(async () => {
  scratch = await mkdtemp(join(tmpdir(), "typhoon-track-"));
  nc = join(scratch, "hato.nc");
  // Hato 6-hourly over the day before landfall, 0.25°, two levels, around its path.
  const synth = ["synth", "--out", nc, "--resolution", "0.25", "--levels", "1000,850", "--bbox", "108,15,122,26"];
  const times = ["--start", "2017-08-22T06:00:00Z", "--end", "2017-08-23T06:00:00Z", "--step", "6"];
  expect(await main([...synth, ...times])).toBe(0);
});
afterAll(async () => {
  await rm(scratch, { recursive: true, force: true });
});

/** The manifest written into `dir`: as JSON (held to docs/manifest.schema.json) and as the library reads it. */
async function manifestOf(dir: string) {
  const text = await readFile(join(dir, "manifest.json"), "utf8");
  const schema = JSON.parse(await readFile(new URL("../../../../docs/manifest.schema.json", import.meta.url), "utf8"));
  const json = JSON.parse(text);
  expect(checkSchema(schema, json)).toEqual([]);
  return { json, parsed: parseManifest(text, `file://${dir}/manifest.json`) };
}

test("--track auto finds Hato within 30 km of its own track at every step, and the library reads it", async () => {
  const out = join(scratch, "auto");
  await run([nc, "--out", out, "--track", "auto"], quiet());
  const { json, parsed } = await manifestOf(out);
  expect(json.track.source).toMatch(/^found in the grid at 1000 millibars/);
  expect(json.provenance.options.track).toBe("auto");
  expect(parsed.track?.points).toHaveLength(json.times.length);
  parsed.track!.points.forEach((point, i) => {
    const truth = stormAtTime(Date.parse(json.times[i]));
    expect(point).not.toBeNull();
    const east = (point!.longitude - truth.longitudeDeg) * Math.cos((truth.latitudeDeg * Math.PI) / 180);
    expect(KM_PER_DEG * Math.hypot(east, point!.latitude - truth.latitudeDeg)).toBeLessThan(30);
    expect(point!.maxWindMps).toBeGreaterThan(17);
  });
});

test("--track-level picks the level the centre is found at", async () => {
  const out = join(scratch, "auto-850");
  await run([nc, "--out", out, "--track", "auto", "--track-level", "850"], quiet());
  expect((await manifestOf(out)).json.track.source).toMatch(/^found in the grid at 850 millibars/);
  await expect(
    run([nc, "--out", join(scratch, "x"), "--track", "auto", "--track-level", "700"], quiet()),
  ).rejects.toThrow(/--track-level 700 is not a level of the data \(1000, 850 millibars\)/);
  await expect(run([nc, "--out", join(scratch, "x"), "--track-level", "850"], quiet())).rejects.toThrow(
    /--track-level goes with --track/,
  );
});

test("--track FILE: a best track read exactly and interpolated to the tile set's times", async () => {
  const csv = join(scratch, "hato.csv");
  const rows = HATO_TRACK.map(
    (fix) =>
      `${new Date(fix.timeMs).toISOString()},${fix.latitudeDeg},${fix.longitudeDeg},${fix.maxWindMps},${fix.centralPressureHpa}`,
  );
  await writeFile(csv, ["time,latitude,longitude,max_wind_mps,pressure_hpa", ...rows].join("\n"));
  const out = join(scratch, "file");
  await run([nc, "--out", out, "--track", csv], quiet());
  const { json, parsed } = await manifestOf(out);
  expect(json.track.source).toBe("hato.csv (CSV)");
  expect(json.provenance.options.track).toBe("hato.csv");
  parsed.track!.points.forEach((point, i) => {
    // The tile set's times are the track's fix times here (6-hourly on the hour), so the points are the fixes.
    const fix = HATO_TRACK.find((f) => f.timeMs === Date.parse(json.times[i]))!;
    expect(point).toEqual({
      longitude: fix.longitudeDeg,
      latitude: fix.latitudeDeg,
      maxWindMps: fix.maxWindMps,
      pressureHpa: fix.centralPressureHpa,
    });
  });
});

test("a track file out of the data's time range or malformed stops the build, and nothing is written", async () => {
  const early = join(scratch, "early.csv");
  await writeFile(early, "time,lat,lon\n2017-08-20T00:00:00Z,19.8,127\n2017-08-21T00:00:00Z,20,125\n");
  const out = join(scratch, "refused");
  await expect(run([nc, "--out", out, "--track", early], quiet())).rejects.toThrow(
    /early\.csv: no time of the data \(2017-08-22T06:00:00\.000Z … 2017-08-23T06:00:00\.000Z\) has a track point inside the grid .* the track covers 2017-08-20T00:00:00\.000Z … 2017-08-21T00:00:00\.000Z/,
  );
  const bad = join(scratch, "bad.csv");
  await writeFile(bad, "time,lat,lon\n2017-08-22T06:00:00Z,20.4,118.6\n2017-08-22T12:00:00Z,north,117.3\n");
  await expect(run([nc, "--out", out, "--track", bad], quiet())).rejects.toThrow(
    /bad\.csv: line 3: latitude must be a number, got "north"/,
  );
  await expect(run([nc, "--out", out, "--track", join(scratch, "missing.csv")], quiet())).rejects.toThrow(
    /missing\.csv: cannot read the track file/,
  );
  expect(existsSync(out)).toBe(false);
});

test("a track partly outside the grid or the data's times has null points there, not a made-up shift", async () => {
  // Starts 12 h after the data and leaves the grid (east of 122° E is outside it) at none of its times.
  const late = join(scratch, "late.csv");
  const fixes = HATO_TRACK.filter((f) => f.timeMs >= Date.UTC(2017, 7, 22, 18));
  await writeFile(
    late,
    [
      "time,lat,lon",
      ...fixes.map((f) => `${new Date(f.timeMs).toISOString()},${f.latitudeDeg},${f.longitudeDeg}`),
    ].join("\n"),
  );
  const out = join(scratch, "late");
  await run([nc, "--out", out, "--track", late], quiet());
  const { json } = await manifestOf(out);
  const present = json.track.points.map((p: unknown) => p !== null);
  // 06Z and 12Z come before the track's first fix (18Z).
  expect(present).toEqual([false, false, true, true, true]);
  expect(Date.parse(json.times[2]) - Date.parse(json.times[0])).toBe(12 * HOUR);
});
