// The frame-time readout: the mean time between the last frames the scene drew, which is what the controls
// cost on this machine (the GPU's work included, since a frame cannot start before the last one is presented).

const FRAMES_AVERAGED = 30;
const UPDATES_PER_SECOND = 4;

/** @param {import("cesium").Scene} scene @param {HTMLElement} element */
export function showFrameTime(scene, element) {
  const intervals = [];
  let lastFrame;
  let lastShown = 0;
  scene.postRender.addEventListener(() => {
    const now = performance.now();
    if (lastFrame !== undefined) intervals.push(now - lastFrame);
    if (intervals.length > FRAMES_AVERAGED) intervals.shift();
    lastFrame = now;
    if (intervals.length === 0 || now - lastShown < 1000 / UPDATES_PER_SECOND) return;
    lastShown = now;
    const meanMs = intervals.reduce((sum, ms) => sum + ms, 0) / intervals.length;
    element.textContent = `frame: ${meanMs.toFixed(1)} ms (${(1000 / meanMs).toFixed(1)} fps)`;
  });
}
