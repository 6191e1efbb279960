// @ts-check
// Where the bytes of a Zarr store come from: a local folder or an http(s) URL, behind the one
// interface zarrita reads through (get, getRange). Both count what they read, so that a build can
// report its input rate and the tests can hold it to the chunks it needs. A metadata key that is
// absent is normal (zarrita probes v2 and v3 names); a chunk that is absent is an error naming the
// key, since a reanalysis store holds every chunk and a silent fill would tile invented calm air.
import { open, readdir } from "node:fs/promises";
import path from "node:path";
import { DataError } from "../errors.js";
import { takeBuffer } from "./buffer-pool.js";

/**
 * Each default can also be set by the environment (TYPHOON_TILES_HTTP_CONCURRENCY, _RETRIES, _TIMEOUT_MS,
 * _BACKOFF_MS), for a build behind a slow link or a test.
 * @typedef {object} HttpOptions
 * @property {number} [concurrency] requests in flight at most (default 8)
 * @property {number} [retries] further tries after a network error, a time-out, 429 or 5xx (default 4)
 * @property {number} [timeoutMs] for one request, headers and body (default 60 s)
 * @property {number} [backoffMs] before the first retry; doubled before each next one (default 500 ms)
 */

/**
 * @typedef {object} StoreStats
 * @property {number} requests reads of keys (and byte ranges) that returned bytes
 * @property {number} bytes bytes those reads returned
 */

/**
 * What zarrita passes through to a read, and where the store writes the key it read, so that an
 * error in decoding a chunk can name it.
 * @typedef {{ signal?: AbortSignal, key?: string }} ReadContext
 */

/**
 * @typedef {{ offset: number, length: number } | { suffixLength: number }} RangeQuery
 */

/**
 * @typedef {object} ZarrStore
 * @property {string} location as the user named it
 * @property {boolean} remote
 * @property {StoreStats} stats
 * @property {(key: string, context?: ReadContext) => Promise<Uint8Array | undefined>} get
 * @property {(key: string, range: RangeQuery, context?: ReadContext) => Promise<Uint8Array | undefined>} getRange
 * @property {<T>(key: string, consume: (parts: AsyncIterable<Uint8Array>) => Promise<T>, context?: ReadContext) => Promise<T>} stream
 *   hands a chunk's bytes to `consume`: from a folder as they are read (a megabyte at a time, not the whole
 *   chunk); over HTTP as they arrive, a connection lost midway retried from the start with a fresh consumer
 * @property {(prefix: string) => Promise<string[] | null>} list names directly under a key prefix; null where
 *   the store cannot be listed (HTTP)
 */

/**
 * Bytes that stopped arriving (a connection or a disk read lost midway): worth another try, unlike an error of
 * the code that consumes them.
 */
class StreamBroken extends Error {}

/**
 * The parts of a stream, counted as they arrive, with a failure to deliver them marked StreamBroken.
 * @param {AsyncIterable<Uint8Array>} stream
 * @param {(bytes: number) => void} onBytes
 * @returns {AsyncIterableIterator<Uint8Array>}
 */
function guarded(stream, onBytes) {
  const inner = stream[Symbol.asyncIterator]();
  return {
    [Symbol.asyncIterator]() {
      return this;
    },
    async next() {
      try {
        const result = await inner.next();
        if (!result.done) onBytes(result.value.length);
        return result;
      } catch (error) {
        throw new StreamBroken(describe(error));
      }
    },
    async return() {
      await inner.return?.();
      return { done: true, value: undefined };
    },
  };
}

/** What a source's stream gives for an absent key. */
const MISSING = Symbol("missing");

const METADATA_KEY = /(^|\/)(zarr\.json|\.zarray|\.zattrs|\.zgroup|\.zmetadata)$/;

/**
 * A key as messages name it: relative to the store's root ("u/c/0/0/0/0").
 * @param {string} key
 */
function keyName(key) {
  return key.replace(/^\//, "");
}

/** @param {string} location */
export function isRemote(location) {
  return /^https?:\/\//i.test(location);
}

/**
 * Opens the byte source of a store.
 * @param {string} location a folder or an http(s) URL
 * @param {HttpOptions} [options] for URLs
 * @returns {ZarrStore}
 */
export function openZarrStore(location, options = {}) {
  const stats = { requests: 0, bytes: 0 };
  const source = isRemote(location) ? httpSource(location, options) : folderSource(location);
  /**
   * @param {string} key
   * @param {Uint8Array | undefined} bytes
   * @param {ReadContext | undefined} context
   */
  const account = (key, bytes, context) => {
    if (context) context.key = keyName(key);
    if (bytes === undefined) {
      if (METADATA_KEY.test(key)) return undefined;
      throw new DataError(location, `chunk "${keyName(key)}" is missing from the store`);
    }
    stats.requests += 1;
    stats.bytes += bytes.byteLength;
    return bytes;
  };
  return {
    location,
    remote: isRemote(location),
    stats,
    get: async (key, context) => account(key, await source.get(key, context?.signal), context),
    getRange: async (key, range, context) => account(key, await source.getRange(key, range, context?.signal), context),
    stream: async (key, consume, context) => {
      if (context) context.key = keyName(key);
      const counted = (/** @type {AsyncIterable<Uint8Array>} */ parts) => {
        stats.requests += 1;
        return consume(guarded(parts, (bytes) => (stats.bytes += bytes)));
      };
      const result = await source.stream(key, counted, context?.signal);
      if (result === MISSING) throw new DataError(location, `chunk "${keyName(key)}" is missing from the store`);
      return /** @type {any} */ (result);
    },
    list: source.list,
  };
}

/**
 * A store in a local folder: a key is a path below it.
 * @param {string} root
 */
function folderSource(root) {
  /** @param {string} key */
  const file = (key) => path.join(root, ...key.split("/").filter(Boolean));
  /** @param {string} key @param {unknown} error */
  const unreadable = (key, error) => new DataError(root, `"${keyName(key)}" cannot be read (${describe(error)})`);
  /**
   * The open file of a key, or undefined where the store has none.
   * @param {string} key
   */
  const openKey = async (key) => {
    try {
      return await open(file(key), "r");
    } catch (error) {
      if (["ENOENT", "ENOTDIR"].includes(describe(error))) return undefined;
      throw unreadable(key, error);
    }
  };
  return {
    /** @param {string} key */
    async get(key) {
      const handle = await openKey(key);
      if (!handle) return undefined;
      try {
        const { size } = await handle.stat();
        const bytes = takeBuffer(size);
        for (let offset = 0; offset < size;) {
          const { bytesRead } = await handle.read(bytes, offset, size - offset, offset);
          if (bytesRead === 0) throw Object.assign(new Error("shorter than its size"), { code: "ETRUNCATED" });
          offset += bytesRead;
        }
        return bytes;
      } catch (error) {
        throw unreadable(key, error);
      } finally {
        await handle.close();
      }
    },
    /** @param {string} key @param {RangeQuery} range @param {AbortSignal} [_signal] */
    async getRange(key, range, _signal) {
      const handle = await openKey(key);
      if (!handle) return undefined;
      try {
        const { size } = await handle.stat();
        const [offset, length] =
          "suffixLength" in range ? [size - range.suffixLength, range.suffixLength] : [range.offset, range.length];
        if (offset < 0 || offset + length > size) {
          throw new DataError(
            root,
            `"${keyName(key)}" is ${size} bytes; bytes ${offset}..${offset + length} were asked for (truncated shard?)`,
          );
        }
        const bytes = new Uint8Array(length);
        await handle.read(bytes, 0, length, offset);
        return bytes;
      } finally {
        await handle.close();
      }
    },
    /**
     * @template T
     * @param {string} key
     * @param {(parts: AsyncIterable<Uint8Array>) => Promise<T>} consume
     * @returns {Promise<T | typeof MISSING>}
     */
    async stream(key, consume) {
      const handle = await openKey(key);
      if (!handle) return MISSING;
      const stream = handle.createReadStream({ highWaterMark: 1 << 20, autoClose: false });
      try {
        return await consume(stream);
      } catch (error) {
        throw error instanceof StreamBroken ? unreadable(key, error) : error;
      } finally {
        stream.destroy();
        await handle.close();
      }
    },
    /** @param {string} prefix */
    async list(prefix) {
      try {
        return await readdir(file(prefix));
      } catch {
        return [];
      }
    },
  };
}

/**
 * A store behind an http(s) URL: bounded concurrency, a time limit per request, and retries with
 * exponential backoff for what may pass (network errors, time-outs, 429, 5xx). 404 is an absent key;
 * any other status is an error naming it.
 * @param {string} base
 * @param {HttpOptions} options
 */
function httpSource(base, options) {
  const fromEnvironment = (/** @type {string} */ name) => {
    const value = Number(process.env[`TYPHOON_TILES_HTTP_${name}`]);
    return process.env[`TYPHOON_TILES_HTTP_${name}`] !== undefined && value >= 0 ? value : undefined;
  };
  const concurrency = options.concurrency ?? fromEnvironment("CONCURRENCY") ?? 8;
  const retries = options.retries ?? fromEnvironment("RETRIES") ?? 4;
  const timeoutMs = options.timeoutMs ?? fromEnvironment("TIMEOUT_MS") ?? 60_000;
  const backoffMs = options.backoffMs ?? fromEnvironment("BACKOFF_MS") ?? 500;
  // A query (an Azure SAS token, a signed-URL policy for the whole store) goes with every key.
  const parsed = new URL(base);
  const root = `${parsed.origin}${parsed.pathname.replace(/\/+$/, "")}`;
  const query = parsed.search;
  const slots = semaphore(concurrency);

  /**
   * @param {string} key
   * @param {Record<string, string>} headers
   * @param {AbortSignal} [signal]
   * @param {(parts: AsyncIterable<Uint8Array>) => Promise<any>} [consume] takes the body as a stream
   * @returns {Promise<{ status: number, bytes?: Uint8Array, consumed?: { value: any } }>}
   */
  async function once(key, headers, signal, consume) {
    const timeout = AbortSignal.timeout(timeoutMs);
    const response = await fetch(`${root}${key}${query}`, {
      headers,
      signal: signal ? AbortSignal.any([signal, timeout]) : timeout,
    });
    if (response.status !== 200 && response.status !== 206) {
      await response.body?.cancel();
      return { status: response.status };
    }
    if (!consume) return { status: response.status, bytes: await body(response) };
    // The body goes to the decoder as it arrives, each part dropped once decoded: a chunk's compressed bytes are
    // never held whole (three 128 MB ARCO-ERA5 chunks in flight held whole were most of a build's memory). A
    // connection lost midway fails the body's parts, and the request is retried with a fresh consumer.
    try {
      return { status: response.status, consumed: { value: await consume(bodyParts(response)) } };
    } catch (error) {
      // Bytes that stopped arriving are retried; the consumer's own failure (a corrupted chunk) is not the
      // network's: no retry.
      if (error instanceof StreamBroken) throw error;
      throw new NotRetried(error);
    } finally {
      await response.body?.cancel().catch(() => {});
    }
  }

  /**
   * @param {string} key
   * @param {Record<string, string>} headers
   * @param {AbortSignal} [signal]
   * @param {(parts: AsyncIterable<Uint8Array>) => Promise<any>} [consume]
   */
  async function request(key, headers, signal, consume) {
    const name = keyName(key);
    for (let attempt = 0; ; attempt++) {
      let problem;
      try {
        const reply = await slots.run(() => once(key, headers, signal, consume));
        if (reply.status === 404) return { status: 404 };
        if (reply.bytes || reply.consumed) return reply;
        if (reply.status !== 429 && reply.status < 500) {
          throw new DataError(base, `"${name}": the server answered HTTP ${reply.status}`);
        }
        problem = `HTTP ${reply.status}`;
      } catch (error) {
        if (error instanceof NotRetried) throw error.original;
        if (error instanceof DataError || signal?.aborted) throw error;
        problem =
          /** @type {{ name?: string }} */ (error)?.name === "TimeoutError"
            ? `no answer within ${timeoutMs / 1000} s`
            : describe(error);
      }
      if (attempt >= retries) {
        throw new DataError(base, `"${name}" could not be fetched after ${attempt + 1} tries (last: ${problem})`);
      }
      await new Promise((resolve) => setTimeout(resolve, backoffMs * 2 ** attempt));
    }
  }

  return {
    /** @param {string} key @param {AbortSignal} [signal] */
    async get(key, signal) {
      const reply = await request(key, {}, signal);
      return reply.bytes;
    },
    /** @param {string} key @param {RangeQuery} range @param {AbortSignal} [signal] */
    async getRange(key, range, signal) {
      const header =
        "suffixLength" in range
          ? `bytes=-${range.suffixLength}`
          : `bytes=${range.offset}-${range.offset + range.length - 1}`;
      const reply = await request(key, { Range: header }, signal);
      if (!reply.bytes || reply.status === 206) return reply.bytes;
      // A server that ignores Range (Python's http.server) sends the whole object: cut the range from it.
      const all = reply.bytes;
      return "suffixLength" in range
        ? all.subarray(all.length - range.suffixLength)
        : all.subarray(range.offset, range.offset + range.length);
    },
    /**
     * @param {string} key
     * @param {(parts: AsyncIterable<Uint8Array>) => Promise<any>} consume
     * @param {AbortSignal} [signal]
     */
    async stream(key, consume, signal) {
      const reply = await request(key, {}, signal, consume);
      return reply.consumed ? reply.consumed.value : MISSING;
    },
    async list() {
      return null;
    },
  };
}

/**
 * A response's body as it arrives, checked against its Content-Length (the store's stream marks its failures
 * StreamBroken).
 * @param {Response} response
 * @returns {AsyncIterable<Uint8Array>}
 */
async function* bodyParts(response) {
  const length = Number(response.headers.get("content-length"));
  const checked = length > 0 && !response.headers.get("content-encoding");
  let received = 0;
  if (response.body) {
    const iterator = /** @type {AsyncIterable<Uint8Array>} */ (/** @type {unknown} */ (response.body))[
      Symbol.asyncIterator
    ]();
    try {
      for (;;) {
        const step = await iterator.next();
        if (step.done) break;
        received += step.value.length;
        if (checked && received > length) throw new Error(`the body is longer than its Content-Length ${length}`);
        yield step.value;
      }
    } finally {
      // A consumer that stops early (a decoder needs no bytes past its frame) lets the rest of the body go.
      await iterator.return?.();
    }
  }
  if (checked && received !== length) {
    throw new Error(`the body ended after ${received} of ${length} bytes`);
  }
}

/** A consumer's error carried past the retry loop unchanged. */
class NotRetried extends Error {
  /** @param {unknown} original */
  constructor(original) {
    super("not retried");
    this.original = original;
  }
}

/**
 * A response's body; a large one of known length streamed into a pooled buffer (see buffer-pool.js).
 * @param {Response} response
 */
async function body(response) {
  const length = Number(response.headers.get("content-length"));
  if (!(length > 0) || !response.body || response.headers.get("content-encoding")) {
    return new Uint8Array(await response.arrayBuffer());
  }
  const bytes = takeBuffer(length);
  let offset = 0;
  for await (const part of bodyParts(response)) {
    bytes.set(part, offset);
    offset += part.length;
  }
  return bytes;
}

/**
 * At most `limit` tasks at a time; the rest wait in order.
 * @param {number} limit
 */
function semaphore(limit) {
  let running = 0;
  /** @type {(() => void)[]} */
  const waiting = [];
  return {
    /**
     * @template T
     * @param {() => Promise<T>} task
     * @returns {Promise<T>}
     */
    async run(task) {
      // A finishing task hands its slot straight to the next in line, so that none can jump the queue.
      if (running >= limit) await new Promise((resolve) => waiting.push(() => resolve(undefined)));
      else running += 1;
      try {
        return await task();
      } finally {
        const next = waiting.shift();
        if (next) next();
        else running -= 1;
      }
    },
  };
}

/** @param {unknown} error */
function describe(error) {
  // Duck-typed: errors from Node's own modules belong to another realm under Jest's VM, so instanceof fails.
  if (error && typeof error === "object") {
    const { code, message, cause } = /** @type {{ code?: string, message?: string, cause?: any }} */ (error);
    return code ?? cause?.code ?? cause?.message ?? message ?? String(error);
  }
  return String(error);
}
