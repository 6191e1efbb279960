import { LruCache } from "../../../../lib/data/cache";

describe("LruCache", () => {
  test("evicts the least recently used entries over the budget and calls onEvict for each", () => {
    const evicted: string[] = [];
    const cache = new LruCache<string, string>(10, (key) => evicted.push(key));
    cache.set("a", "A", 4);
    cache.set("b", "B", 4);
    expect(cache.get("a")).toBe("A"); // a is now more recent than b
    cache.set("c", "C", 4);
    expect(evicted).toEqual(["b"]);
    expect(cache.has("b")).toBe(false);
    expect(cache.bytes).toBe(8);
  });

  test("spares pinned entries, and frees them on clear", () => {
    const evicted: string[] = [];
    const cache = new LruCache<string, number>(10, (key) => evicted.push(key));
    cache.set("shown", 1, 6);
    cache.setPinned("shown", true);
    cache.set("next", 2, 6);
    expect(evicted).toEqual([]);
    expect(cache.bytes).toBe(12);
    cache.set("later", 3, 1);
    expect(evicted).toEqual(["next"]);
    cache.clear();
    expect(evicted.sort()).toEqual(["later", "next", "shown"]);
    expect(cache.size).toBe(0);
    expect(cache.bytes).toBe(0);
  });

  test("an entry that grows counts its new size and evicts others, never itself", () => {
    const evicted: string[] = [];
    const cache = new LruCache<string, number>(10, (key) => evicted.push(key));
    cache.set("old", 1, 4);
    cache.set("growing", 2, 4);
    cache.setBytes("growing", 9);
    expect(evicted).toEqual(["old"]);
    expect(cache.bytes).toBe(9);
    cache.setBytes("growing", 12);
    expect(cache.has("growing")).toBe(true);
    expect(cache.bytes).toBe(12);
    cache.setBytes("absent", 5);
    expect(cache.bytes).toBe(12);
    expect(() => cache.setBytes("growing", -1)).toThrow("LruCache.setBytes: bytes must be a number ≥ 0, got -1.");
  });

  test("replacing a key frees the old value", () => {
    const evicted: number[] = [];
    const cache = new LruCache<number, number>(100, (_key, value) => evicted.push(value));
    cache.set(1, 10, 5);
    cache.set(1, 11, 5);
    expect(evicted).toEqual([10]);
    expect(cache.bytes).toBe(5);
  });

  test("refuses a non-positive budget", () => {
    expect(() => new LruCache(0)).toThrow("LruCache: budgetBytes must be a number > 0, got 0.");
  });
});
