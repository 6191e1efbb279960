// The package as a consumer sees it: `npm pack` of the repository, installed into a fresh app (examples/esm/)
// next to cesium, for the oldest Cesium that peerDependencies admits and the newest on the registry. Each app
// runs the example's `npm run tiles` (the typhoon-tiles bin from the package) and its rollup build, reads that
// tile set on Node through the package's data-tools API (cesium-typhoon/data-tools), type-checks a consumer's
// TypeScript with `tsc --noEmit`, and renders the fused typhoon twice, bundled (ESM) and by script tags (UMD):
// with no page, console, request or WebGL error, both primitives drawing, and the image matching the one golden
// (consumer-fused/expected.png, written from the bundled page with the newest Cesium by --update).
import { readFileSync, rmSync, writeFileSync, existsSync, mkdirSync, readdirSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { PNG } from "pngjs";
import { launchBrowser, openPage } from "../../support/browser.js";
import {
  compareWithGolden,
  decodeDataUrl,
  DEFAULT_TOLERANCE,
  diffImages,
  UPDATE_GOLDEN,
} from "../../support/compare.js";
import { REPO_ROOT, startTestServer } from "../../support/server.js";
import {
  buildConsumerApp,
  createConsumerApp,
  packRepository,
  registryVersion,
  runDataToolsInApp,
  typecheckConsumerApp,
} from "./consumer.js";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const CASE_DIR = path.join(HERE, "consumer-fused");
const SPEC = JSON.parse(readFileSync(path.join(CASE_DIR, "scene.json"), "utf8"));
const PKG = JSON.parse(readFileSync(path.join(REPO_ROOT, "package.json"), "utf8"));

/**
 * The newest cesium (the repository's own, the newest on the registry when this was written; the golden's), then
 * the oldest that peerDependencies admits. TYPHOON_PACKAGE_CESIUM=1.138.0,1.145.0 tests other versions.
 */
const CESIUM_VERSIONS = process.env.TYPHOON_PACKAGE_CESIUM?.split(",") ?? [
  PKG.devDependencies.cesium,
  /** @type {RegExpMatchArray} */ (PKG.peerDependencies.cesium.match(/>=\s*(\d+\.\d+\.\d+)/))[1],
];
const GOLDEN = { cesium: PKG.devDependencies.cesium, page: "esm" };

/** What may be published: the builds and their types, the tile tool (the typhoon-tiles bin) and the docs. */
const PUBLISHED = [
  /^package\.json$/,
  /^README\.md$/,
  /^LICENSE$/,
  /^CHANGELOG\.md$/,
  /^dist\//,
  /^data-tools\//,
  /^docs\//,
];
const REQUIRED = [
  "dist/cesium-typhoon.js",
  "dist/cesium-typhoon.umd.js",
  "dist/types/index.d.ts",
  "README.md",
  "LICENSE",
  "package.json",
  PKG.bin["typhoon-tiles"].replace(/^\.\//, ""),
];

/** A primitive "draws" when hiding it changes at least this many pixels of the 320×240 frame. */
const MIN_PIXELS_DRAWN = 200;

/** @type {Awaited<ReturnType<typeof packRepository>>} */
let pack;
/** @type {Awaited<ReturnType<typeof launchBrowser>>} */
let chromium;
const timings = /** @type {Record<string, number>} */ ({});

beforeAll(async () => {
  if (!existsSync(path.join(REPO_ROOT, "dist/cesium-typhoon.js"))) {
    throw new Error("dist/ is not built: run `npm run build` first (npm pack publishes dist/ as it is)");
  }
  const latest = await registryVersion("cesium");
  if (latest !== PKG.devDependencies.cesium) {
    console.log(`the registry's newest cesium is ${latest}; this test covers ${CESIUM_VERSIONS.join(", ")}`);
  }
  pack = await packRepository();
  timings.pack = pack.ms;
  console.log(
    `npm pack: ${pack.entryCount} files, ${(pack.size / 1024).toFixed(0)} KiB packed, ` +
      `${(pack.unpackedSize / 1024).toFixed(0)} KiB unpacked (${path.basename(pack.tarball)})`,
  );
  chromium = await launchBrowser();
});

afterAll(async () => {
  await chromium?.close();
  console.log(
    `package test timings (s): ${Object.entries(timings)
      .map(([step, ms]) => `${step} ${(ms / 1000).toFixed(1)}`)
      .join(", ")}`,
  );
});

/** Relative links (and images) of a Markdown file, resolved to package paths. */
function markdownLinks(file) {
  const text = readFileSync(path.join(REPO_ROOT, file), "utf8");
  return [...text.matchAll(/\]\(([^)\s]+)\)/g)]
    .map((match) => match[1].split("#")[0])
    .filter((target) => target && !/^[a-z]+:/i.test(target))
    .map((target) => path.posix.normalize(path.posix.join(path.posix.dirname(file), target)));
}

describe("the package as npm publishes it", () => {
  test("holds dist/, its types, README, LICENSE, CHANGELOG, the docs and the typhoon-tiles tool, and nothing else", () => {
    const unexpected = pack.files.filter((file) => !PUBLISHED.some((pattern) => pattern.test(file)));
    expect(unexpected).toEqual([]);
    expect(pack.files.filter((file) => /(^|\/)(test|tests|fixtures|__tests__)\/|\.test\.|\.nc$/.test(file))).toEqual(
      [],
    );
    expect(REQUIRED.filter((file) => !pack.files.includes(file))).toEqual([]);
    // The entry points package.json names are all in it.
    const entries = [
      PKG.main,
      PKG.module,
      PKG.types,
      PKG.unpkg,
      ...Object.values(PKG.exports["."]),
      ...Object.values(PKG.exports["./data-tools"]),
    ];
    expect(entries.map((entry) => entry.replace(/^\.\//, "")).filter((file) => !pack.files.includes(file))).toEqual([]);
  });

  test("every file the README, CHANGELOG and shipped docs link to is in it (pictures of test goldens excepted)", () => {
    const markdown = pack.files.filter((file) => /^(README|CHANGELOG)\.md$|^docs\/.*\.md$/.test(file));
    const missing = new Set();
    const goldenImages = new Set();
    for (const file of markdown) {
      for (const target of markdownLinks(file)) {
        if (pack.files.includes(target) || pack.files.some((f) => f.startsWith(`${target.replace(/\/$/, "")}/`))) {
          continue;
        }
        // The README's and docs' pictures are the render tests' goldens, which are not published; on npm's page
        // they show only where the registry can resolve them against the repository.
        if (/^test\/(render|browser)\/.*\/expected\.png$/.test(target)) goldenImages.add(target);
        else missing.add(`${file} → ${target}`);
      }
    }
    if (goldenImages.size > 0) {
      console.log(`linked pictures not in the package (render-test goldens): ${[...goldenImages].join(", ")}`);
    }
    expect([...missing]).toEqual([]);
  });
});

/**
 * Opens a consumer page and renders the scene.
 * @param {string} url
 */
async function renderPage(url) {
  const { page, problems } = await openPage(chromium.browser, url, { width: SPEC.width, height: SPEC.height });
  try {
    await page.waitForFunction("window.consumerReady === true");
    const started = performance.now();
    const result = await page.evaluate((spec) => window.renderConsumerScene(spec), SPEC);
    const typhoonVersion = await page.evaluate(() => window.typhoonVersion);
    return {
      ms: performance.now() - started,
      fused: decodeDataUrl(result.fused),
      volumeOnly: decodeDataUrl(result.volumeOnly),
      particlesOnly: decodeDataUrl(result.particlesOnly),
      stepCount: result.stepCount,
      phases: result.phases,
      typhoonVersion,
      problems: [...problems, ...result.errors],
    };
  } finally {
    await page.close();
  }
}

/**
 * Compares a render that is not the golden's own with the golden; on a mismatch actual.png and diff.png go to
 * consumer-fused/<label>/ (git ignores them as everywhere under test/).
 * @param {string} label
 * @param {PNG} image
 */
function compareWithSharedGolden(label, image) {
  const outDir = path.join(CASE_DIR, label);
  rmSync(outDir, { recursive: true, force: true });
  const expectedPath = path.join(CASE_DIR, "expected.png");
  if (!existsSync(expectedPath)) {
    return {
      ok: false,
      message: `no golden at ${expectedPath}; run \`npm run test:render -- --update test/browser/package/\``,
    };
  }
  const result = diffImages(image, PNG.sync.read(readFileSync(expectedPath)), DEFAULT_TOLERANCE);
  if (!result.ok) {
    mkdirSync(outDir, { recursive: true });
    writeFileSync(path.join(outDir, "actual.png"), PNG.sync.write(image));
    if (result.diff) writeFileSync(path.join(outDir, "diff.png"), PNG.sync.write(result.diff));
  }
  return { ok: result.ok, message: `${label}: ${result.message}${result.ok ? "" : ` (see ${outDir})`}` };
}

describe.each(CESIUM_VERSIONS)("a consumer app with cesium %s", (cesium) => {
  /** @type {Awaited<ReturnType<typeof createConsumerApp>>} */
  let app;
  /** @type {any} the build's timings, or { error } */
  let build;
  /** @type {Awaited<ReturnType<typeof typecheckConsumerApp>>} */
  let types;
  /** @type {any} what the data-tools API read on Node in the app, or { error } */
  let dataTools;
  /** @type {Record<string, any>} each page's render, or { error } */
  const renders = {};

  beforeAll(async () => {
    app = await createConsumerApp({ cesium, tarball: pack.tarball });
    timings[`${cesium} install`] = app.installMs;
    console.log(`cesium ${cesium}: installed ${JSON.stringify(app.versions)}`);
    // From here on each step's failure is kept for its own test, so that one failing step does not hide the others.
    build = await buildConsumerApp(app.dir).catch((error) => ({ error }));
    if (!("error" in build)) {
      timings[`${cesium} rollup`] = build.bundleMs;
      timings[`${cesium} tiles`] = build.tilesMs;
    }
    dataTools =
      "error" in build
        ? { error: new Error("not run: the example's build (and its npm run tiles) failed") }
        : await runDataToolsInApp(app.dir).catch((error) => ({ error }));
    types = await typecheckConsumerApp(app.dir);
    timings[`${cesium} tsc`] = types.ms;
    const server = await startTestServer({ root: app.dir });
    try {
      for (const [page, url] of [
        ["esm", "/dist/test.html"],
        ["umd", "/umd/"],
      ]) {
        if (page === "esm" && "error" in build) {
          renders.esm = { error: new Error("not rendered: the example's build failed") };
          continue;
        }
        renders[page] = await renderPage(`${server.url}${url}`).catch((error) => ({ error }));
        if ("error" in renders[page]) continue;
        timings[`${cesium} ${page} render`] = renders[page].ms;
        console.log(`cesium ${cesium} ${page}: frames and ms by phase ${JSON.stringify(renders[page].phases)}`);
      }
    } finally {
      await server.close();
    }
  });

  /** A step's result, or its error thrown. */
  const ok = (/** @type {any} */ result) => {
    if (result && "error" in result) throw result.error;
    return result;
  };

  test("installs that cesium and the packed cesium-typhoon, with no override", () => {
    expect(app.versions.cesium).toBe(cesium);
    expect(app.versions.typhoon).toBe(PKG.version);
    expect(JSON.parse(readFileSync(path.join(app.dir, "package.json"), "utf8")).overrides).toBeUndefined();
  });

  test("the example's rollup build bundles it, leaving no bare import for the browser", () => {
    ok(build);
    const chunks = readdirSync(path.join(app.dir, "dist")).filter((file) => file.endsWith(".js"));
    const bare = chunks.flatMap((chunk) =>
      [
        ...readFileSync(path.join(app.dir, "dist", chunk), "utf8").matchAll(
          /^\s*(?:import|export)\b[^;]*?from\s*["']([^"'.][^"']*)["']/gm,
        ),
      ].map((match) => `${chunk}: ${match[1]}`),
    );
    expect(bare).toEqual([]);
  });

  test("on Node, cesium-typhoon/data-tools imports from the installed package and reads the app's tile set", () => {
    const result = ok(dataTools);
    console.log(`cesium ${cesium} data-tools: ${JSON.stringify(result)}`);
    expect(result.resolved).toBe(`file://${app.dir}/node_modules/cesium-typhoon/data-tools/index.js`);
    expect(result.samePath).toBe(true);
    expect(result.times).toBeGreaterThan(0);
    expect(result.values).toBe(result.size[0] * result.size[1] * result.size[2]);
    expect(result.finite).toBeGreaterThan(0);
    expect(result.refused).toBe("DataError");
  });

  test("the types compile in the consumer's tsc --noEmit (strict, libraries' declarations checked)", () => {
    if (!types.ok) throw new Error(`tsc --noEmit failed in ${app.dir}:\n${types.output}`);
  });

  describe.each([
    ["esm", "bundled by rollup"],
    ["umd", "by script tags"],
  ])("%s (%s)", (page) => {
    test("renders with no page, console, request or WebGL error", () => {
      const render = ok(renders[page]);
      expect(render.problems).toEqual([]);
      expect(render.typhoonVersion).toBe(PKG.version);
    });

    test("both primitives draw", () => {
      const { fused, volumeOnly, particlesOnly, stepCount } = ok(renders[page]);
      const all = { threshold: DEFAULT_TOLERANCE.threshold, maxDiffRatio: 1 };
      const particlePixels = diffImages(fused, volumeOnly, all).diffPixels;
      const volumePixels = diffImages(fused, particlesOnly, all).diffPixels;
      console.log(
        `cesium ${cesium} ${page}: particles ${particlePixels} px, volume ${volumePixels} px, ${stepCount} steps`,
      );
      expect(stepCount).toBeGreaterThan(0);
      expect(particlePixels).toBeGreaterThanOrEqual(MIN_PIXELS_DRAWN);
      expect(volumePixels).toBeGreaterThanOrEqual(MIN_PIXELS_DRAWN);
    });

    test("the fused scene matches the golden", () => {
      const image = ok(renders[page]).fused;
      const result =
        cesium === GOLDEN.cesium && page === GOLDEN.page
          ? compareWithGolden(CASE_DIR, image, DEFAULT_TOLERANCE)
          : compareWithSharedGolden(`cesium-${cesium}-${page}`, image);
      console.log(result.message);
      if (!result.ok) throw new Error(result.message);
    });
  });
});

/** The newest release below the supported range: its script build lacks what the field's textures need. */
const TOO_OLD = "1.137.0";

describe(`a consumer app with cesium ${TOO_OLD}, older than the supported range`, () => {
  test("npm refuses the install, naming the peer range", async () => {
    const failure = await createConsumerApp({ cesium: TOO_OLD, tarball: pack.tarball }).then(
      () => undefined,
      (error) => String(error?.message ?? error),
    );
    expect(failure).toMatch(/ERESOLVE/);
    expect(failure).toContain(PKG.peerDependencies.cesium);
  });

  test("forced past it (--legacy-peer-deps), the script-tag page says which CesiumJS it needs and found", async () => {
    const app = await createConsumerApp({ cesium: TOO_OLD, tarball: pack.tarball, npmFlags: ["--legacy-peer-deps"] });
    // The script-tag page needs the tiles, not the bundle.
    await buildConsumerApp(app.dir, { bundle: false });
    const server = await startTestServer({ root: app.dir });
    try {
      const render = await renderPage(`${server.url}/umd/`).catch((error) => ({ error }));
      const text = "error" in render ? String(render.error?.message ?? render.error) : render.problems.join("\n");
      expect(text).toMatch(/needs CesiumJS 1\.138 or newer; this page has CesiumJS 1\.137\.0/);
    } finally {
      await server.close();
    }
  });
});

if (UPDATE_GOLDEN) console.log("package test: writing consumer-fused/expected.png from the bundled page");
