/**
 * Tile decoding off the main thread, where that is cheaper.
 *
 * Measured in headless Chromium on this project's machine: a 187 KB tile of
 * the sample (101 × 81 columns × 14 levels, 16-bit) inflates and dequantizes
 * in about 9 ms, in one task; starting the worker pool costs about 100 ms,
 * once. So tiles are decoded on the calling thread up to `workerMinimumBytes`
 * (default 256 KiB, about 12 ms: most of a 60 Hz frame), and larger ones — a
 * full 256 × 256-column tile of many levels is megabytes, hundreds of ms — in
 * a small pool of Web Workers, started on first need. Without Worker support
 * (Node, tests, a CSP that forbids blob: workers) everything is decoded on the
 * calling thread.
 */
import { DataUsageError, TileDataError } from "./errors";
import type { VariableMeta } from "./manifestTypes";
import { decodeTile, type TileSize } from "./tileCodec";

/** What the page sends a worker. `bytes` is transferred. */
export interface DecodeRequest {
  readonly id: number;
  readonly bytes: Uint8Array;
  readonly variable: VariableMeta;
  readonly timeIndex: number;
  readonly size: TileSize;
  readonly url: string;
}

/** What a worker answers: the values (transferred), or the error's message. */
export type DecodeReply =
  | { readonly id: number; readonly values: Float32Array }
  | { readonly id: number; readonly error: string; readonly usage: boolean };

/** Options of {@link TileDecoder}. */
export interface TileDecoderOptions {
  /** The worker script's text (the bundled decodeWorker.ts); empty: no workers. */
  readonly workerSource: string;
  /** Workers in the pool. Default: hardwareConcurrency − 1, between 1 and 4. 0 decodes on the calling thread. */
  readonly workerCount?: number;
  /** PNGs smaller than this are decoded on the calling thread. Default 256 KiB. */
  readonly workerMinimumBytes?: number;
}

interface Pending {
  readonly url: string;
  resolve(values: Float32Array): void;
  reject(error: Error): void;
}

/** Decodes tile PNGs (see tileCodec.ts), in workers where the environment allows. */
export class TileDecoder {
  private readonly workers: Worker[] = [];
  private readonly pending = new Map<number, Pending>();
  private readonly workerMinimumBytes: number;
  private nextId = 1;
  private nextWorker = 0;
  private workerUrl: string | undefined;
  /** Workers still to start (on the first tile that needs one); 0 once started, failed or destroyed. */
  private workersToStart: number;

  constructor(private readonly options: TileDecoderOptions) {
    this.workerMinimumBytes = options.workerMinimumBytes ?? 256 * 1024;
    const count = options.workerCount ?? defaultWorkerCount();
    this.workersToStart = count > 0 && options.workerSource !== "" && canStartWorkers() ? count : 0;
  }

  private startWorkers(): void {
    const count = this.workersToStart;
    this.workersToStart = 0;
    if (count > 0) {
      this.workerUrl = URL.createObjectURL(new Blob([this.options.workerSource], { type: "text/javascript" }));
      for (let i = 0; i < count; i++) {
        const worker = new Worker(this.workerUrl);
        worker.onmessage = (event: MessageEvent<DecodeReply>) => this.settle(event.data);
        // A worker that cannot start (a CSP without blob: workers) fails its tiles once; the loader's retry
        // then decodes them on the calling thread.
        worker.onerror = () => this.stopWorkers("the decoding worker failed to start or crashed");
        this.workers.push(worker);
      }
    }
  }

  /** Workers started and running (0 before the first large tile, or when every tile is decoded on the calling thread). */
  get workerCount(): number {
    return this.workers.length;
  }

  /**
   * Decodes one tile, with the errors of {@link decodeTile}. `bytes` is transferred to a worker
   * (and unusable afterwards) when a worker decodes it.
   */
  decode(
    bytes: Uint8Array,
    variable: VariableMeta,
    timeIndex: number,
    size: TileSize,
    url: string,
  ): Promise<Float32Array> {
    if (bytes.byteLength >= this.workerMinimumBytes && this.workersToStart > 0) this.startWorkers();
    if (this.workers.length === 0 || bytes.byteLength < this.workerMinimumBytes) {
      try {
        return Promise.resolve(decodeTile(bytes, variable, timeIndex, size, url));
      } catch (error) {
        return Promise.reject(error);
      }
    }
    const id = this.nextId++;
    const worker = this.workers[this.nextWorker];
    this.nextWorker = (this.nextWorker + 1) % this.workers.length;
    return new Promise<Float32Array>((resolve, reject) => {
      this.pending.set(id, { url, resolve, reject });
      const request: DecodeRequest = { id, bytes, variable, timeIndex, size, url };
      worker.postMessage(request, [bytes.buffer]);
    });
  }

  /** Ends the workers; decodes still in flight reject. */
  destroy(): void {
    this.stopWorkers("TileDecoder destroyed");
  }

  private stopWorkers(reason: string): void {
    this.workersToStart = 0;
    for (const worker of this.workers) worker.terminate();
    this.workers.length = 0;
    if (this.workerUrl !== undefined) URL.revokeObjectURL(this.workerUrl);
    this.workerUrl = undefined;
    for (const pending of this.pending.values())
      pending.reject(new TileDataError(`${pending.url}: ${reason}`, pending.url));
    this.pending.clear();
  }

  private settle(reply: DecodeReply): void {
    const pending = this.pending.get(reply.id);
    if (pending === undefined) return;
    this.pending.delete(reply.id);
    if ("values" in reply) pending.resolve(reply.values);
    else pending.reject(reply.usage ? new DataUsageError(reply.error) : new TileDataError(reply.error, pending.url));
  }
}

function canStartWorkers(): boolean {
  return typeof Worker === "function" && typeof Blob === "function" && typeof URL.createObjectURL === "function";
}

function defaultWorkerCount(): number {
  const cores = typeof navigator !== "undefined" ? (navigator.hardwareConcurrency ?? 2) : 2;
  return Math.min(4, Math.max(1, cores - 1));
}
