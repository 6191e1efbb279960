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

test("examples/index.html renders the offline globe with no page, console or network error", async () => {
  const { page, problems } = await openPage(chromium.browser, `${server.url}/examples/`, { width: 320, height: 240 });
  await page.waitForFunction(() => window.viewer?.scene.globe.tilesLoaded === true, { timeout: 120_000, polling: 500 });
  // The sample tile set loaded and its times drive the clock.
  await page.waitForFunction(() => window.field !== undefined, { timeout: 60_000 });
  expect(await page.evaluate(() => window.field.times[0])).toBe("2017-08-22T00:00:00Z");
  const dataUrl = await page.evaluate(() => {
    window.viewer.render();
    return window.viewer.scene.canvas.toDataURL("image/png");
  });
  const image = decodeDataUrl(dataUrl);
  // A drawn globe has land and sea: many distinct colours, not one clear colour.
  const colours = new Set();
  for (let i = 0; i < image.data.length; i += 4 * 7) {
    colours.add((image.data[i] << 16) | (image.data[i + 1] << 8) | image.data[i + 2]);
  }
  expect(colours.size).toBeGreaterThan(100);
  expect(await page.$eval("#message", (element) => element.hidden)).toBe(true);
  expect(problems).toEqual([]);
  await page.close();
});
