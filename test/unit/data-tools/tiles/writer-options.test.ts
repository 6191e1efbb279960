import { readdir } from "node:fs/promises";
import { join } from "node:path";
import { UsageError } from "../../../../data-tools/errors.js";
import { writeTileSet } from "../../../../data-tools/tiles/writer.js";
import { analyticOptions, scratchFolder, testGrid } from "./synthetic.js";

let scratch: Awaited<ReturnType<typeof scratchFolder>>;
beforeAll(async () => {
  scratch = await scratchFolder();
});
afterAll(async () => {
  await scratch.remove();
});

type Options = ReturnType<typeof analyticOptions>;

test.each([
  ["bits 12", (o: Options) => ({ ...o, bits: 12 }), "--bits must be 8 or 16, got 12"],
  [
    "a north→south latitude",
    (o: Options) => ({ ...o, grid: { ...o.grid, latitude: { start: 30, step: -0.25, count: 10 } } }),
    "writeTileSet: grid.latitude.step must be a positive number of degrees (west→east, south→north), got -0.25",
  ],
  [
    "descending heights",
    (o: Options) => ({ ...o, grid: { ...o.grid, heights: [762.3, 323.4, 110.8] } }),
    "writeTileSet: grid.heights must be strictly ascending, but [0] = 762.3 and [1] = 323.4",
  ],
  [
    "level values that do not match the heights",
    (o: Options) => ({ ...o, grid: { ...o.grid, vertical: { ...o.grid.vertical, values: [1000] } } }),
    "writeTileSet: grid.vertical.values has 1 levels, grid.heights 3",
  ],
  [
    "a local time",
    (o: Options) => ({ ...o, times: ["2017-08-22 08:00"] }),
    'writeTileSet: times[0] is "2017-08-22 08:00", not an ISO-8601 UTC time like 2017-08-22T00:00:00Z',
  ],
  [
    "times out of order",
    (o: Options) => ({ ...o, times: ["2017-08-22T03:00:00Z", "2017-08-22T00:00:00Z"] }),
    "writeTileSet: times must be strictly ascending, but [0] = 2017-08-22T03:00:00Z and [1] = 2017-08-22T00:00:00Z",
  ],
  [
    "a variable name that would leave its folder",
    (o: Options) => ({ ...o, variables: [{ name: "../u", units: "m s-1", role: "u" as const }] }),
    'writeTileSet: variables[0].name "../u" must be letters, digits, "_", "." or "-" (it names a folder)',
  ],
  [
    "a variable listed twice",
    (o: Options) => ({ ...o, variables: [o.variables[0], o.variables[0]] }),
    'writeTileSet: variable "u" is listed twice',
  ],
])("%s is a usage error, and nothing is written", async (_, edit, message) => {
  const out = join(scratch.dir, "tiles");
  const run = writeTileSet(edit(analyticOptions(out, testGrid(8, 6), 16)) as Options);
  await expect(run).rejects.toBeInstanceOf(UsageError);
  await expect(run).rejects.toThrow(message);
  expect(await readdir(scratch.dir)).toEqual([]);
});
