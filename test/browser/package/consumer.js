// @ts-check
// Node side of the package test: packs the repository as npm would publish it, and builds a consumer app from
// examples/esm/ around the tarball and one Cesium version, the way a user's app gets them from the registry.
// The apps live under os.tmpdir(), outside the repository, so that nothing resolves into the repository's own
// node_modules (a bundler or tsc walking up from .tmp/ would find its cesium, fast-png and @types there).
import { execFile } from "node:child_process";
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { promisify } from "node:util";
import { REPO_ROOT } from "../../support/server.js";

const run = promisify(execFile);
const HERE = path.dirname(fileURLToPath(import.meta.url));
const EXAMPLE = path.join(REPO_ROOT, "examples/esm");
/** The test pages' style sheet, copied beside each page of the app. */
const PAGE_CSS = path.join(REPO_ROOT, "test/support/page/page.css");

/** Where the tarball and the consumer apps are written (kept between runs; npm's cache makes reinstalls quick). */
export const CONSUMER_WORK = path.join(os.tmpdir(), "cesium-typhoon-consumer");

/**
 * Runs a command, failing with its output.
 * @param {string} file
 * @param {string[]} args
 * @param {string} cwd
 */
async function exec(file, args, cwd) {
  const started = performance.now();
  try {
    const { stdout, stderr } = await run(file, args, { cwd, maxBuffer: 64 * 1024 * 1024, env: { ...process.env } });
    return { stdout, stderr, ms: performance.now() - started };
  } catch (error) {
    const e = /** @type {any} */ (error);
    throw new Error(`${file} ${args.join(" ")} (in ${cwd}) failed:\n${e.stdout ?? ""}\n${e.stderr ?? ""}`);
  }
}

const npm = (/** @type {string[]} */ args, /** @type {string} */ cwd) =>
  exec(process.platform === "win32" ? "npm.cmd" : "npm", args, cwd);

/**
 * The newest version of a package on the registry (npm's cache first).
 * @param {string} name
 */
export async function registryVersion(name) {
  const { stdout } = await npm(["view", name, "version", "--prefer-offline"], os.tmpdir());
  return stdout.trim();
}

/**
 * `npm pack` of the repository (dist/ must be built). Returns the tarball and npm's report of what is in it,
 * the same file list that `npm pack --dry-run --json` prints.
 */
export async function packRepository() {
  mkdirSync(CONSUMER_WORK, { recursive: true });
  const { stdout, ms } = await npm(["pack", "--json", "--pack-destination", CONSUMER_WORK], REPO_ROOT);
  const [report] = JSON.parse(stdout);
  return {
    tarball: path.join(CONSUMER_WORK, report.filename),
    files: /** @type {string[]} */ (report.files.map((/** @type {{ path: string }} */ f) => f.path)),
    size: /** @type {number} */ (report.size),
    unpackedSize: /** @type {number} */ (report.unpackedSize),
    entryCount: /** @type {number} */ (report.entryCount),
    ms,
  };
}

/**
 * The example app with the tarball and one Cesium version as its dependencies (no overrides: npm resolves
 * @cesium/engine as it would for a user), the test's pages beside it, installed from npm's cache where it can.
 * @param {{ cesium: string, tarball: string, npmFlags?: string[] }} options `npmFlags`: more flags for `npm install`
 */
export async function createConsumerApp({ cesium, tarball, npmFlags = [] }) {
  const dir = path.join(CONSUMER_WORK, `app-cesium-${cesium}`);
  // A fresh tree each run: what a first install gets, with no lock file or package left from an older tarball.
  rmSync(dir, { recursive: true, force: true, maxRetries: 5 });
  mkdirSync(dir, { recursive: true });
  for (const entry of ["rollup.config.js", "index.html", "src"]) {
    cpSync(path.join(EXAMPLE, entry), path.join(dir, entry), { recursive: true });
  }
  const pkg = JSON.parse(readFileSync(path.join(EXAMPLE, "package.json"), "utf8"));
  pkg.dependencies = { ...pkg.dependencies, cesium, "cesium-typhoon": `file:${tarball}` };
  delete pkg.overrides;
  writeFileSync(path.join(dir, "package.json"), `${JSON.stringify(pkg, null, 2)}\n`);
  // The test's pages: the bundled one is built by the example's rollup config next to src/main.js; the script-tag
  // one builds its viewer with the examples' own offline Viewer (examples/shared/, made for script-tag pages).
  cpSync(path.join(HERE, "consumer-entry.js"), path.join(dir, "src/consumer.js"));
  cpSync(path.join(HERE, "still-runner.js"), path.join(dir, "src/still-runner.js"));
  mkdirSync(path.join(dir, "umd"));
  cpSync(path.join(HERE, "umd-page.html"), path.join(dir, "umd/index.html"));
  cpSync(PAGE_CSS, path.join(dir, "umd/page.css"));
  cpSync(path.join(HERE, "umd-entry.js"), path.join(dir, "umd/umd-entry.js"));
  cpSync(path.join(HERE, "still-runner.js"), path.join(dir, "umd/still-runner.js"));
  cpSync(path.join(REPO_ROOT, "examples/shared/offline-viewer.js"), path.join(dir, "umd/offline-viewer.js"));

  const install = await npm(["install", "--no-audit", "--no-fund", "--prefer-offline", ...npmFlags], dir);
  const versionOf = (/** @type {string} */ name) =>
    JSON.parse(readFileSync(path.join(dir, "node_modules", name, "package.json"), "utf8")).version;
  return {
    dir,
    installMs: install.ms,
    versions: {
      cesium: versionOf("cesium"),
      engine: versionOf("@cesium/engine"),
      widgets: versionOf("@cesium/widgets"),
      typhoon: versionOf("cesium-typhoon"),
    },
  };
}

/**
 * The example's rollup build, with the test's page as a second entry, and its `npm run tiles` (the typhoon-tiles
 * bin from the installed package, writing dist/tiles); then the test page beside index.html. `bundle: false` makes
 * the tiles alone, for a test of the script-tag page only (the bundle takes most of the time).
 * @param {string} dir
 * @param {{ bundle?: boolean }} [options]
 */
export async function buildConsumerApp(dir, { bundle = true } = {}) {
  const rollup = path.join(dir, "node_modules/rollup/dist/bin/rollup");
  const built = bundle
    ? await exec(process.execPath, [rollup, "-c", "-i", "src/main.js", "-i", "src/consumer.js"], dir)
    : undefined;
  // The tiles go to dist/tiles, a folder the bundle would have made.
  mkdirSync(path.join(dir, "dist"), { recursive: true });
  const tiles = await npm(["run", "tiles"], dir);
  if (built) {
    cpSync(path.join(HERE, "esm-page.html"), path.join(dir, "dist/test.html"));
    cpSync(PAGE_CSS, path.join(dir, "dist/page.css"));
  }
  return { tilesMs: tiles.ms, bundleMs: built?.ms, bundleLog: built?.stderr };
}

/** A consumer's TypeScript file: the public API used with its types, under strict settings. */
const TYPES_CHECK = `import { JulianDate, Viewer } from "cesium";
import {
  TyphoonField,
  TyphoonVolumePrimitive,
  WindParticlePrimitive,
  VERSION,
  VOLUME_DEFAULTS,
  PARTICLE_DEFAULTS,
  type TyphoonVolumeOptions,
  type WindParticleOptions,
  type VolumePickResult,
  type TyphoonFieldError,
  type ParticleSnapshot,
} from "cesium-typhoon";

export async function addTyphoon(viewer: Viewer, url: string): Promise<string> {
  const field: TyphoonField = await TyphoonField.fromUrl(url, { tileTimeoutMs: 10_000 });
  field.errorEvent.addEventListener((error: TyphoonFieldError) => console.warn(error.message));
  const volumeOptions: TyphoonVolumeOptions = { field, variable: "speed", valueRange: [0, 50] };
  const particleOptions: WindParticleOptions = { field, particleCount: 4096, integrator: "rk4", seed: 1 };
  const volume = viewer.scene.primitives.add(new TyphoonVolumePrimitive(volumeOptions)) as TyphoonVolumePrimitive;
  const particles = viewer.scene.primitives.add(new WindParticlePrimitive(particleOptions)) as WindParticlePrimitive;
  volume.fusion = true;
  volume.fusionLambda = 0.5;
  particles.setOptions({ widthPx: 2, trailLength: 16 });
  const hit: VolumePickResult | undefined = volume.pick({ x: 10, y: 10 } as never);
  const snapshot: ParticleSnapshot | undefined = particles.readParticles();
  const speed: number | undefined = field.sample("speed", 114, 20, 1500, JulianDate.now());
  return [VERSION, VOLUME_DEFAULTS.stepVoxels, PARTICLE_DEFAULTS.particleCount, hit?.value, snapshot?.count, speed].join();
}
`;

/** A consumer's TypeScript on the Node side: the data-tools API (cesium-typhoon/data-tools) with its types. */
const DATA_TOOLS_TYPES_CHECK = `import {
  DataError,
  pyramidLevels,
  readManifest,
  readTile,
  writeTileSet,
  type Manifest,
  type TileValues,
  type WriteTileSetOptions,
  type WriteTileSetResult,
} from "cesium-typhoon/data-tools";

export async function firstTile(dir: string, variable: string): Promise<string> {
  try {
    const manifest: Manifest = await readManifest(dir);
    const tile: TileValues = await readTile(dir, variable, 0, { level: 0, x: 0, y: 0 });
    const levels: number = pyramidLevels(manifest.grid).length;
    const write: (options: WriteTileSetOptions) => Promise<WriteTileSetResult> = writeTileSet;
    return [manifest.times.length, tile.width * tile.height * tile.depth, tile.values.length, levels, write.name].join();
  } catch (error) {
    if (error instanceof DataError) return \`\${error.file}: \${error.problem}\`;
    throw error;
  }
}
`;

/**
 * In the app, on Node: the data-tools API imported from the installed package (by its export and by the path the
 * docs used to name), run on the tile set the app's \`npm run tiles\` wrote. Returns what it read and where the
 * import resolved to.
 * @param {string} dir
 */
export async function runDataToolsInApp(dir) {
  const script = `import { DataError, readManifest, readTile } from "cesium-typhoon/data-tools";
const byPath = await import("cesium-typhoon/data-tools/index.js");
const manifest = await readManifest("dist/tiles");
const variable = Object.keys(manifest.variables)[0];
const tile = await readTile("dist/tiles", variable, 0, { level: 0, x: 0, y: 0 });
const refused = await readTile("dist/tiles", "no-such-variable", 0, { level: 0, x: 0, y: 0 }).then(
  () => "accepted",
  (error) => (error instanceof DataError ? "DataError" : String(error)),
);
console.log(JSON.stringify({
  resolved: import.meta.resolve("cesium-typhoon/data-tools"),
  samePath: byPath.readTile === readTile,
  times: manifest.times.length,
  size: [tile.width, tile.height, tile.depth],
  values: tile.values.length,
  finite: tile.values.filter(Number.isFinite).length,
  refused,
}));
`;
  writeFileSync(path.join(dir, "data-tools-check.mjs"), script);
  const { stdout, ms } = await exec(process.execPath, ["data-tools-check.mjs"], dir);
  return { ...JSON.parse(stdout.trim().split("\n").pop() ?? "{}"), ms };
}

/**
 * \`tsc --noEmit\` in the consumer app (the repository's TypeScript, the app's node_modules): the example's
 * JavaScript (// @ts-check) and strict TypeScript files for the browser API and the data-tools API, with the
 * libraries' declarations checked too.
 * @param {string} dir
 */
export async function typecheckConsumerApp(dir) {
  writeFileSync(path.join(dir, "typhoon-types.ts"), TYPES_CHECK);
  writeFileSync(path.join(dir, "data-tools-types.ts"), DATA_TOOLS_TYPES_CHECK);
  const tsconfig = {
    compilerOptions: {
      target: "ES2022",
      module: "ESNext",
      moduleResolution: "Bundler",
      lib: ["ES2022", "DOM", "DOM.Iterable"],
      types: [],
      strict: true,
      noEmit: true,
      allowJs: true,
      checkJs: true,
      skipLibCheck: false,
    },
    include: ["typhoon-types.ts", "data-tools-types.ts", "src/main.js", "src/scene.js"],
  };
  writeFileSync(path.join(dir, "tsconfig.json"), JSON.stringify(tsconfig, null, 2));
  const tsc = path.join(REPO_ROOT, "node_modules/typescript/bin/tsc");
  const started = performance.now();
  try {
    await run(process.execPath, [tsc, "-p", "tsconfig.json"], { cwd: dir, maxBuffer: 64 * 1024 * 1024 });
    return { ok: true, output: "", ms: performance.now() - started };
  } catch (error) {
    const e = /** @type {any} */ (error);
    return { ok: false, output: `${e.stdout ?? ""}${e.stderr ?? ""}`, ms: performance.now() - started };
  }
}
