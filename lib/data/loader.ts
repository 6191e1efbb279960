import { DataUsageError, TileDataError } from "./errors";

/** The part of a fetch `Response` the loader reads. */
export interface ResponseLike {
  readonly ok: boolean;
  readonly status: number;
  readonly statusText: string;
  /** The body, read once. */
  arrayBuffer(): Promise<ArrayBuffer>;
}

/** `fetch`, or a stand-in for it (tests, an app's authenticated fetch). */
export type FetchLike = (url: string, init: { signal: AbortSignal }) => Promise<ResponseLike>;

/** Runs `callback` after `delayMs` and returns a function that cancels it. */
export type SetTimer = (callback: () => void, delayMs: number) => () => void;

/** A tile that could not be loaded after every attempt. */
export interface TileLoadFailure {
  readonly url: string;
  readonly attempts: number;
  /** The last attempt's error. */
  readonly error: Error;
}

/** Options of {@link TileLoader}. */
export interface TileLoaderOptions {
  readonly fetch: FetchLike;
  /** Tries per load, ≥ 1. Default 4. */
  readonly maximumAttempts?: number;
  /** Wait before the first retry, ms; doubles per retry. Default 500. */
  readonly retryDelayMs?: number;
  /** Longest wait between tries, ms. Default 8000. */
  readonly maximumRetryDelayMs?: number;
  /** A try that has not produced its bytes by then is aborted and counts as failed, ms. Default 20000. */
  readonly timeoutMs?: number;
  /** After a final failure, loads of that URL give undefined at once for this long, ms. Default 30000. */
  readonly failureCooldownMs?: number;
  /** Default: `setTimeout`. */
  readonly setTimer?: SetTimer;
  /** Clock for the cooldown, ms. Default: `Date.now`. */
  readonly now?: () => number;
  /** Called once per final failure. */
  readonly onFailure?: (failure: TileLoadFailure) => void;
}

const defaultSetTimer: SetTimer = (callback, delayMs) => {
  const handle = setTimeout(callback, delayMs);
  return () => clearTimeout(handle);
};

/**
 * Fetches and parses tiles with retries and exponential backoff.
 *
 * `load` never rejects: a tile that fails every attempt (HTTP error, network
 * error, timeout, or `parse` throwing on a corrupted or wrong-sized PNG) is
 * reported to `onFailure` and resolves undefined, so callers keep showing the
 * last good data. Concurrent loads of one URL share one request.
 */
export class TileLoader {
  private readonly inFlight = new Map<string, Promise<unknown>>();
  private readonly failedAtMs = new Map<string, number>();
  private readonly destroyController = new AbortController();
  private readonly maximumAttempts: number;
  private readonly retryDelayMs: number;
  private readonly maximumRetryDelayMs: number;
  private readonly timeoutMs: number;
  private readonly failureCooldownMs: number;
  private readonly setTimer: SetTimer;
  private readonly now: () => number;

  constructor(private readonly options: TileLoaderOptions) {
    if (typeof options.fetch !== "function") {
      throw new DataUsageError(`TileLoader: options.fetch must be a function, got ${typeof options.fetch}.`);
    }
    this.maximumAttempts = options.maximumAttempts ?? 4;
    if (!Number.isInteger(this.maximumAttempts) || this.maximumAttempts < 1) {
      throw new DataUsageError(
        `TileLoader: options.maximumAttempts must be an integer ≥ 1, got ${this.maximumAttempts}.`,
      );
    }
    this.retryDelayMs = options.retryDelayMs ?? 500;
    this.maximumRetryDelayMs = options.maximumRetryDelayMs ?? 8000;
    this.timeoutMs = options.timeoutMs ?? 20000;
    this.failureCooldownMs = options.failureCooldownMs ?? 30000;
    this.setTimer = options.setTimer ?? defaultSetTimer;
    this.now = options.now ?? Date.now;
  }

  /** Loads in progress. */
  get pendingCount(): number {
    return this.inFlight.size;
  }

  /**
   * Fetches `url` and parses its bytes, retrying on any failure.
   *
   * @param parse - Turns the bytes into the result; throwing counts as a failed try. Loads of one URL must parse alike,
   *   as a second concurrent call gets the first call's result.
   * @returns The parsed tile, or undefined after the last try failed, during the failure cooldown, or after destroy.
   */
  load<T>(url: string, parse: (bytes: Uint8Array) => T | Promise<T>): Promise<T | undefined> {
    const shared = this.inFlight.get(url);
    if (shared !== undefined) return shared as Promise<T | undefined>;
    const failedAtMs = this.failedAtMs.get(url);
    if (this.destroyed || (failedAtMs !== undefined && this.now() - failedAtMs < this.failureCooldownMs)) {
      return Promise.resolve(undefined);
    }
    const promise = this.loadWithRetries(url, parse).finally(() => this.inFlight.delete(url));
    this.inFlight.set(url, promise);
    return promise;
  }

  /** Aborts every load in progress (they resolve undefined, unreported); later loads resolve undefined at once. */
  destroy(): void {
    this.destroyController.abort();
  }

  private get destroyed(): boolean {
    return this.destroyController.signal.aborted;
  }

  private async loadWithRetries<T>(url: string, parse: (bytes: Uint8Array) => T | Promise<T>): Promise<T | undefined> {
    let lastError = new Error("not tried");
    for (let attempt = 1; attempt <= this.maximumAttempts; attempt++) {
      if (attempt > 1) {
        await this.sleep(Math.min(this.maximumRetryDelayMs, this.retryDelayMs * 2 ** (attempt - 2)));
      }
      if (this.destroyed) return undefined;
      try {
        const bytes = await this.fetchBytes(url);
        if (this.destroyed) return undefined;
        const result = await parse(bytes);
        this.failedAtMs.delete(url);
        return result;
      } catch (error) {
        if (this.destroyed) return undefined;
        lastError = error instanceof Error ? error : new Error(String(error));
      }
    }
    this.failedAtMs.set(url, this.now());
    this.options.onFailure?.({ url, attempts: this.maximumAttempts, error: lastError });
    return undefined;
  }

  private sleep(delayMs: number): Promise<void> {
    return new Promise((resolve) => {
      const cancel = this.setTimer(finish, delayMs);
      const signal = this.destroyController.signal;
      signal.addEventListener("abort", finish, { once: true });
      function finish(): void {
        cancel();
        signal.removeEventListener("abort", finish);
        resolve();
      }
    });
  }

  /** One try: the response's bytes, or a rejection on an HTTP error, a network error, a timeout or destroy. */
  private fetchBytes(url: string): Promise<Uint8Array> {
    const controller = new AbortController();
    return new Promise<Uint8Array>((resolve, reject) => {
      // A fetch that ignores its signal must not keep a destroyed loader's promise pending.
      const onDestroy = (): void => {
        controller.abort();
        reject(new Error("TileLoader destroyed"));
      };
      this.destroyController.signal.addEventListener("abort", onDestroy, { once: true });
      const cancelTimeout = this.setTimer(() => {
        controller.abort();
        reject(new TileDataError(`Tile ${url} did not arrive within ${this.timeoutMs} ms.`, url));
      }, this.timeoutMs);
      const settle = (): void => {
        cancelTimeout();
        this.destroyController.signal.removeEventListener("abort", onDestroy);
      };
      this.options
        .fetch(url, { signal: controller.signal })
        .then(async (response) => {
          if (!response.ok) {
            throw new TileDataError(`Tile ${url}: HTTP ${response.status} ${response.statusText}`.trim() + ".", url);
          }
          return new Uint8Array(await response.arrayBuffer());
        })
        .then(
          (bytes) => {
            settle();
            resolve(bytes);
          },
          (error: unknown) => {
            settle();
            reject(error);
          },
        );
    });
  }
}
