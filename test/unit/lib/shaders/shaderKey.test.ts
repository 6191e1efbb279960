// The one shader-key helper every program cache uses: a program is rebuilt exactly when a field of its key
// changes, the previous one is released first, and a key mutated in place between frames is compared by value.
import type { Context, ShaderProgram } from "../../../../lib/cesium/types";
import { ProgramCache, sameShaderKey } from "../../../../lib/shaders/shaderKey";

const context = {} as Context;

function countingCache() {
  const log: string[] = [];
  let alive = 0;
  const cache = new ProgramCache((_context: Context, key: { mode: string; flag: boolean }) => {
    const name = `${key.mode}/${key.flag}`;
    log.push(`build ${name}`);
    alive++;
    const program: ShaderProgram = {
      destroy() {
        log.push(`destroy ${name}`);
        alive--;
        return undefined;
      },
    } as ShaderProgram;
    return program;
  });
  return { cache, log, alive: () => alive };
}

test("sameShaderKey compares every field both ways", () => {
  expect(sameShaderKey({ a: 1, b: "x" }, { a: 1, b: "x" })).toBe(true);
  expect(sameShaderKey({ a: 1, b: "x" }, { a: 1, b: "y" })).toBe(false);
  expect(sameShaderKey({ a: 1 } as object, { a: 1, b: true } as object)).toBe(false);
  expect(sameShaderKey({ a: 1, b: true } as object, { a: 1 } as object)).toBe(false);
  expect(sameShaderKey({}, {})).toBe(true);
});

test("a program is built once per key and rebuilt only when the key changes, the old one released first", () => {
  const { cache, log, alive } = countingCache();
  const key = { mode: "rk4", flag: false };
  const first = cache.get(context, key);
  expect(cache.get(context, key)).toBe(first);
  expect(cache.get(context, { mode: "rk4", flag: false })).toBe(first);
  // The caller mutates its key in place, as the primitives do each frame.
  key.flag = true;
  const second = cache.get(context, key);
  expect(second).not.toBe(first);
  expect(cache.get(context, key)).toBe(second);
  expect(log).toEqual(["build rk4/false", "destroy rk4/false", "build rk4/true"]);
  expect(alive()).toBe(1);
  expect(cache.built).toBe(true);
});

test("destroy() releases the program and the next get() builds again", () => {
  const { cache, log, alive } = countingCache();
  const key = { mode: "euler", flag: false };
  cache.get(context, key);
  expect(cache.destroy()).toBeUndefined();
  expect(cache.built).toBe(false);
  expect(alive()).toBe(0);
  cache.destroy();
  cache.get(context, key);
  expect(log).toEqual(["build euler/false", "destroy euler/false", "build euler/false"]);
});
