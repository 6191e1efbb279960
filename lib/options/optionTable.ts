/**
 * The one options pattern of the primitives and the field: a table whose entries carry each option's default and
 * its check (range or enum, in words as error messages say it), one resolve used by constructors, one check used by
 * setters. The tables themselves live beside their owners (volumeTypes.ts, particleOptions.ts, fieldOptions.ts);
 * the exported `*_DEFAULTS` objects are read off them, so no default is typed twice.
 *
 * Every failure is a DeveloperError (a caller's bug) of one form: "<who>: <name> must be <expected>, got <value>."
 */
import { DeveloperError } from "cesium";

/**
 * One option: its default and its check.
 */
export interface OptionSpec<T, C = unknown> {
  /** The value used when the option is left out. */
  readonly default: T;
  /**
   * Returns the value to keep (it may normalise, e.g. merge a partial object into `previous`) or throws a
   * DeveloperError through `fail`. `name` and `who` go into the message; `context` is what a check needs beyond the
   * value (the field's height count, its variables); `previous` is the value in effect (the default in a constructor).
   */
  readonly check: (value: unknown, name: string, who: string, context: C, previous: T) => T;
}

/** A table typed against the resolved options `R`: one entry per option. */
export type OptionTable<R, C = unknown> = { readonly [K in keyof R]: OptionSpec<R[K], C> };

/** How a rejected value is shown: numbers as written (NaN, Infinity), functions as "a function", the rest as JSON. */
export function describeValue(value: unknown): string {
  if (typeof value === "number") return String(value);
  if (typeof value === "function") return "a function";
  if (value === undefined) return "undefined";
  try {
    return JSON.stringify(value) ?? String(value);
  } catch {
    return String(value);
  }
}

/** Throws the DeveloperError "<who>: <name> must be <expected>, got <value>." */
export function fail(who: string, name: string, expected: string, value: unknown): never {
  throw new DeveloperError(`${who}: ${name} must be ${expected}, got ${describeValue(value)}.`);
}

/** Which ends of a range are included: "[]" both, "(]" only the maximum, "()" neither, "[)" only the minimum. */
export type RangeEnds = "[]" | "(]" | "()" | "[)";

/** A finite number in the range; returns it. */
export function checkNumber(
  who: string,
  name: string,
  value: unknown,
  min: number,
  max: number,
  ends: RangeEnds = "[]",
): number {
  const ok =
    typeof value === "number" &&
    Number.isFinite(value) &&
    (ends[0] === "[" ? value >= min : value > min) &&
    (ends[1] === "]" ? value <= max : value < max);
  if (!ok) fail(who, name, `a number in ${ends[0]}${min}, ${max}${ends[1]}`, value);
  return value as number;
}

/** An integer in [min, max]; returns it. */
export function checkInteger(who: string, name: string, value: unknown, min: number, max: number): number {
  if (!(typeof value === "number" && Number.isInteger(value) && value >= min && value <= max)) {
    fail(who, name, `an integer in [${min}, ${max}]`, value);
  }
  return value as number;
}

/** true or false; returns it. */
export function checkBoolean(who: string, name: string, value: unknown): boolean {
  if (typeof value !== "boolean") fail(who, name, "true or false", value);
  return value;
}

/** A number option: finite, in [min, max] (or the ends given). */
export function numberOption(
  defaultValue: number,
  min: number,
  max: number,
  ends: RangeEnds = "[]",
): OptionSpec<number, unknown> {
  return { default: defaultValue, check: (value, name, who) => checkNumber(who, name, value, min, max, ends) };
}

/** An integer option in [min, max]. */
export function integerOption(defaultValue: number, min: number, max: number): OptionSpec<number, unknown> {
  return { default: defaultValue, check: (value, name, who) => checkInteger(who, name, value, min, max) };
}

/** A true/false option. */
export function booleanOption(defaultValue: boolean): OptionSpec<boolean, unknown> {
  return { default: defaultValue, check: (value, name, who) => checkBoolean(who, name, value) };
}

/** One of a fixed list of strings. */
export function enumOption<T extends string>(defaultValue: T, values: readonly T[]): OptionSpec<T, unknown> {
  const expected = `one of ${values.map((v) => `"${v}"`).join(", ")}`;
  return {
    default: defaultValue,
    check: (value, name, who) => {
      if (!values.includes(value as T)) fail(who, name, expected, value);
      return value as T;
    },
  };
}

/** The defaults of a table, as one frozen object. */
export function defaultsOf<R, C>(table: OptionTable<R, C>): Readonly<R> {
  const defaults = {} as R;
  for (const name of Object.keys(table) as (keyof R)[]) defaults[name] = table[name].default;
  return Object.freeze(defaults);
}

/**
 * Checks one option against its entry and returns the value to keep; an option the table does not hold is refused
 * ("a known option") rather than ignored. `prefix` goes before the name in messages ("options." for a parameter
 * called options).
 */
export function checkOptionIn<R, C, K extends keyof R>(
  table: OptionTable<R, C>,
  who: string,
  name: K,
  value: unknown,
  context: C,
  previous: R[K],
  prefix = "",
): R[K] {
  const spec = Object.prototype.hasOwnProperty.call(table, name) ? table[name] : undefined;
  if (spec === undefined) return fail(who, `${prefix}${String(name)}`, "a known option", value);
  return spec.check(value, `${prefix}${String(name)}`, who, context, previous);
}

/**
 * Every option of `given` checked against `base` (the defaults in a constructor, the options in effect in a
 * setter) into a new object; `undefined` keeps the base value and the names in `skip` are left to the caller
 * (objects such as `field`). Nothing is changed when a check throws. `prefix` as in {@link checkOptionIn}.
 */
export function resolveIn<R, C>(
  table: OptionTable<R, C>,
  who: string,
  base: Readonly<R>,
  given: object,
  context: C,
  skip: readonly string[] = [],
  prefix = "",
): R {
  const resolved = { ...base } as R;
  for (const [key, value] of Object.entries(given)) {
    if (value === undefined || skip.includes(key)) continue;
    const name = key as keyof R;
    resolved[name] = checkOptionIn(table, who, name, value, context, base[name], prefix);
  }
  return resolved;
}
