import { TileDataError, describeValue } from "./errors";

/**
 * Typed reads of untrusted JSON, each failure naming the manifest URL, the key
 * path, what was expected and what came. Used only by `parseManifest`.
 */
export class ManifestReader {
  constructor(readonly url: string) {}

  /** Throws a TileDataError for `path`. */
  fail(path: string, expected: string, value: unknown): never {
    throw new TileDataError(`${this.url}: ${path} must be ${expected}, got ${describeValue(value)}.`, this.url);
  }

  object(value: unknown, path: string): Record<string, unknown> {
    if (typeof value !== "object" || value === null || Array.isArray(value)) this.fail(path, "an object", value);
    return value as Record<string, unknown>;
  }

  /** Refuses missing keys and keys the contract does not define (optional ones are allowed to be absent). */
  keys(
    value: Record<string, unknown>,
    path: string,
    required: readonly string[],
    optional: readonly string[] = [],
  ): void {
    for (const key of required) {
      if (!(key in value)) throw new TileDataError(`${this.url}: ${path} lacks the key "${key}".`, this.url);
    }
    for (const key of Object.keys(value)) {
      if (!required.includes(key) && !optional.includes(key)) {
        const known = [...required, ...optional].join(", ");
        throw new TileDataError(`${this.url}: ${path} has an unknown key "${key}" (expected only ${known}).`, this.url);
      }
    }
  }

  number(value: unknown, path: string): number {
    if (typeof value !== "number" || !Number.isFinite(value)) this.fail(path, "a finite number", value);
    return value;
  }

  positive(value: unknown, path: string): number {
    const number = this.number(value, path);
    if (number <= 0) this.fail(path, "a number > 0", value);
    return number;
  }

  integer(value: unknown, path: string, minimum: number, maximum: number): number {
    if (typeof value !== "number" || !Number.isInteger(value) || value < minimum || value > maximum) {
      this.fail(path, `an integer in [${minimum}, ${maximum}]`, value);
    }
    return value;
  }

  string(value: unknown, path: string): string {
    if (typeof value !== "string") this.fail(path, "a string", value);
    return value;
  }

  oneOf<T extends string | number>(value: unknown, path: string, allowed: readonly T[]): T {
    if (!allowed.includes(value as T))
      this.fail(path, `one of ${allowed.map((a) => JSON.stringify(a)).join(", ")}`, value);
    return value as T;
  }

  /** An array whose length is checked before its elements are read. */
  array(value: unknown, path: string, minimumLength: number, maximumLength: number): unknown[] {
    if (!Array.isArray(value)) this.fail(path, "an array", value);
    if (value.length < minimumLength || value.length > maximumLength) {
      this.fail(path, `an array of ${minimumLength} to ${maximumLength} entries`, value);
    }
    return value;
  }

  /** Strictly ascending finite numbers. */
  ascending(value: unknown, path: string, minimumLength: number, maximumLength: number): number[] {
    const numbers = this.array(value, path, minimumLength, maximumLength).map((v, i) =>
      this.number(v, `${path}[${i}]`),
    );
    for (let i = 1; i < numbers.length; i++) {
      if (!(numbers[i] > numbers[i - 1])) this.fail(`${path}[${i}]`, `greater than ${path}[${i - 1}]`, numbers[i]);
    }
    return numbers;
  }

  strings(value: unknown, path: string, maximumLength: number): string[] {
    return this.array(value, path, 0, maximumLength).map((v, i) => this.string(v, `${path}[${i}]`));
  }
}

/** True when `a` and `b` agree to about 1e-9 relative (the writer computes the same formula in doubles). */
export function nearlyEqual(a: number, b: number): boolean {
  return Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));
}
