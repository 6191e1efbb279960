// examples/embed.html: the smallest page that adds both primitives to a Cesium page of its own (the UMD build and a
// few inline lines), offline, with a clear message when the tiles fail.
/* global CesiumTyphoon, viewer -- in the code that page.evaluate runs in the page */
import { openPage } from "../../support/browser.js";
import { openHarness } from "../../support/harness.js";
import { ensureSample } from "../../support/tiles.js";

/** @type {Awaited<ReturnType<typeof openHarness>>} */
let harness;
beforeAll(async () => {
  await ensureSample();
  harness = await openHarness();
});
afterAll(async () => {
  await harness?.close();
});

const VIEWPORT = { width: 320, height: 240 };

test("examples/embed.html draws the volume and the particles in the page's own viewer, with no page, console or network error", async () => {
  const { page, problems } = await openPage(harness.browser, `${harness.server.url}/examples/embed.html`, VIEWPORT);
  // `viewer` is the portal's own global (a top-level const of its classic script), not a test hook.
  await page.waitForFunction(() => viewer.scene.globe.tilesLoaded === true && viewer.scene.primitives.length === 2, {
    polling: 500,
  });
  const result = await page.evaluate(async () => {
    viewer.clock.shouldAnimate = false;
    const all = [0, 1].map((index) => viewer.scene.primitives.get(index));
    const volume = all.find((primitive) => primitive instanceof CesiumTyphoon.TyphoonVolumePrimitive);
    const particles = all.find((primitive) => primitive instanceof CesiumTyphoon.WindParticlePrimitive);
    const grab = (showVolume, showParticles) => {
      volume.show = showVolume;
      particles.show = showParticles;
      viewer.render();
      return viewer.scene.canvas.toDataURL("image/png");
    };
    const bare = grab(false, false);
    // Tiles stream in over a few frames; wait until each layer has drawn something (however long that takes here).
    let volumeOnly = bare;
    let particlesOnly = bare;
    while (volumeOnly === bare || particlesOnly === bare) {
      await new Promise((resolve) => setTimeout(resolve, 50));
      volumeOnly = grab(true, false);
      particlesOnly = grab(false, true);
    }
    return { bare, volumeOnly, particlesOnly };
  });
  expect(result.volumeOnly).not.toBe(result.bare);
  expect(result.particlesOnly).not.toBe(result.bare);
  expect(await page.$eval("#message", (element) => element.hidden)).toBe(true);
  expect(problems).toEqual([]);
  await page.close();
});

test("examples/embed.html stays the smallest page: at most 30 non-blank lines of inline script", async () => {
  const html = await (await fetch(`${harness.server.url}/examples/embed.html`)).text();
  const inline = [...html.matchAll(/<script(?![^>]*\bsrc=)[^>]*>([\s\S]*?)<\/script>/g)].map((match) => match[1]);
  expect(inline.length).toBeGreaterThan(0);
  const lines = inline.flatMap((script) => script.split("\n")).filter((line) => line.trim() !== "");
  expect(lines.length).toBeLessThanOrEqual(30);
  // The UMD build on the global Cesium, as a portal loads it: no bundler, no ion token.
  expect(html).toContain('<script src="/dist/cesium-typhoon.umd.js"></script>');
  expect(html).not.toContain("defaultAccessToken");
});

test("examples/embed.html names the tiles in #message when they fail to load", async () => {
  const missing = "/nonexistent/manifest.json";
  const { page, problems } = await openPage(
    harness.browser,
    `${harness.server.url}/examples/embed.html?tiles=${missing}`,
    VIEWPORT,
  );
  await page.waitForFunction(() => !document.getElementById("message").hidden);
  const message = await page.$eval("#message", (element) => element.textContent);
  expect(message).toContain(`The wind tiles ${missing} failed to load`);
  expect(message).toContain("HTTP 404");
  // The 404 itself (the response and Chromium's console line for it) is the only problem: no page error follows.
  expect(problems.length).toBeGreaterThan(0);
  expect(
    problems.filter((problem) => !problem.includes(missing) && !/Failed to load resource.*404/.test(problem)),
  ).toEqual([]);
  await page.close();
});

test("examples/embed.html and index.html say that WebGL2 is missing where the browser has none", async () => {
  for (const path of ["/examples/embed.html", "/examples/"]) {
    const page = await harness.browser.newPage();
    page.setDefaultTimeout(0);
    // A browser without WebGL2: every request for a webgl2 context fails, as on a WebGL1-only GPU.
    await page.evaluateOnNewDocument(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
        return type === "webgl2" ? null : getContext.call(this, type, ...rest);
      };
    });
    await page.setViewport({ ...VIEWPORT, deviceScaleFactor: 1 });
    await page.goto(`${harness.server.url}${path}`, { waitUntil: "load" });
    await page.waitForFunction(() => !document.getElementById("message").hidden);
    expect(await page.$eval("#message", (element) => element.textContent)).toBe(
      await page.evaluate(() => CesiumTyphoon.WEBGL2_REQUIRED_MESSAGE),
    );
    await page.close();
  }
});
