// Browser side: the time of one rendered frame. GPU time from EXT_disjoint_timer_query_webgl2 where the context
// has it (the headless Chromium here does not expose it on SwiftShader), and always the wall time up to a one-pixel
// read that waits for the frame to finish, so no queued frame hides in the next one.

/** @param {WebGL2RenderingContext} gl */
export function createFrameTimer(gl) {
  const timer = gl.getExtension("EXT_disjoint_timer_query_webgl2");
  const pixel = new Uint8Array(4);
  return {
    source: timer ? "EXT_disjoint_timer_query_webgl2" : "wall time to a one-pixel readPixels",
    /** Renders one frame with `render()`; resolves { wallMs, gpuMs } (gpuMs null without the extension). */
    async time(render) {
      const query = timer ? gl.createQuery() : null;
      const start = performance.now();
      if (query) gl.beginQuery(timer.TIME_ELAPSED_EXT, query);
      render();
      if (query) gl.endQuery(timer.TIME_ELAPSED_EXT);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      const wallMs = performance.now() - start;
      let gpuMs = null;
      if (query) {
        for (let i = 0; i < 200 && !gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE); i++) {
          await new Promise((resolve) => setTimeout(resolve, 2));
        }
        const ok = gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE) && !gl.getParameter(timer.GPU_DISJOINT_EXT);
        if (ok) gpuMs = gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6;
        gl.deleteQuery(query);
      }
      return { wallMs, gpuMs };
    },
    /** Renders `repeats` frames with `render()`; resolves their median { wallMs, gpuMs }. */
    async median(render, repeats) {
      const runs = [];
      for (let i = 0; i < repeats; i++) runs.push(await this.time(render));
      return { wallMs: median(runs.map((r) => r.wallMs)), gpuMs: median(runs.map((r) => r.gpuMs)) };
    },
  };
}

/** A primitive's share of the frame: `cost` minus the empty scene's, wall and GPU (null where either has none). */
export function overEmpty(cost, empty) {
  return {
    wallMs: cost.wallMs - empty.wallMs,
    gpuMs: cost.gpuMs === null || empty.gpuMs === null ? null : cost.gpuMs - empty.gpuMs,
  };
}

/** Median of a list of numbers (null when empty). */
export function median(values) {
  const sorted = values.filter((v) => v !== null && Number.isFinite(v)).sort((a, b) => a - b);
  if (sorted.length === 0) return null;
  const mid = Math.floor(sorted.length / 2);
  return sorted.length % 2 === 1 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

/** The renderer the figures were measured on: the GPU's name where the browser tells it, else WebGL's RENDERER. */
export function rendererName(gl) {
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
}
