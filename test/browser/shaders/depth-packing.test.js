// @ts-check
// Holds the GLSL depth packing (glsl/common/depthPacking.chunk.glsl) to its TypeScript twin
// (lib/fusion/depthPacking.ts) on the GPU: one tiny draw packs a set of depths into an RGBA8 target and writes
// unpackDepth24(packDepth24(depth)) into a float target beside it; the read-back bytes must be exactly the twin's
// and decode, with the twin, to within one 24-bit step of each depth. The twin's own round trip over every
// 24-bit value is test/unit/lib/fusion/depthPacking.test.ts.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import ts from "typescript";
import { launchBrowser, openPage } from "../../support/browser.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const CHUNK = readFileSync(path.join(ROOT, "glsl/common/depthPacking.chunk.glsl"), "utf8");
const SIDE = 16;

/** The twin, transpiled on the fly: the render tests run plain JavaScript. */
async function importTwin() {
  const source = readFileSync(path.join(ROOT, "lib/fusion/depthPacking.ts"), "utf8");
  const { outputText } = ts.transpileModule(source, {
    compilerOptions: { module: ts.ModuleKind.ESNext, target: ts.ScriptTarget.ES2022 },
  });
  const dir = mkdtempSync(path.join(os.tmpdir(), "typhoon-depth-packing-"));
  const file = path.join(dir, "depthPacking.mjs");
  writeFileSync(file, outputText);
  try {
    return await import(pathToFileURL(file).href);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** SIDE² float32 depths: the ends, one step from each end, the 24-bit grid's neighbours and a seeded spread. */
function testDepths() {
  const step = 1 / 16777215;
  const depths = [0, 1, step, 1 - step, 0.5, 0.25, 0.75, 1 / 3, 2 / 3, 0.999999, 1e-7, 1e-3];
  let seed = 12345;
  while (depths.length < SIDE * SIDE) {
    seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
    const u = seed / 2 ** 32;
    // Half uniform, half crowded near 1 where perspective depth lives.
    depths.push(depths.length % 2 === 0 ? u : 1 - u ** 4 * 1e-2);
  }
  return Float32Array.from(depths);
}

/**
 * Runs in the page: packs each depth of a SIDE × SIDE R32F texture (attachment 0, RGBA8) and decodes the packed
 * texel again (attachment 1, RGBA32F), in one draw of a full-screen triangle.
 * @param {{ chunk: string, side: number, depths: number[] }} input
 */
function packOnGpu({ chunk, side, depths }) {
  const gl = /** @type {WebGL2RenderingContext} */ (document.createElement("canvas").getContext("webgl2"));
  if (!gl) throw new Error("no WebGL2");
  if (!gl.getExtension("EXT_color_buffer_float")) throw new Error("no EXT_color_buffer_float");
  const compile = (/** @type {number} */ type, /** @type {string} */ text) => {
    const shader = /** @type {WebGLShader} */ (gl.createShader(type));
    gl.shaderSource(shader, text);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(String(gl.getShaderInfoLog(shader)));
    return shader;
  };
  const program = /** @type {WebGLProgram} */ (gl.createProgram());
  gl.attachShader(
    program,
    compile(
      gl.VERTEX_SHADER,
      "#version 300 es\nvoid main() { gl_Position = vec4(vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0, 0.0, 1.0); }",
    ),
  );
  gl.attachShader(
    program,
    compile(
      gl.FRAGMENT_SHADER,
      `#version 300 es
precision highp float;
uniform highp sampler2D u_depths;
layout(location = 0) out vec4 out_packed;
layout(location = 1) out vec4 out_unpacked;
${chunk}
void main() {
  vec4 packed24 = packDepth24(texelFetch(u_depths, ivec2(gl_FragCoord.xy), 0).r);
  out_packed = packed24;
  out_unpacked = vec4(unpackDepth24(packed24));
}`,
    ),
  );
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(String(gl.getProgramInfoLog(program)));
  /** @type {(internalFormat: number, format: number, type: number, data: ArrayBufferView | null) => WebGLTexture} */
  const texture = (internalFormat, format, type, data) => {
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texImage2D(gl.TEXTURE_2D, 0, internalFormat, side, side, 0, format, type, data);
    return t;
  };
  const input = texture(gl.R32F, gl.RED, gl.FLOAT, new Float32Array(depths));
  const packedTarget = texture(gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, null);
  const unpackedTarget = texture(gl.RGBA32F, gl.RGBA, gl.FLOAT, null);
  const framebuffer = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, packedTarget, 0);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.TEXTURE_2D, unpackedTarget, 0);
  gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1]);
  gl.viewport(0, 0, side, side);
  gl.useProgram(program);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, input);
  gl.uniform1i(gl.getUniformLocation(program, "u_depths"), 0);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  const bytes = new Uint8Array(side * side * 4);
  gl.readBuffer(gl.COLOR_ATTACHMENT0);
  gl.readPixels(0, 0, side, side, gl.RGBA, gl.UNSIGNED_BYTE, bytes);
  const decoded = new Float32Array(side * side * 4);
  gl.readBuffer(gl.COLOR_ATTACHMENT1);
  gl.readPixels(0, 0, side, side, gl.RGBA, gl.FLOAT, decoded);
  const error = gl.getError();
  if (error !== gl.NO_ERROR) throw new Error(`WebGL error ${error}`);
  return { bytes: Array.from(bytes), decoded: Array.from(decoded) };
}

/** @type {Awaited<ReturnType<typeof launchBrowser>> | undefined} */
let session;
beforeAll(async () => {
  session = await launchBrowser();
});
afterAll(async () => {
  await session?.close();
});

test("the GLSL packs every test depth to the twin's bytes, and both decodes agree within one step", async () => {
  const twin = await importTwin();
  const depths = testDepths();
  const { page, problems } = await openPage(
    /** @type {NonNullable<typeof session>} */ (session).browser,
    "about:blank",
    { width: 64, height: 64 },
  );
  let result;
  try {
    result = await page.evaluate(packOnGpu, { chunk: CHUNK, side: SIDE, depths: Array.from(depths) });
  } finally {
    await page.close();
  }
  expect(problems).toEqual([]);
  const step = 1 / twin.DEPTH_PACKING_MAX;
  const expected = new Uint8Array(4);
  const mismatches = [];
  for (let i = 0; i < depths.length; i++) {
    const depth = depths[i];
    const gpu = result.bytes.slice(4 * i, 4 * i + 4);
    twin.packDepth24(depth, expected);
    const decoded = twin.unpackDepth24(gpu);
    const gpuDecoded = result.decoded[4 * i];
    const ok =
      gpu.every((/** @type {number} */ byte, /** @type {number} */ k) => byte === expected[k]) &&
      Math.abs(decoded - depth) < step &&
      // The GPU may divide through a reciprocal: its decode may differ from the twin's in the last bit.
      Math.abs(gpuDecoded - decoded) <= 2 ** -24;
    if (!ok) mismatches.push({ depth, gpu, twin: [...expected], decoded, gpuDecoded });
  }
  expect(mismatches).toEqual([]);
  // The ends are exact both ways.
  expect(result.bytes.slice(0, 8)).toEqual([0, 0, 0, 255, 255, 255, 255, 255]);
  expect([result.decoded[0], result.decoded[4]]).toEqual([0, 1]);
});
