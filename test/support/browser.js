// @ts-check
// Launches headless Chromium for the browser tests, the benchmarks and the snapshot tool.
// WebGL2 runs in software through SwiftShader, so the tests need no GPU.
import { mkdtempSync, rmSync, existsSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import puppeteer from "puppeteer-core";

/** Where Chromium is looked for: $CHROMIUM_PATH, $PUPPETEER_EXECUTABLE_PATH, then Debian's. */
export function chromiumPath() {
  const candidates = [process.env.CHROMIUM_PATH, process.env.PUPPETEER_EXECUTABLE_PATH, "/usr/bin/chromium"];
  const found = candidates.find((candidate) => candidate && existsSync(candidate));
  if (!found) {
    throw new Error(
      "No Chromium found. Install it (Debian: apt-get install -y chromium) or set CHROMIUM_PATH to a Chrome or Chromium binary.",
    );
  }
  return found;
}

export const CHROMIUM_FLAGS = [
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
  "--no-sandbox",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-gpu-driver-bug-workarounds",
  // performance.memory in exact bytes, not coarse buckets (the soak test reads the JS heap).
  "--enable-precise-memory-info",
];

/**
 * Starts a browser with a fresh profile; `close()` ends it and deletes the profile.
 */
export async function launchBrowser() {
  const userDataDir = mkdtempSync(path.join(os.tmpdir(), "cesium-typhoon-chromium-"));
  const browser = await puppeteer.launch({
    executablePath: chromiumPath(),
    headless: true,
    args: [...CHROMIUM_FLAGS, `--user-data-dir=${userDataDir}`],
    protocolTimeout: 600_000,
  });
  return {
    browser,
    async close() {
      await browser.close();
      rmSync(userDataDir, { recursive: true, force: true, maxRetries: 5, retryDelay: 200 });
    },
  };
}

/**
 * Opens a page and records every page error, console error and failed request,
 * which the render tests treat as failures. Recording stops when the page starts
 * to close: closing aborts requests still in flight (imagery tiles), and those
 * aborts are not the scene's failures (they once landed in a test's array between
 * `page.close()` and its assertions).
 * No wait on the page has a time limit of its own (puppeteer's default is 30 s): how long good work takes depends on
 * the machine, and a test that hangs is ended by jest's test timeout.
 * @param {import("puppeteer-core").Browser} browser
 * @param {string} url
 * @param {{ width: number, height: number }} viewport
 */
export async function openPage(browser, url, viewport) {
  const page = await browser.newPage();
  page.setDefaultTimeout(0);
  /** @type {string[]} */
  const problems = [];
  let closing = false;
  const record = (/** @type {string} */ problem) => {
    if (!closing) problems.push(problem);
  };
  page.on("pageerror", (error) => record(`page error: ${error instanceof Error ? error.message : String(error)}`));
  page.on("console", (message) => {
    if (message.type() === "error") record(`console error: ${message.text()}`);
  });
  page.on("requestfailed", (request) => record(`request failed: ${request.url()} ${request.failure()?.errorText}`));
  page.on("response", (response) => {
    if (response.status() >= 400) record(`HTTP ${response.status()}: ${response.url()}`);
  });
  const close = page.close.bind(page);
  page.close = async (options) => {
    closing = true;
    return close(options);
  };
  await page.setViewport({ width: viewport.width, height: viewport.height, deviceScaleFactor: 1 });
  await page.goto(url, { waitUntil: "load" });
  return { page, problems };
}
