// @ts-check
// SVG charts for the benchmarks: scatter plots of error against cost with the Pareto front marked, and lines of
// cost against size. Plain SVG text, no dependency, so docs/bench/*.svg render on GitHub and in any browser.

/**
 * @typedef {{ x: number, y: number, label?: string }} Point
 * @typedef {{ name: string, points: Point[], line?: boolean }} Series
 * @typedef {{ title: string, xLabel: string, yLabel: string, series: Series[], logX?: boolean, logY?: boolean,
 *   pareto?: boolean, width?: number, height?: number }} ChartSpec
 */

const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
const escape = (/** @type {string} */ text) =>
  text.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");

/**
 * The points no other point beats in both coordinates (smaller x and smaller y are better), sorted by x.
 * @param {Point[]} points
 */
export function paretoFront(points) {
  const sorted = [...points].sort((a, b) => a.x - b.x || a.y - b.y);
  /** @type {Point[]} */
  const front = [];
  for (const point of sorted) {
    if (front.length === 0 || point.y < front[front.length - 1].y) front.push(point);
  }
  return front;
}

/** @param {number} min @param {number} max @param {boolean} log */
function ticks(min, max, log) {
  if (log) {
    const out = [];
    for (let e = Math.floor(Math.log10(min)); e <= Math.ceil(Math.log10(max)); e++) {
      for (const m of [1, 2, 5]) {
        const v = m * 10 ** e;
        if (v >= min && v <= max) out.push(v);
      }
    }
    return out;
  }
  const step = 10 ** Math.floor(Math.log10((max - min) / 4 || 1));
  const nice = [1, 2, 5, 10].map((m) => m * step).find((s) => (max - min) / s <= 6) ?? 10 * step;
  const out = [];
  for (let v = Math.ceil(min / nice) * nice; v <= max + 1e-12; v += nice) out.push(Number(v.toPrecision(6)));
  return out;
}

/** @param {number} v */
const format = (v) => (Math.abs(v) >= 1000 || (Math.abs(v) < 0.01 && v !== 0) ? v.toExponential(0) : String(v));

/**
 * @param {ChartSpec} spec
 * @returns {string} an SVG document
 */
export function scatterChart(spec) {
  // The legend's column fits the longest series name (about 6.2 px a character at 11 px sans-serif).
  const legendWidth = Math.max(170, 40 + 6.2 * Math.max(0, ...spec.series.map((s) => s.name.length)));
  const width = spec.width ?? 550 + legendWidth;
  const height = spec.height ?? 440;
  const margin = { left: 70, right: legendWidth, top: 36, bottom: 50 };
  const all = spec.series.flatMap((s) => s.points).filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
  if (all.length === 0) throw new Error(`chart "${spec.title}": no finite points`);
  const range = (/** @type {number[]} */ values, /** @type {boolean} */ log) => {
    let lo = Math.min(...values);
    let hi = Math.max(...values);
    if (log) {
      lo = Math.max(lo, 1e-9);
      return [lo / 1.25, hi * 1.25];
    }
    const pad = (hi - lo) * 0.06 || Math.abs(hi) * 0.1 || 1;
    return [Math.min(0, lo - pad) === 0 && lo >= 0 ? 0 : lo - pad, hi + pad];
  };
  const [x0, x1] = range(
    all.map((p) => p.x),
    spec.logX === true,
  );
  const [y0, y1] = range(
    all.map((p) => p.y),
    spec.logY === true,
  );
  const sx = (/** @type {number} */ x) =>
    margin.left +
    ((spec.logX ? Math.log(x) - Math.log(x0) : x - x0) / (spec.logX ? Math.log(x1) - Math.log(x0) : x1 - x0)) *
      (width - margin.left - margin.right);
  const sy = (/** @type {number} */ y) =>
    height -
    margin.bottom -
    ((spec.logY ? Math.log(Math.max(y, 1e-9)) - Math.log(y0) : y - y0) /
      (spec.logY ? Math.log(y1) - Math.log(y0) : y1 - y0)) *
      (height - margin.top - margin.bottom);
  const parts = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" font-family="sans-serif" font-size="11">`,
    `<rect width="${width}" height="${height}" fill="white"/>`,
    `<text x="${width / 2}" y="20" text-anchor="middle" font-size="14">${escape(spec.title)}</text>`,
  ];
  for (const t of ticks(x0, x1, spec.logX === true)) {
    parts.push(
      `<line x1="${sx(t)}" y1="${margin.top}" x2="${sx(t)}" y2="${height - margin.bottom}" stroke="#eee"/>`,
      `<text x="${sx(t)}" y="${height - margin.bottom + 14}" text-anchor="middle">${format(t)}</text>`,
    );
  }
  for (const t of ticks(y0, y1, spec.logY === true)) {
    parts.push(
      `<line x1="${margin.left}" y1="${sy(t)}" x2="${width - margin.right}" y2="${sy(t)}" stroke="#eee"/>`,
      `<text x="${margin.left - 6}" y="${sy(t) + 4}" text-anchor="end">${format(t)}</text>`,
    );
  }
  parts.push(
    `<rect x="${margin.left}" y="${margin.top}" width="${width - margin.left - margin.right}" height="${height - margin.top - margin.bottom}" fill="none" stroke="#444"/>`,
    `<text x="${(margin.left + width - margin.right) / 2}" y="${height - 12}" text-anchor="middle">${escape(spec.xLabel)}</text>`,
    `<text transform="translate(16 ${(margin.top + height - margin.bottom) / 2}) rotate(-90)" text-anchor="middle">${escape(spec.yLabel)}</text>`,
  );
  spec.series.forEach((series, i) => {
    const colour = COLOURS[i % COLOURS.length];
    const points = series.points.filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
    if (series.line && points.length > 1) {
      const path = points.map((p, j) => `${j === 0 ? "M" : "L"}${sx(p.x).toFixed(1)},${sy(p.y).toFixed(1)}`).join("");
      parts.push(`<path d="${path}" fill="none" stroke="${colour}" stroke-width="1.5"/>`);
    }
    for (const p of points) {
      const title = p.label ? `<title>${escape(p.label)}</title>` : "";
      parts.push(
        `<circle cx="${sx(p.x).toFixed(1)}" cy="${sy(p.y).toFixed(1)}" r="3.2" fill="${colour}" fill-opacity="0.75">${title}</circle>`,
      );
    }
    const ly = margin.top + 8 + i * 16;
    parts.push(
      `<circle cx="${width - margin.right + 14}" cy="${ly}" r="4" fill="${colour}"/>`,
      `<text x="${width - margin.right + 24}" y="${ly + 4}">${escape(series.name)}</text>`,
    );
  });
  if (spec.pareto) {
    const front = paretoFront(all);
    const path = front.map((p, j) => `${j === 0 ? "M" : "L"}${sx(p.x).toFixed(1)},${sy(p.y).toFixed(1)}`).join("");
    parts.push(`<path d="${path}" fill="none" stroke="black" stroke-width="1.2" stroke-dasharray="4 3"/>`);
    const ly = margin.top + 8 + spec.series.length * 16;
    parts.push(
      `<line x1="${width - margin.right + 8}" y1="${ly}" x2="${width - margin.right + 20}" y2="${ly}" stroke="black" stroke-dasharray="4 3"/>`,
      `<text x="${width - margin.right + 24}" y="${ly + 4}">Pareto front</text>`,
    );
  }
  parts.push("</svg>");
  return `${parts.join("\n")}\n`;
}
