// @ts-check
// --time-step: slabs at a finer time interval than the file's, each the linear
// blend of the two source steps around it (the paper's Eq. 13):
//   V_x = V_n + (V_{n+1} − V_n)(T_x − T_n)/(T_{n+1} − T_n).
// The last two source slabs of each variable are kept, so a writer that walks
// the target times in order reads every source step once and holds two.
import { UsageError } from "../errors.js";

/**
 * Target times from the first to the last source time every `stepHours`.
 * @param {number[]} sourceMs ascending epoch milliseconds
 * @param {number} stepHours > 0
 * @returns {number[]}
 */
export function targetTimes(sourceMs, stepHours) {
  if (!(stepHours > 0)) throw new UsageError(`build: --time-step must be a positive number of hours, got ${stepHours}`);
  const stepMs = Math.round(stepHours * 3_600_000);
  if (stepMs < 1000) throw new UsageError(`build: --time-step ${stepHours} is under one second`);
  const first = sourceMs[0];
  const last = sourceMs[sourceMs.length - 1];
  const times = [];
  for (let time = first; time <= last; time += stepMs) times.push(time);
  return times;
}

/**
 * Where a target time falls: the source index n before it and the weight of n + 1.
 * @param {number[]} sourceMs
 * @param {number} timeMs inside [sourceMs[0], sourceMs[last]]
 * @returns {{ index: number, weight: number }}
 */
export function bracket(sourceMs, timeMs) {
  let index = 0;
  while (index < sourceMs.length - 1 && sourceMs[index + 1] <= timeMs) index++;
  if (index === sourceMs.length - 1) return { index, weight: 0 };
  return { index, weight: (timeMs - sourceMs[index]) / (sourceMs[index + 1] - sourceMs[index]) };
}

/**
 * Eq. 13 for whole slabs: a + (b − a) × weight, NaN where either is missing.
 * @param {Float32Array} before V_n
 * @param {Float32Array} after V_{n+1}
 * @param {number} weight (T_x − T_n)/(T_{n+1} − T_n)
 */
export function blendSlabs(before, after, weight) {
  const out = new Float32Array(before.length);
  for (let index = 0; index < out.length; index++) out[index] = before[index] + (after[index] - before[index]) * weight;
  return out;
}

/**
 * Wraps a per-source-step reader into one over the target times.
 * @param {number[]} sourceMs
 * @param {number[]} targetMs
 * @param {(name: string, sourceIndex: number) => Promise<Float32Array>} readSource
 * @returns {(name: string, targetIndex: number) => Promise<Float32Array>}
 */
export function temporalReader(sourceMs, targetMs, readSource) {
  /** @type {Map<string, Map<number, Float32Array>>} */
  const cache = new Map();
  /** @param {string} name @param {number} index */
  const source = async (name, index) => {
    let slabs = cache.get(name);
    if (!slabs) cache.set(name, (slabs = new Map()));
    const cached = slabs.get(index);
    if (cached) return cached;
    const slab = await readSource(name, index);
    slabs.set(index, slab);
    // Keep two: the pair that brackets the current target time.
    for (const key of slabs.keys()) if (slabs.size > 2 && key !== index) slabs.delete(key);
    return slab;
  };
  return async (name, targetIndex) => {
    const { index, weight } = bracket(sourceMs, targetMs[targetIndex]);
    if (weight === 0) return source(name, index);
    const before = await source(name, index);
    const after = await source(name, index + 1);
    return blendSlabs(before, after, weight);
  };
}
