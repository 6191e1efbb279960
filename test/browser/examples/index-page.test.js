// The demo page that `npm start` serves renders a globe with nothing from the network, and its panels, readouts
// and URL state drive and describe the primitives.
/* global Cesium -- in the code that page.evaluate runs in the page */
import { openPage } from "../../support/browser.js";
import { decodeDataUrl } from "../../support/compare.js";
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

/** Sets a panel control as a user would and fires the event the page listens to. */
async function setControl(page, id, value) {
  await page.$eval(
    `#${id}`,
    (element, value) => {
      if (element.type === "checkbox") element.checked = value === "true";
      else if (element.multiple)
        for (const option of element.options) option.selected = value.split(",").includes(option.value);
      else element.value = value;
      element.dispatchEvent(new Event(element.type === "range" ? "input" : "change"));
    },
    value,
  );
}

/** The controls' values as the page shows them: checked state, selected values joined by commas, or value. */
function controlValues(page, ids) {
  return page.evaluate(
    (ids) =>
      Object.fromEntries(
        ids.map((id) => {
          const element = document.getElementById(id);
          if (element.type === "checkbox") return [id, String(element.checked)];
          if (element.multiple) return [id, [...element.selectedOptions].map((option) => option.value).join(",")];
          return [id, element.value];
        }),
      ),
    ids,
  );
}

/** The primitives' properties the controls below set. */
function layerState(page) {
  return page.evaluate(() => {
    const { volume, particles } = window;
    const options = particles.options;
    return {
      variable: volume.variable,
      valueRange: [...volume.valueRange],
      interpolation: volume.interpolation,
      stepVoxels: volume.stepVoxels,
      edges: { enabled: volume.edges.enabled, threshold: volume.edges.threshold },
      clip: volume.clip,
      opacityStops: volume.opacityStops.map((stop) => stop.position),
      volumeExaggeration: volume.heightExaggeration,
      fusionLambda: volume.fusionLambda,
      particleCount: options.particleCount,
      speedFactor: options.speedFactor,
      lifetimeRangeS: [...options.lifetimeRangeS],
      widthPx: options.widthPx,
      trailLength: options.trailLength,
      integrator: options.integrator,
      smoothTrails: options.smoothTrails,
      levels: [...options.levels],
      particleExaggeration: options.heightExaggeration,
      trackShown: window.stormTrack.steps.every((entity) => entity.show) && window.stormTrack.now.show,
      timeBlending: window.field.timeBlending,
    };
  });
}

test("examples/index.html shows the fused demo offline: globe, volume and particles, with no page, console or network error", async () => {
  const { page, problems } = await openPage(harness.browser, `${harness.server.url}/examples/`, VIEWPORT);
  await page.waitForFunction(() => window.viewer?.scene.globe.tilesLoaded === true, { polling: 500 });
  await page.waitForFunction(() => window.volume !== undefined && window.particles !== undefined);
  expect(await page.evaluate(() => window.field.times[0])).toBe("2017-08-22T00:00:00Z");
  const result = await page.evaluate(async () => {
    const { viewer, volume, particles } = window;
    // The clock has played while the globe loaded; back at landfall the storm is where the readout looks for it.
    viewer.clock.shouldAnimate = false;
    viewer.clock.currentTime = Cesium.JulianDate.fromIso8601("2017-08-23T00:00:00Z");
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
    grab(true, true);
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

  // At 320 × 240 the panels start folded; the user opens them.
  expect(await page.$eval("#controls", (element) => element.open)).toBe(false);
  await page.click("#controls > summary");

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

  // The frame-time readout shows a number once frames are drawn.
  await page.waitForFunction(() => /frame: \d+\.\d ms/.test(document.getElementById("frame-time").textContent));

  // Over the storm the readout names the place, the wind's speed and where it blows from. At 320 × 240 the open
  // panel covers the view, so it is folded again first; the storm lies just below the middle of the view, and a
  // few points near it keep the test independent of its exact place.
  await page.click("#controls > summary");
  let readout = "";
  for (const [x, y] of [
    [160, 140],
    [150, 150],
    [170, 130],
  ]) {
    // The readout answers every move (with the place under the cursor, or its idle text): blank it, move, and wait
    // for this move's answer however long the page takes to sample there.
    await page.$eval("#readout", (element) => (element.textContent = ""));
    await page.mouse.move(x, y);
    await page.waitForFunction(() => document.getElementById("readout").textContent !== "");
    readout = await page.$eval("#readout", (element) => element.textContent);
    if (/from \d+° \([NESW]+\)/.test(readout)) break;
  }
  expect(readout).toMatch(
    /^\d+\.\d\d° E \d+\.\d\d° N, \d+ m: wind \d+\.\d m s⁻¹ from \d+° \([NESW]+\), 2017-08-23T00:00:00Z$/,
  );

  // Cesium's scene-mode picker is there, and in 2D and Columbus view both layers still draw (docs/scene-modes.md).
  expect(await page.$(".cesium-sceneModePicker-wrapper")).not.toBeNull();
  const drawnIn = await page.evaluate(async () => {
    const { viewer, volume, particles } = window;
    const frames = () =>
      new Promise((resolve) => {
        let left = 3;
        const done = viewer.scene.postRender.addEventListener(() => {
          if (--left > 0) return;
          done();
          resolve(undefined);
        });
        viewer.scene.requestRender();
      });
    const grab = async (show) => {
      volume.show = show;
      particles.show = show;
      await frames();
      return viewer.scene.canvas.toDataURL("image/png");
    };
    const drawn = {};
    for (const [mode, morph] of [
      ["2D", () => viewer.scene.morphTo2D(0)],
      ["columbus", () => viewer.scene.morphToColumbusView(0)],
      ["3D", () => viewer.scene.morphTo3D(0)],
    ]) {
      morph();
      viewer.camera.setView({ destination: Cesium.Cartesian3.fromDegrees(114, 21, 2.5e6) });
      const without = await grab(false);
      let withLayers = await grab(true);
      for (let tries = 0; tries < 100 && withLayers === without; tries++) withLayers = await grab(true);
      drawn[mode] = withLayers !== without;
    }
    return drawn;
  });
  expect(drawnIn).toEqual({ "2D": true, columbus: true, "3D": true });
  expect(problems).toEqual([]);
  await page.close();
});

test("every panel drives its primitive property, the URL's hash follows, and opening that URL restores the view", async () => {
  const { page, problems } = await openPage(harness.browser, `${harness.server.url}/examples/`, VIEWPORT);
  await page.waitForFunction(() => window.particles !== undefined, { polling: 250 });
  await page.evaluate(() => {
    window.viewer.clock.shouldAnimate = false;
    window.viewer.clock.currentTime = Cesium.JulianDate.fromIso8601("2017-08-22T12:00:00Z");
  });
  const defaults = await layerState(page);
  expect(defaults).toMatchObject({
    variable: "speed",
    interpolation: "trilinear",
    particleCount: 4096,
    integrator: "rk4",
    trackShown: true,
    timeBlending: "motion",
  });

  const edits = {
    "volume-transfer-function": "eyewall",
    "volume-interpolation": "nearest",
    "volume-step": "1",
    "volume-edges": "true",
    "volume-edge-threshold": "0.5",
    "clip-west": "110.125",
    "clip-top": "5000",
    "height-exaggeration": "20",
    "particle-count": "1024",
    "particle-speed-factor": "3600",
    "particle-lifetime": "12",
    "particle-width": "3",
    "particle-trail-length": "24",
    "particle-integrator": "rk4",
    "particle-smoothing": "true",
    "particle-levels": "0,4",
    "fusion-lambda": "0.3",
    "track-show": "false",
    "track-motion": "false",
    // Last: a new variable replaces the volume, which must keep every setting above.
    "volume-variable": "u",
  };
  for (const [id, value] of Object.entries(edits)) await setControl(page, id, value);
  const edited = await layerState(page);
  const u = await page.evaluate(() => window.field.variables.u);
  const extent = Math.max(Math.abs(u.min), Math.abs(u.max));
  const expected = {
    variable: "u",
    valueRange: [-extent, extent],
    interpolation: "nearest",
    stepVoxels: 1,
    edges: { enabled: true, threshold: 0.5 },
    clip: { west: 110.125, maximumHeightM: 5000 },
    opacityStops: [0, 0.6, 1],
    volumeExaggeration: 20,
    fusionLambda: 0.3,
    particleCount: 1024,
    speedFactor: 3600,
    lifetimeRangeS: [4 * 3600, 12 * 3600],
    widthPx: 3,
    trailLength: 24,
    integrator: "rk4",
    smoothTrails: true,
    levels: [0, 4],
    particleExaggeration: 20,
    trackShown: false,
    timeBlending: "linear",
  };
  expect(edited).toEqual(expected);
  // Hybrid spacing means nothing for nearest sampling: its slider is disabled.
  expect(await page.$eval("#volume-hybrid-spacing", (element) => element.disabled)).toBe(true);

  await page.waitForFunction(() => location.hash.includes("variable=u") && location.hash.includes("play=0"));
  const hash = await page.evaluate(() => location.hash);
  const state = new URLSearchParams(hash.slice(1));
  expect(Object.fromEntries(state)).toMatchObject({
    tf: "eyewall",
    interpolation: "nearest",
    step: "1",
    edges: "true",
    "clip-west": "110.125",
    count: "1024",
    integrator: "rk4",
    levels: "0,4",
    lambda: "0.3",
    blend: "false",
    time: "2017-08-22T12:00:00Z",
  });
  const camera = await page.evaluate(() => {
    const where = window.viewer.camera.positionCartographic;
    return [Cesium.Math.toDegrees(where.longitude), Cesium.Math.toDegrees(where.latitude), where.height];
  });
  const savedCamera = state.get("camera").split(",").map(Number);
  expect(savedCamera[0]).toBeCloseTo(camera[0], 3);
  expect(savedCamera[1]).toBeCloseTo(camera[1], 3);
  expect(Math.abs(savedCamera[2] - camera[2])).toBeLessThan(1);
  await page.close();

  // A shared link: another page opened with the hash shows the same panel, primitives, camera and time.
  const shared = await openPage(harness.browser, `${harness.server.url}/examples/${hash}`, VIEWPORT);
  await shared.page.waitForFunction(() => window.particles !== undefined, { polling: 250 });
  expect(await controlValues(shared.page, Object.keys(edits))).toEqual(edits);
  expect(await layerState(shared.page)).toEqual(expected);
  const restored = await shared.page.evaluate(() => {
    const { camera, clock } = window.viewer;
    const where = camera.positionCartographic;
    return {
      camera: [Cesium.Math.toDegrees(where.longitude), Cesium.Math.toDegrees(where.latitude), where.height],
      time: Cesium.JulianDate.toIso8601(clock.currentTime, 0),
      playing: clock.shouldAnimate,
    };
  });
  expect(restored.time).toBe("2017-08-22T12:00:00Z");
  expect(restored.playing).toBe(false);
  expect(restored.camera[0]).toBeCloseTo(savedCamera[0], 3);
  expect(restored.camera[1]).toBeCloseTo(savedCamera[1], 3);
  expect(Math.abs(restored.camera[2] - savedCamera[2])).toBeLessThan(1);
  expect(problems).toEqual([]);
  expect(shared.problems).toEqual([]);
  await shared.page.close();
});

test("examples/index.html names the tiles in #message when they fail to load", async () => {
  const missing = "/nonexistent/manifest.json";
  const { page, problems } = await openPage(
    harness.browser,
    `${harness.server.url}/examples/?tiles=${missing}`,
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
