/**
 * The one way this library decides when a shader program is rebuilt. A shader key is a flat record of everything
 * that changes a program's text (its defines and chunks); a {@link ProgramCache} keeps the program built for one
 * key and compares the next key with it field by field, as vtk.js compares its shader-rebuild key. Every program
 * cache of the volume, the particles and the fusion step goes through it.
 */
import type { Context, ShaderProgram } from "../cesium/types";

/** True when `a` and `b` have the same fields with the same values (strict equality; no allocation). */
export function sameShaderKey<K extends object>(a: K, b: K): boolean {
  const x = a as Record<string, unknown>;
  const y = b as Record<string, unknown>;
  for (const name in x) if (x[name] !== y[name]) return false;
  for (const name in y) if (!(name in x)) return false;
  return true;
}

/** One program and the key it was built for: rebuilt only when the key changes. */
export class ProgramCache<K extends object> {
  private program: ShaderProgram | undefined;
  private builtKey: K | undefined;

  /** `build` makes the program for a key (normally through Cesium's `ShaderProgram.fromCache`). */
  constructor(private readonly build: (context: Context, key: K) => ShaderProgram) {}

  /**
   * The program for `key`: built on first use, and rebuilt (the previous one released) only when a field of the
   * key differs from the key it was built for. Callers may mutate and pass the same key object every frame.
   * Performance: compiles and links on a new key (tens of ms); otherwise compares fields and allocates nothing.
   */
  get(context: Context, key: K): ShaderProgram {
    if (this.program === undefined || this.builtKey === undefined || !sameShaderKey(key, this.builtKey)) {
      this.program?.destroy();
      this.program = this.build(context, key);
      this.builtKey = { ...key };
    }
    return this.program;
  }

  /** True while a program is held (for resource counts). */
  get built(): boolean {
    return this.program !== undefined;
  }

  /** Releases the program; the next {@link get} builds again. */
  destroy(): undefined {
    this.program = this.program?.destroy();
    this.builtKey = undefined;
    return undefined;
  }
}
