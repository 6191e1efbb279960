// @ts-check
// Seeded mutations of NetCDF files for the fuzz test (test/unit/data-tools/faults/fuzz.test.ts)
// and `npm run fuzz`. The same seed gives the same cases, so a failure can be replayed.

/**
 * mulberry32: a small, fast, seedable PRNG (uniform in [0, 1)).
 * @param {number} seed
 */
export function prng(seed) {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Values that break size and offset arithmetic when written over a header field. */
const HOSTILE_INTEGERS = [0, 1, 0x7fffffff, 0x80000000, 0xffffffff, 0x0fffffff, 1000000];

/**
 * The mutation kinds, each a pure function of (bytes, random) returning a new buffer.
 * @type {Record<string, (bytes: Uint8Array, random: () => number) => Uint8Array>}
 */
export const MUTATIONS = {
  "flip bytes anywhere": (bytes, random) => {
    const out = bytes.slice();
    const flips = 1 + Math.floor(random() * 8);
    for (let i = 0; i < flips; i++) out[Math.floor(random() * out.length)] ^= 1 + Math.floor(random() * 255);
    return out;
  },
  "flip bytes in the header": (bytes, random) => {
    const out = bytes.slice();
    const span = Math.min(out.length, 2048);
    const flips = 1 + Math.floor(random() * 4);
    for (let i = 0; i < flips; i++) out[Math.floor(random() * span)] ^= 1 + Math.floor(random() * 255);
    return out;
  },
  truncate: (bytes, random) => bytes.slice(0, Math.floor(random() * bytes.length)),
  "hostile integer in the header": (bytes, random) => {
    const out = bytes.slice();
    const span = Math.max(4, Math.min(out.length, 2048) - 4);
    const offset = Math.floor((random() * span) / 4) * 4;
    const value = HOSTILE_INTEGERS[Math.floor(random() * HOSTILE_INTEGERS.length)];
    new DataView(out.buffer, out.byteOffset, out.byteLength).setUint32(offset, value >>> 0, false);
    return out;
  },
  "zeroed block": (bytes, random) => {
    const out = bytes.slice();
    const start = Math.floor(random() * out.length);
    out.fill(0, start, Math.min(out.length, start + 1 + Math.floor(random() * 4096)));
    return out;
  },
};

/**
 * The cases of one run: `count` mutations of the given files, cycling through files and kinds.
 * @param {{ name: string, bytes: Uint8Array, store?: { root: string, target: string } }[]} files
 * @param {number} count
 * @param {number} seed
 */
export function* fuzzCases(files, count, seed) {
  const random = prng(seed);
  const kinds = Object.keys(MUTATIONS);
  for (let index = 0; index < count; index++) {
    const file = files[index % files.length];
    const kind = kinds[Math.floor(index / files.length) % kinds.length];
    yield { index, file: file.name, kind, bytes: MUTATIONS[kind](file.bytes, random), store: file.store };
  }
}
