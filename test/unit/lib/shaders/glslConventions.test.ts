// glsl/README.md's conventions, checked: file names, a header on every file, one include mechanism (Cesium's
// ShaderSource `sources` list, so no file has an include directive and no code splices text into a shader),
// and no constant that TypeScript owns typed again as a GLSL literal.
import { readdirSync, readFileSync } from "node:fs";
import path from "node:path";

// npm and jest run from the repository root.
const GLSL = path.resolve("glsl");
const LIB = path.resolve("lib");

function filesUnder(dir: string, ending: string): string[] {
  return readdirSync(dir, { recursive: true, encoding: "utf8" })
    .filter((name) => name.endsWith(ending))
    .map((name) => path.join(dir, name));
}

const shaders = filesUnder(GLSL, ".glsl").map((file) => ({
  name: path.relative(GLSL, file),
  text: readFileSync(file, "utf8"),
}));

test("there are shaders to check", () => {
  expect(shaders.length).toBeGreaterThan(10);
});

test.each(shaders.map((s) => [s.name, s.text]))("%s is a <pass>.<stage>.glsl or a <name>.chunk.glsl", (name) => {
  expect(path.basename(name)).toMatch(/^[a-z][A-Za-z0-9]*\.(vert|frag|chunk)\.glsl$/);
});

test.each(shaders.map((s) => [s.name, s.text]))("%s starts with a header comment", (_name, text) => {
  expect(text.startsWith("// ")).toBe(true);
});

test.each(shaders.map((s) => [s.name, s.text]))("%s has no include directive", (_name, text) => {
  expect(text).not.toMatch(/#include/);
});

// Each is owned by TypeScript and reaches the shaders as a define (or, for depth packing, lives in one chunk).
const OWNED_LITERALS: [RegExp, string][] = [
  [/6371000/, "EARTH_RADIUS_M (lib/particles/integrators.ts)"],
  [/0\.01745/, "MINIMUM_COS_LATITUDE (lib/particles/integrators.ts)"],
  [/637813[0-9]|635675[0-9]/, "ELLIPSOID_A, ELLIPSOID_B (lib/shaders/ellipsoid.ts)"],
  [/16777215|65536\.0/, "24-bit depth packing (glsl/common/depthPacking.chunk.glsl)"],
];

test.each(shaders.map((s) => [s.name, s.text]))("%s types no constant that TypeScript owns", (name, text) => {
  for (const [literal, owner] of OWNED_LITERALS) {
    if (name === path.join("common", "depthPacking.chunk.glsl") && owner.startsWith("24-bit")) continue;
    expect({ name, owner, found: literal.test(text) }).toEqual({ name, owner, found: false });
  }
});

test("no TypeScript splices text into a shader: chunks go through ShaderSource's sources list", () => {
  const splicing = filesUnder(LIB, ".ts").filter((file) =>
    /\.replace\(\s*["'`]#include/.test(readFileSync(file, "utf8")),
  );
  expect(splicing).toEqual([]);
});
