// @ts-check
// A progress bar for long commands: redrawn in place on a terminal, silent
// otherwise (logs and pipes get the command's one summary line instead).

/**
 * @typedef {{ isTTY?: boolean, columns?: number, write: (text: string) => unknown }} ProgressStream
 */

/** Redraws at most this often, so a fast build does not spend its time printing. */
const REDRAW_MS = 100;
const BAR_WIDTH = 24;

/**
 * "1:05:03", "4:07", "12s".
 * @param {number} seconds
 */
export function formatDuration(seconds) {
  const whole = Math.max(0, Math.round(seconds));
  const hours = Math.floor(whole / 3600);
  const minutes = Math.floor((whole % 3600) / 60);
  const rest = whole % 60;
  if (hours > 0) return `${hours}:${String(minutes).padStart(2, "0")}:${String(rest).padStart(2, "0")}`;
  if (minutes > 0) return `${minutes}:${String(rest).padStart(2, "0")}`;
  return `${rest}s`;
}

/**
 * One line of the bar: label, bar, steps done of all, percentage and the time left.
 * @param {string} label
 * @param {number} done
 * @param {number} total
 * @param {number} elapsedMs
 * @param {string} [detail] more to say ("120.4 MB read")
 */
export function formatProgressLine(label, done, total, elapsedMs, detail = "") {
  const fraction = total > 0 ? Math.min(1, done / total) : 0;
  const filled = Math.round(fraction * BAR_WIDTH);
  const bar = "#".repeat(filled) + "-".repeat(BAR_WIDTH - filled);
  const eta = done > 0 && done < total ? ` ETA ${formatDuration(((elapsedMs / done) * (total - done)) / 1000)}` : "";
  return `${label} [${bar}] ${done}/${total} ${Math.floor(fraction * 100)}%${detail ? `, ${detail}` : ""}${eta}`;
}

/**
 * Creates a progress reporter.
 * @param {ProgressStream} stream usually process.stderr
 * @param {string} label e.g. "tiles"
 * @param {() => number} [now] clock in ms (for tests)
 * @param {() => string} [detail] more to say on each redraw ("120.4 MB read")
 * @returns {{ update: (done: number, total: number) => void, finish: () => void }}
 * @example
 * const progress = createProgress(process.stderr, "tiles");
 * await writeTileSet({ ...options, onProgress: progress.update });
 * progress.finish();
 */
export function createProgress(stream, label, now = Date.now, detail = () => "") {
  const startMs = now();
  let lastDrawMs = -Infinity;
  let drawn = false;
  return {
    update(done, total) {
      if (!stream.isTTY) return;
      const time = now();
      if (time - lastDrawMs < REDRAW_MS && done < total) return;
      lastDrawMs = time;
      const line = formatProgressLine(label, done, total, time - startMs, detail());
      stream.write(`\r${line.slice(0, (stream.columns ?? 80) - 1)}\x1b[K`);
      drawn = true;
    },
    finish() {
      // Clear the bar so that the summary line starts on a clean line.
      if (drawn) stream.write("\r\x1b[K");
      drawn = false;
    },
  };
}
