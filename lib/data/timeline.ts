import { DataUsageError } from "./errors";

/** How times outside the tile set's range are shown. */
export type TimeMode = "clamp" | "hide";

/** The two time steps bracketing a time and the blend between them. */
export interface TimeBracket {
  /** Earlier time index. */
  index0: number;
  /** Later time index (= index0 at or past the ends). */
  index1: number;
  /** Blend weight of index1 in [0, 1]: value = V0 + (V1 − V0) · weight. */
  weight: number;
}

/**
 * Milliseconds since 1970 (UTC) of ISO-8601 times.
 *
 * Performance: allocates one Float64Array; call once per tile set.
 */
export function timesToMs(times: readonly string[]): Float64Array {
  const timesMs = new Float64Array(times.length);
  times.forEach((time, i) => (timesMs[i] = Date.parse(time)));
  return timesMs;
}

/**
 * Allocation-free {@link bracketTime}: writes into `result` and returns true, or
 * returns false (leaving `result` untouched) where `bracketTime` returns undefined.
 */
export function bracketTimeInto(timesMs: Float64Array, timeMs: number, mode: TimeMode, result: TimeBracket): boolean {
  const last = timesMs.length - 1;
  if (last < 0) throw new DataUsageError("bracketTime: timesMs must hold at least one time, got an empty array.");
  if (Number.isNaN(timeMs)) return false;
  if (timeMs <= timesMs[0] || timeMs >= timesMs[last]) {
    const atStart = timeMs <= timesMs[0];
    const exact = timeMs === (atStart ? timesMs[0] : timesMs[last]);
    if (!exact && mode === "hide") return false;
    const index = atStart ? 0 : last;
    // An exact first time of several still brackets [0, 1] so the next step is prefetched.
    result.index0 = index;
    result.index1 = atStart && exact && last > 0 ? 1 : index;
    result.weight = 0;
    return true;
  }
  // Largest n with timesMs[n] ≤ timeMs; the range check above guarantees 0 ≤ n < last.
  let low = 0;
  let high = last;
  while (high - low > 1) {
    const middle = (low + high) >>> 1;
    if (timesMs[middle] <= timeMs) low = middle;
    else high = middle;
  }
  result.index0 = low;
  result.index1 = low + 1;
  // Linear interpolation in time (Eq. 13): V_x = V_n + (V_{n+1} − V_n)(T_x − T_n)/(T_{n+1} − T_n).
  result.weight = (timeMs - timesMs[low]) / (timesMs[low + 1] - timesMs[low]);
  return true;
}

/**
 * Finds the time steps bracketing `timeMs` by binary search.
 *
 * @param timesMs - Strictly ascending times, ms since 1970 UTC.
 * @param timeMs - The time to show, ms since 1970 UTC.
 * @param mode - Outside the range: "clamp" holds the first or last step, "hide" gives undefined.
 * @returns The bracket, or undefined for a NaN time or (with "hide") one outside the range.
 * Performance: O(log n); allocates the result; per frame, use {@link bracketTimeInto}.
 */
export function bracketTime(timesMs: Float64Array, timeMs: number, mode: TimeMode): TimeBracket | undefined {
  const result: TimeBracket = { index0: 0, index1: 0, weight: 0 };
  return bracketTimeInto(timesMs, timeMs, mode, result) ? result : undefined;
}
