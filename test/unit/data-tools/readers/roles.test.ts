import { openNetCDF } from "../../../../data-tools/readers/open.js";
import { detectRoles } from "../../../../data-tools/readers/roles.js";
import type { Variable } from "../../../../data-tools/readers/types.js";
import { fixture } from "./fixture-formulas.js";

async function rolesOf(name: string) {
  const file = await openNetCDF(fixture(name));
  try {
    return detectRoles(file);
  } finally {
    await file.close();
  }
}

function variable(
  name: string,
  attributes: Variable["attributes"] = {},
  dimensions = ["time", "lat", "lon"],
): Variable {
  return { name, dimensions, shape: dimensions.map(() => 2), type: "float", attributes };
}

describe("detectRoles on the fixtures", () => {
  it("reads ERA5 from the CDS by standard_name; scalar number and expver get no role", async () => {
    expect(await rolesOf("era5-cds-new.nc")).toEqual({
      valid_time: "time",
      pressure_level: "vertical",
      latitude: "latitude",
      longitude: "longitude",
      u: "u",
      v: "v",
      w: "omega",
      z: "geopotential",
    });
  });

  it("reads NCEP, height-level and ensemble files", async () => {
    expect(await rolesOf("uwnd.nc")).toEqual({
      level: "vertical",
      lat: "latitude",
      lon: "longitude",
      time: "time",
      uwnd: "u",
    });
    expect(await rolesOf("height-levels.nc")).toEqual({
      time: "time",
      height: "vertical",
      lat: "latitude",
      lon: "longitude",
      U: "u",
      V: "v",
    });
    expect(await rolesOf("ensemble.nc")).toMatchObject({ number: "ensemble", u: "u", v: "v" });
    expect(await rolesOf("single-level.nc")).toMatchObject({ u10: "u", v10: "v", time: "time" });
  });
});

describe("detectRoles fallbacks", () => {
  it("uses common names when there is no standard_name", () => {
    const names = ["u", "uwnd", "U", "u10", "v", "vwnd", "V", "v10", "omega", "ws", "speed", "hgt", "temp"];
    const roles = detectRoles({ variables: names.map((name) => variable(name)) });
    expect(roles).toEqual({
      u: "u",
      uwnd: "u",
      U: "u",
      u10: "u",
      v: "v",
      vwnd: "v",
      V: "v",
      v10: "v",
      omega: "omega",
      ws: "speed",
      speed: "speed",
      hgt: "geopotential-height",
    });
  });

  it("lets units settle w versus omega and z versus geopotential height", () => {
    const roles = detectRoles({
      variables: [
        variable("w", { units: "Pa s**-1" }),
        variable("W", { units: "m/s" }),
        variable("z", { units: "m**2 s**-2" }),
        variable("Z", { units: "gpm" }),
        variable("speed10", { standard_name: "wind_speed" }),
        variable("wz", { standard_name: "upward_air_velocity" }),
        variable("gz", { standard_name: "geopotential_height" }),
      ],
    });
    expect(roles).toEqual({
      w: "omega",
      W: "w",
      z: "geopotential",
      Z: "geopotential-height",
      speed10: "speed",
      wz: "w",
      gz: "geopotential-height",
    });
  });

  it("recognises axes by units and calls other coordinate variables extra", () => {
    const roles = detectRoles({
      variables: [
        variable("x", { units: "degrees_east" }, ["x"]),
        variable("y", { units: "degree_north" }, ["y"]),
        variable("t", { units: "days since 2000-01-01" }, ["t"]),
        variable("p", { units: "millibar" }, ["p"]),
        variable("bnds", {}, ["bnds"]),
        variable("lat", { units: "degrees_north" }),
      ],
    });
    expect(roles).toEqual({ x: "longitude", y: "latitude", t: "time", p: "vertical", bnds: "extra" });
  });
});
