import { TileLoader, type FetchLike, type SetTimer, type TileLoadFailure } from "../../../../lib/data/loader";
import { response } from "../support/tileSet";

/** A manual clock: timers fire only when the test advances it, so backoff runs without waiting. */
function manualClock() {
  let nowMs = 0;
  const timers: { dueMs: number; delayMs: number; callback: () => void; cancelled: boolean }[] = [];
  const fired: number[] = [];
  const setTimer: SetTimer = (callback, delayMs) => {
    const timer = { dueMs: nowMs + delayMs, delayMs, callback, cancelled: false };
    timers.push(timer);
    return () => (timer.cancelled = true);
  };
  /** Lets promises settle, then fires the earliest live timer; repeats until none is left. */
  async function runAll(): Promise<void> {
    for (;;) {
      await new Promise((resolve) => setImmediate(resolve));
      const live = timers.filter((t) => !t.cancelled).sort((a, b) => a.dueMs - b.dueMs);
      if (live.length === 0) return;
      const next = live[0];
      next.cancelled = true;
      nowMs = next.dueMs;
      fired.push(next.delayMs);
      next.callback();
    }
  }
  return { setTimer, runAll, fired, now: () => nowMs };
}

describe("TileLoader", () => {
  test("retries with exponential backoff, then succeeds", async () => {
    const clock = manualClock();
    const statuses = [503, 404, 200];
    const fetch: FetchLike = async () => response(statuses.shift()!, new Uint8Array([7, 8]));
    const loader = new TileLoader({ fetch, setTimer: clock.setTimer, now: clock.now, retryDelayMs: 100 });
    const result = loader.load("https://t.test/a.png", (bytes) => Array.from(bytes));
    await clock.runAll();
    expect(await result).toEqual([7, 8]);
    expect(clock.fired).toEqual([100, 200]);
  });

  test("reports once after the last attempt and resolves undefined (never rejects)", async () => {
    const clock = manualClock();
    const failures: TileLoadFailure[] = [];
    let calls = 0;
    const fetch: FetchLike = async () => {
      calls++;
      throw new TypeError("network down");
    };
    const loader = new TileLoader({
      fetch,
      setTimer: clock.setTimer,
      now: clock.now,
      maximumAttempts: 4,
      retryDelayMs: 100,
      maximumRetryDelayMs: 300,
      onFailure: (failure) => failures.push(failure),
    });
    const result = loader.load("https://t.test/b.png", (bytes) => bytes);
    await clock.runAll();
    await expect(result).resolves.toBeUndefined();
    expect(calls).toBe(4);
    expect(clock.fired).toEqual([100, 200, 300]);
    expect(failures).toHaveLength(1);
    expect(failures[0]).toMatchObject({ url: "https://t.test/b.png", attempts: 4 });
    expect(failures[0].error.message).toBe("network down");
    // Within the cooldown the URL is not fetched again.
    await expect(loader.load("https://t.test/b.png", (bytes) => bytes)).resolves.toBeUndefined();
    expect(calls).toBe(4);
  });

  test("a parse error (corrupted PNG) counts as a failed attempt", async () => {
    const clock = manualClock();
    let calls = 0;
    const fetch: FetchLike = async () => response(200, new Uint8Array([++calls]));
    const loader = new TileLoader({ fetch, setTimer: clock.setTimer, now: clock.now });
    const result = loader.load("https://t.test/c.png", (bytes) => {
      if (bytes[0] < 3) throw new Error("corrupted");
      return bytes[0];
    });
    await clock.runAll();
    expect(await result).toBe(3);
  });

  test("times out a slow response and tries again", async () => {
    const clock = manualClock();
    let calls = 0;
    const fetch: FetchLike = (_url, init) =>
      ++calls === 1
        ? new Promise((_resolve, reject) => init.signal.addEventListener("abort", () => reject(new Error("aborted"))))
        : Promise.resolve(response(200, new Uint8Array([1])));
    const loader = new TileLoader({
      fetch,
      setTimer: clock.setTimer,
      now: clock.now,
      timeoutMs: 5000,
      retryDelayMs: 100,
    });
    const result = loader.load("https://t.test/d.png", (bytes) => bytes.length);
    await clock.runAll();
    expect(await result).toBe(1);
    expect(clock.fired).toEqual([5000, 100]);
  });

  test("shares one request between concurrent loads of a URL", async () => {
    const clock = manualClock();
    let calls = 0;
    const fetch: FetchLike = async () => {
      calls++;
      return response(200, new Uint8Array([5]));
    };
    const loader = new TileLoader({ fetch, setTimer: clock.setTimer, now: clock.now });
    const parse = (bytes: Uint8Array) => ({ value: bytes[0] });
    const first = loader.load("https://t.test/e.png", parse);
    const second = loader.load("https://t.test/e.png", parse);
    expect(loader.pendingCount).toBe(1);
    await clock.runAll();
    expect(await first).toBe(await second);
    expect(calls).toBe(1);
  });

  test("destroy resolves pending loads to undefined without a report", async () => {
    const clock = manualClock();
    const failures: TileLoadFailure[] = [];
    const fetch: FetchLike = () => new Promise(() => {});
    const loader = new TileLoader({
      fetch,
      setTimer: clock.setTimer,
      now: clock.now,
      onFailure: (f) => failures.push(f),
    });
    const result = loader.load("https://t.test/f.png", (bytes) => bytes);
    loader.destroy();
    await clock.runAll();
    await expect(result).resolves.toBeUndefined();
    expect(failures).toEqual([]);
  });
});
