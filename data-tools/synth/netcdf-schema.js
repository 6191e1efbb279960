// @ts-check
// The description of a NetCDF file that both writers take: dimensions,
// attributes and variables in the classic data model, checked once up front.

/** @typedef {"byte" | "char" | "short" | "int" | "float" | "double"} NcType */

/**
 * A dimension; `size: null` is the UNLIMITED (record) dimension.
 * @typedef {{ name: string, size: number | null }} NcDimension
 */

/**
 * An attribute: a string for type "char", numbers otherwise.
 * @typedef {{ name: string, type: NcType, value: string | number | ArrayLike<number> }} NcAttribute
 */

/**
 * A variable; a record variable has the UNLIMITED dimension first.
 * @typedef {{ name: string, type: NcType, dimensions: string[], attributes?: NcAttribute[] }} NcVariable
 */

/** @typedef {{ dimensions: NcDimension[], attributes?: NcAttribute[], variables: NcVariable[] }} NcSchema */

/** Values of a variable: a typed or plain array of numbers, or a string for type "char". */
/** @typedef {ArrayLike<number> | string} NcData */

/**
 * What to write: the fixed variables by name, then the records in order.
 * @typedef {{ fixed: Record<string, NcData>, records: Iterable<Record<string, NcData>> }} NcContent
 */

/** The types, in the order of their NetCDF type codes (1 … 6). */
export const NC_TYPES = /** @type {const} */ (["byte", "char", "short", "int", "float", "double"]);

/**
 * Checks names, dimension references and the place of the record dimension;
 * throws an Error naming the first problem.
 * @param {NcSchema} schema
 */
export function checkSchema(schema) {
  /** @param {string} name @param {string} what */
  const checkName = (name, what) => {
    if (typeof name !== "string" || name.length === 0 || name.includes("/") || name !== name.trim()) {
      throw new Error(`${what} name ${JSON.stringify(name)} is not a valid NetCDF name`);
    }
  };
  /** @param {NcAttribute[] | undefined} attributes @param {string} owner */
  const checkAttributes = (attributes, owner) => {
    for (const attribute of attributes ?? []) {
      checkName(attribute.name, `attribute of ${owner}`);
      if (!NC_TYPES.includes(attribute.type))
        throw new Error(`attribute ${attribute.name}: unknown type ${attribute.type}`);
      if ((attribute.type === "char") !== (typeof attribute.value === "string")) {
        throw new Error(`attribute ${attribute.name}: type char takes a string and only char does`);
      }
    }
  };
  const names = schema.dimensions.map((dimension) => dimension.name);
  schema.dimensions.forEach((dimension) => checkName(dimension.name, "dimension"));
  if (new Set(names).size !== names.length) throw new Error("two dimensions share a name");
  const unlimited = schema.dimensions.filter((dimension) => dimension.size === null);
  if (unlimited.length > 1) throw new Error("NetCDF allows one UNLIMITED dimension");
  for (const dimension of schema.dimensions) {
    if (dimension.size !== null && !(Number.isInteger(dimension.size) && dimension.size > 0)) {
      throw new Error(`dimension ${dimension.name}: size must be a positive integer, got ${dimension.size}`);
    }
  }
  checkAttributes(schema.attributes, "the file");
  const variableNames = new Set();
  for (const variable of schema.variables) {
    checkName(variable.name, "variable");
    if (variableNames.has(variable.name)) throw new Error(`two variables are named ${variable.name}`);
    variableNames.add(variable.name);
    if (!NC_TYPES.includes(variable.type)) throw new Error(`variable ${variable.name}: unknown type ${variable.type}`);
    variable.dimensions.forEach((name, index) => {
      const dimension = schema.dimensions.find((candidate) => candidate.name === name);
      if (!dimension) throw new Error(`variable ${variable.name}: no dimension ${name}`);
      if (dimension.size === null && index !== 0) {
        throw new Error(`variable ${variable.name}: the UNLIMITED dimension ${name} must come first`);
      }
    });
    checkAttributes(variable.attributes, variable.name);
  }
}

/**
 * Whether a variable is a record variable (its first dimension is UNLIMITED).
 * @param {NcSchema} schema
 * @param {NcVariable} variable
 */
export function isRecordVariable(schema, variable) {
  const first = schema.dimensions.find((dimension) => dimension.name === variable.dimensions[0]);
  return first !== undefined && first.size === null;
}

/**
 * Values per fixed variable, or per record of a record variable.
 * @param {NcSchema} schema
 * @param {NcVariable} variable
 */
export function valuesPerSlab(schema, variable) {
  let count = 1;
  for (const name of variable.dimensions) {
    const size = schema.dimensions.find((dimension) => dimension.name === name)?.size ?? null;
    if (size !== null) count *= size;
  }
  return count;
}

/** Integer ranges that a plain-array value must fit before it is stored. */
const INTEGER_RANGES = { byte: [-128, 127], short: [-32768, 32767], int: [-(2 ** 31), 2 ** 31 - 1] };

/** The typed array that holds each numeric type. */
const TYPED_ARRAYS = { byte: Int8Array, short: Int16Array, int: Int32Array, float: Float32Array, double: Float64Array };

/**
 * The values of a numeric variable or attribute as the typed array of its
 * type: passed through when it already is one, else converted after checking
 * that integers fit (a silent wrap would corrupt the file).
 * @param {Exclude<NcType, "char">} type
 * @param {ArrayLike<number>} data
 * @param {number} count how many values the slot holds
 * @param {string} name for messages
 * @returns {Int8Array | Int16Array | Int32Array | Float32Array | Float64Array}
 */
export function toTypedArray(type, data, count, name) {
  if (data.length !== count) throw new RangeError(`${name}: expected ${count} values, got ${data.length}`);
  const Typed = TYPED_ARRAYS[type];
  if (data instanceof Typed) return data;
  const range = type === "byte" || type === "short" || type === "int" ? INTEGER_RANGES[type] : null;
  if (range) {
    for (let index = 0; index < count; index++) {
      const value = data[index];
      if (!Number.isInteger(value) || value < range[0] || value > range[1]) {
        throw new RangeError(`${name}: value ${value} at index ${index} is not a ${type}`);
      }
    }
  }
  return Typed.from(data);
}
