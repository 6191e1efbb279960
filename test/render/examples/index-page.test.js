// The demo page that `npm start` serves renders a globe with nothing from the network.
import { ensureSample } from "../../../examples/sample.js";
import { startServer } from "../../../examples/server.js";
import { launchBrowser, openPage } from "../harness/browser.js";
import { decodeDataUrl } from "../harness/compare.js";

/** @type {Awaited<ReturnType<typeof startServer>>} */
let server;
/** @type {Awaited<ReturnType<typeof launchBrowser>>} */
let chromium;
beforeAll(async () => {
  await ensureSample();
  server = await startServer();
  chromium = await launchBrowser();
});
afterAll(async () => {
  await chromium?.close();
  await server?.close();
});

test("examples/index.html shows the fused demo offline: globe, volume and particles, with no page, console or network error", async () => {
  const { page, problems } = await openPage(chromium.browser, `${server.url}/examples/`, { width: 320, height: 240 });
  await page.waitForFunction(() => window.viewer?.scene.globe.tilesLoaded === true, { timeout: 120_000, polling: 500 });
  await page.waitForFunction(() => window.volume !== undefined && window.particles !== undefined, { timeout: 60_000 });
  expect(await page.evaluate(() => window.field.times[0])).toBe("2017-08-22T00:00:00Z");
  const result = await page.evaluate(async () => {
    const { viewer, volume, particles } = window;
    viewer.clock.shouldAnimate = false;
    const grab = (showVolume, showParticles) => {
      volume.show = showVolume;
      particles.show = showParticles;
      viewer.render();
      return viewer.scene.canvas.toDataURL("image/png");
    };
    const bare = grab(false, false);
    // Tiles stream in over a few frames; wait until each layer has drawn something.
    let volumeOnly = bare;
    let particlesOnly = bare;
    for (let frame = 0; frame < 120 && (volumeOnly === bare || particlesOnly === bare); frame++) {
      await new Promise((resolve) => setTimeout(resolve, 50));
      volumeOnly = grab(true, false);
      particlesOnly = grab(false, true);
    }
    return { bare, volumeOnly, particlesOnly, legend: document.getElementById("volume-legend").toDataURL() };
  });
  const image = decodeDataUrl(result.bare);
  // A drawn globe has land and sea: many distinct colours, not one clear colour.
  const colours = new Set();
  for (let i = 0; i < image.data.length; i += 4 * 7) {
    colours.add((image.data[i] << 16) | (image.data[i + 1] << 8) | image.data[i + 2]);
  }
  expect(colours.size).toBeGreaterThan(100);
  expect(result.volumeOnly).not.toBe(result.bare);
  expect(result.particlesOnly).not.toBe(result.bare);
  expect(await page.$eval("#message", (element) => element.hidden)).toBe(true);

  // The fusion panel drives volume.fusion and volume.fusionLambda at run time.
  const before = await page.evaluate(() => ({ fusion: window.volume.fusion, lambda: window.volume.fusionLambda }));
  expect(before).toEqual({ fusion: true, lambda: 0 });
  await page.$eval("#fusion-lambda", (input) => {
    input.value = "0.6";
    input.dispatchEvent(new Event("input"));
  });
  expect(await page.evaluate(() => window.volume.fusionLambda)).toBeCloseTo(0.6, 6);
  expect(await page.$eval("#fusion-lambda-value", (output) => output.value)).toBe("0.60");
  await page.click("#fusion");
  expect(await page.evaluate(() => window.volume.fusion)).toBe(false);
  expect(await page.$eval("#fusion-lambda", (input) => input.disabled)).toBe(true);
  expect(problems).toEqual([]);
  await page.close();
});
