import { mkdtemp, mkdir, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { DataError } from "../../../../data-tools/errors.js";
import { openNetCDF } from "../../../../data-tools/readers/open.js";
import { fixture } from "./fixture-formulas.js";

let dir: string;
beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), "typhoon-readers-"));
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

async function expectDataError(promise: Promise<unknown>, message: RegExp) {
  const error = await promise.then(
    () => null,
    (reason: unknown) => reason,
  );
  expect(error).toBeInstanceOf(DataError);
  expect((error as DataError).message).toMatch(message);
  expect((error as DataError).message).not.toContain("\n");
}

describe("openNetCDF format sniffing", () => {
  it.each([
    ["era5-legacy.nc", "netcdf3-64bit-offset"],
    ["uwnd.nc", "netcdf3-classic"],
    ["cdf5.nc", "netcdf3-64bit-data"],
    ["era5-cds-new.nc", "netcdf4"],
  ])("recognises %s as %s", async (name, format) => {
    const file = await openNetCDF(fixture(name));
    expect(file.format).toBe(format);
    await file.close();
  });

  it("rejects a file that is neither NetCDF nor HDF5, naming its first bytes", async () => {
    const path = join(dir, "page.nc");
    await writeFile(path, "<!DOCTYPE html><html>");
    await expectDataError(openNetCDF(path), /page\.nc: not a NetCDF or HDF5 file \(starts with "<!DOCTYP"\)$/);
  });

  it("rejects a missing file, a folder that is no Zarr store and an empty file", async () => {
    await expectDataError(openNetCDF(join(dir, "absent.nc")), /absent\.nc: no such file or folder$/);
    await mkdir(join(dir, "folder.nc"));
    await expectDataError(
      openNetCDF(join(dir, "folder.nc")),
      /folder\.nc: has no Zarr metadata \(no zarr\.json, \.zmetadata or \.zgroup in this folder\)$/,
    );
    await writeFile(join(dir, "empty.nc"), "");
    await expectDataError(openNetCDF(join(dir, "empty.nc")), /empty\.nc: is empty \(0 bytes\)/);
  });
});

describe("truncated files", () => {
  it("reports the NetCDF3 variable whose data runs past the end of the file", async () => {
    const bytes = await readFile(fixture("era5-legacy.nc"));
    const path = join(dir, "legacy-cut.nc");
    await writeFile(path, bytes.subarray(0, bytes.length - 1000));
    await expectDataError(
      openNetCDF(path),
      new RegExp(
        `legacy-cut\\.nc: truncated: variable "\\w+" needs bytes up to ${bytes.length} but the file has ${bytes.length - 1000}$`,
      ),
    );
  });

  it("reports a NetCDF3 header cut short", async () => {
    const bytes = await readFile(fixture("era5-legacy.nc"));
    const path = join(dir, "legacy-header.nc");
    await writeFile(path, bytes.subarray(0, 200));
    await expectDataError(openNetCDF(path), /legacy-header\.nc: truncated: the NetCDF3 header ends past the end/);
  });

  it("reports a NetCDF4 file cut short from its superblock", async () => {
    const bytes = await readFile(fixture("era5-cds-new.nc"));
    const path = join(dir, "cds-cut.nc");
    await writeFile(path, bytes.subarray(0, 20000));
    await expectDataError(
      openNetCDF(path),
      new RegExp(`cds-cut\\.nc: truncated: the HDF5 superblock records ${bytes.length} bytes but the file has 20000$`),
    );
  });
});

describe.each(["era5-legacy.nc", "era5-cds-new.nc"])("bad reads of %s", (name) => {
  it("names the file and the unknown variable", async () => {
    const file = await openNetCDF(fixture(name));
    await expectDataError(file.read("wind"), /: no variable "wind" \(the file has: .*\bu\b.*\)$/);
    await expectDataError(file.readCoordinate("speed"), /no variable "speed"/);
    await file.close();
  });

  it("rejects slabs outside the shape, of the wrong rank or not integers", async () => {
    const file = await openNetCDF(fixture(name));
    await expectDataError(
      file.read("u", [0, 0, 0, 20], [1, 1, 1, 2]),
      /variable "u": start \[0,0,0,20\] count \[1,1,1,2\] is outside its shape \[3,4,21,21\]/,
    );
    await expectDataError(file.read("u", [3, 0, 0, 0], [1, 1, 1, 1]), /outside its shape/);
    await expectDataError(file.read("u", [-1, 0, 0, 0], [1, 1, 1, 1]), /outside its shape/);
    await expectDataError(file.read("u", [0, 0, 0], [1, 1, 1]), /outside its shape/);
    await expectDataError(file.read("u", [0, 0, 0, 0.5], [1, 1, 1, 1]), /outside its shape/);
    await expectDataError(file.readCoordinate("u"), /variable "u" has 4 dimensions; a coordinate has 1/);
    expect((await file.read("u", [0, 0, 0, 0], [1, 0, 1, 1])).length).toBe(0);
    await file.close();
  });
});

it("refuses to decode a string variable as numbers", async () => {
  const file = await openNetCDF(fixture("era5-cds-new.nc"));
  await expectDataError(file.read("expver"), /variable "expver" holds strings, not numbers/);
  await file.close();
});
