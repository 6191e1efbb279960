// The bounds a soak run must stay within, shared by the short CI run and `npm run soak`. Live WebGL objects swing
// while the field swaps time pairs (a pair on screen, the next streaming in) and while option changes make shader
// variants (each volume keeps the programs of the variants it has drawn until it is destroyed), but they must not
// grow from the first third of the run to the last, and the last destroy() must leave no more WebGL objects than
// a warm-up cycle's teardown left (Cesium's own, made once). The JS heap may wander by garbage, not grow.
export const SOAK_BOUNDS = {
  /** Largest spread (max − min) of live objects of each kind over the settled samples (measured: 2, 1, 0, 0, 0, 9). */
  liveRange: { Texture: 8, Framebuffer: 4, Buffer: 2, VertexArray: 2, Renderbuffer: 0, Program: 16 },
  /** Largest growth (median of the last third − median of the first third) of each kind. */
  liveGrowth: { Texture: 2, Framebuffer: 1, Buffer: 0, VertexArray: 0, Renderbuffer: 0, Program: 4 },
  /** The same growth for the JS heap. */
  heapGrowthBytes: 8 * 1024 * 1024,
  /** The field's budgets (TyphoonField defaults, 256 MiB each). */
  fieldGpuBytes: 256 * 1024 * 1024,
  fieldCpuBytes: 256 * 1024 * 1024,
};

/**
 * The bounds a soak result breaks, in words (empty when it holds): errors on the page, GL errors, live objects
 * that swing too far, grow, or outlive destroy(), a JS heap that grows, field memory over its budgets.
 */
export function soakViolations(result) {
  const violations = [];
  if (result.problems.length > 0) violations.push(`page problems: ${result.problems.join("; ")}`);
  const { unhandledRejections, renderErrors } = result.trouble;
  if (unhandledRejections.length + renderErrors.length > 0) {
    violations.push(`trouble: ${JSON.stringify(result.trouble)}`);
  }
  if (result.glError !== 0) violations.push(`GL error ${result.glError}`);
  const { live, heapGrowthBytes, fieldMaxBytes } = result.summary;
  for (const [kind, { min, max, growth }] of Object.entries(live)) {
    if (max - min > SOAK_BOUNDS.liveRange[kind]) violations.push(`${kind}: live range ${min}..${max}`);
    if (growth > SOAK_BOUNDS.liveGrowth[kind]) violations.push(`${kind}: grew by ${growth}`);
    if (result.liveAfter[kind] > result.liveBefore[kind]) {
      violations.push(`${kind}: ${result.liveAfter[kind]} live after destroy(), ${result.liveBefore[kind]} before`);
    }
  }
  if (heapGrowthBytes === null)
    violations.push("no JS heap figures (launch Chromium with --enable-precise-memory-info)");
  else if (heapGrowthBytes >= SOAK_BOUNDS.heapGrowthBytes) violations.push(`JS heap grew by ${heapGrowthBytes} B`);
  if (fieldMaxBytes.gpu > SOAK_BOUNDS.fieldGpuBytes) violations.push(`field GPU bytes ${fieldMaxBytes.gpu}`);
  if (fieldMaxBytes.cpu > SOAK_BOUNDS.fieldCpuBytes) violations.push(`field CPU bytes ${fieldMaxBytes.cpu}`);
  return violations;
}
