import { DataUsageError } from "./errors";

interface Entry<V> {
  value: V;
  bytes: number;
  lastUsed: number;
  pinned: boolean;
}

/**
 * A least-recently-used cache under a byte budget.
 *
 * Recency is a counter stamped on each entry rather than Map re-insertion, so
 * `get` allocates nothing and can run per frame; eviction scans the entries
 * (O(n), only when a `set` goes over budget). Pinned entries (data on screen
 * now) are never evicted; the cache may exceed its budget while they alone fill it.
 */
export class LruCache<K extends string | number, V> {
  private readonly entries = new Map<K, Entry<V>>();
  private clock = 0;
  private totalBytes = 0;

  /**
   * @param budgetBytes - Bytes the cache may hold (> 0).
   * @param onEvict - Called once for each value that leaves the cache (evicted, deleted, replaced or cleared): free GPU resources here.
   */
  constructor(
    readonly budgetBytes: number,
    private readonly onEvict: (key: K, value: V) => void = () => {},
  ) {
    if (!(budgetBytes > 0)) throw new DataUsageError(`LruCache: budgetBytes must be a number > 0, got ${budgetBytes}.`);
  }

  /** Bytes held now. */
  get bytes(): number {
    return this.totalBytes;
  }

  /** Entries held now. */
  get size(): number {
    return this.entries.size;
  }

  has(key: K): boolean {
    return this.entries.has(key);
  }

  /** The value, marking it most recently used; undefined when absent. */
  get(key: K): V | undefined {
    const entry = this.entries.get(key);
    if (entry === undefined) return undefined;
    entry.lastUsed = ++this.clock;
    return entry.value;
  }

  /** Adds or replaces a value of `bytes` bytes, then evicts the least recently used unpinned entries while over budget. */
  set(key: K, value: V, bytes: number): void {
    if (!(bytes >= 0)) throw new DataUsageError(`LruCache.set: bytes must be a number ≥ 0, got ${bytes}.`);
    this.delete(key);
    this.entries.set(key, { value, bytes, lastUsed: ++this.clock, pinned: false });
    this.totalBytes += bytes;
    this.evictOverBudget(key);
  }

  /**
   * Changes the bytes an entry counts for (its value grew or shrank), then evicts the least recently used unpinned
   * other entries while over budget. No effect on an absent key.
   */
  setBytes(key: K, bytes: number): void {
    const entry = this.entries.get(key);
    if (entry === undefined) return;
    if (!(bytes >= 0)) throw new DataUsageError(`LruCache.setBytes: bytes must be a number ≥ 0, got ${bytes}.`);
    this.totalBytes += bytes - entry.bytes;
    entry.bytes = bytes;
    this.evictOverBudget(key);
  }

  /** Keeps (true) or releases (false) an entry from eviction. No effect on an absent key. */
  setPinned(key: K, pinned: boolean): void {
    const entry = this.entries.get(key);
    if (entry !== undefined) entry.pinned = pinned;
  }

  /** Calls `visit` with each value, in no particular order, without marking any as used. */
  forEach(visit: (value: V) => void): void {
    for (const entry of this.entries.values()) visit(entry.value);
  }

  /** Removes an entry, calling onEvict; false when absent. */
  delete(key: K): boolean {
    const entry = this.entries.get(key);
    if (entry === undefined) return false;
    this.entries.delete(key);
    this.totalBytes -= entry.bytes;
    this.onEvict(key, entry.value);
    return true;
  }

  /** Removes every entry, pinned ones too, calling onEvict for each. */
  clear(): void {
    for (const key of [...this.entries.keys()]) this.delete(key);
  }

  /** Evicts until within budget, sparing pinned entries and `keep` (the entry just added). */
  private evictOverBudget(keep: K): void {
    while (this.totalBytes > this.budgetBytes) {
      let oldestKey: K | undefined;
      let oldestUse = Infinity;
      for (const [key, entry] of this.entries) {
        if (!entry.pinned && key !== keep && entry.lastUsed < oldestUse) {
          oldestUse = entry.lastUsed;
          oldestKey = key;
        }
      }
      if (oldestKey === undefined) return;
      this.delete(oldestKey);
    }
  }
}
