// An in-memory NetCDF file with the reader's interface (data-tools/readers/types.js).
// Data variables are functions of their index tuple, so a test states its field as a
// formula and checks the normalised slabs against that formula. Every read is logged
// so tests can check that only the needed hyperslab was asked for.
import { DataError } from "../../../../data-tools/errors.js";

type Attributes = Record<string, string | number | number[]>;

export interface FakeVariable {
  name: string;
  dimensions: string[];
  attributes?: Attributes;
  type?: string;
  /** Coordinate values, or a function of the index along each dimension. */
  values: ArrayLike<number> | ((index: number[]) => number);
}

export interface FakeRead {
  name: string;
  start: number[];
  count: number[];
}

export interface FakeFile {
  path: string;
  format: string;
  dimensions: { name: string; size: number; unlimited: boolean }[];
  globalAttributes: Attributes;
  variables: { name: string; dimensions: string[]; shape: number[]; type: string; attributes: Attributes }[];
  readRaw(name: string, start?: number[], count?: number[]): Promise<Float64Array>;
  read(name: string, start?: number[], count?: number[]): Promise<Float32Array>;
  readCoordinate(name: string): Promise<Float64Array>;
  close(): Promise<void>;
  reads: FakeRead[];
  closed: boolean;
}

export function fakeFile(path: string, dimensions: Record<string, number>, variables: FakeVariable[]): FakeFile {
  const byName = new Map(variables.map((variable) => [variable.name, variable]));
  const shapeOf = (variable: FakeVariable) => variable.dimensions.map((dimension) => dimensions[dimension]);
  const file: FakeFile = {
    path,
    format: "netcdf4",
    dimensions: Object.entries(dimensions).map(([name, size]) => ({ name, size, unlimited: false })),
    globalAttributes: {},
    variables: variables.map((variable) => ({
      name: variable.name,
      dimensions: variable.dimensions,
      shape: shapeOf(variable),
      type: variable.type ?? "float",
      attributes: variable.attributes ?? {},
    })),
    reads: [],
    closed: false,
    async readRaw(name, start, count) {
      const variable = byName.get(name);
      if (!variable) throw new DataError(path, `no variable "${name}"`);
      const shape = shapeOf(variable);
      const first = start ?? shape.map(() => 0);
      const lengths = count ?? shape;
      shape.forEach((size, axis) => {
        if (first[axis] < 0 || lengths[axis] < 0 || first[axis] + lengths[axis] > size) {
          throw new Error(`fake ${path}: ${name} start [${first}] count [${lengths}] outside [${shape}]`);
        }
      });
      file.reads.push({ name, start: [...first], count: [...lengths] });
      const total = lengths.reduce((product, length) => product * length, 1);
      const out = new Float64Array(total);
      const index = new Array(shape.length).fill(0);
      for (let flat = 0; flat < total; flat++) {
        let rest = flat;
        for (let axis = shape.length - 1; axis >= 0; axis--) {
          index[axis] = first[axis] + (rest % lengths[axis]);
          rest = Math.floor(rest / lengths[axis]);
        }
        const values = variable.values;
        out[flat] = typeof values === "function" ? values(index) : values[index[0] ?? 0];
      }
      return out;
    },
    async read(name, start, count) {
      return Float32Array.from(await file.readRaw(name, start, count));
    },
    async readCoordinate(name) {
      const variable = byName.get(name);
      if (!variable) throw new DataError(path, `no variable "${name}"`);
      return file.readRaw(name);
    },
    async close() {
      file.closed = true;
    },
  };
  return file;
}

/** A coordinate variable named after its dimension. */
export function coordinate(name: string, values: number[], attributes: Attributes): FakeVariable {
  return { name, dimensions: [name], attributes, values, type: "double" };
}

/** start, start + step, … (count values). */
export function range(start: number, step: number, count: number): number[] {
  return Array.from({ length: count }, (_, index) => start + index * step);
}

/** Role detection by standard_name, for the fake files (the real one is data-tools/readers/roles.js). */
export function rolesByStandardName(file: { variables: { name: string; attributes: Attributes }[] }) {
  const roles: Record<string, string> = {};
  const known: Record<string, string> = {
    eastward_wind: "u",
    northward_wind: "v",
    lagrangian_tendency_of_air_pressure: "omega",
    upward_air_velocity: "w",
    wind_speed: "speed",
    geopotential: "geopotential",
  };
  for (const variable of file.variables) {
    const role = known[String(variable.attributes.standard_name)];
    if (role) roles[variable.name] = role;
  }
  return roles;
}
