import { DataUsageError, TileDataError } from "../../../../lib/data/errors";
import type { VariableMeta } from "../../../../lib/data/manifestTypes";
import { decodeTile } from "../../../../lib/data/tileCodec";
import { TileDecoder, type DecodeReply, type DecodeRequest } from "../../../../lib/data/tileDecoder";
import { greyPng } from "../support/tileSet";

const URL_ = "https://example.test/speed/0/0/0_0.png";
const META: VariableMeta = {
  role: "speed",
  units: "m s-1",
  longName: "speed",
  bits: 16,
  missingCode: 65535,
  quantization: [{ offset: 1, scale: 0.5 }],
  maxError: 0.25,
  min: 1,
  max: 30000,
};
const SIZE = { width: 2, height: 1, depth: 2 };
const png = () => greyPng(new Uint16Array([0, 2, 4, 65535]), 2, 2, 16);

/**
 * A stand-in for the browser's Worker that runs decodeWorker.ts's protocol on
 * the calling thread, recording what was posted, so the pool's routing,
 * transfers and error mapping are tested in Node (which has no Web Workers).
 */
class FakeWorker {
  static started: FakeWorker[] = [];
  static failToStart = false;
  onmessage: ((event: { data: DecodeReply }) => void) | null = null;
  onerror: (() => void) | null = null;
  posted: DecodeRequest[] = [];
  terminated = false;
  constructor(readonly url: string) {
    FakeWorker.started.push(this);
  }
  postMessage(request: DecodeRequest, transfer: ArrayBuffer[]) {
    this.posted.push(request);
    expect(transfer).toEqual([request.bytes.buffer]);
    queueMicrotask(() => {
      if (FakeWorker.failToStart) return this.onerror?.();
      try {
        const values = decodeTile(request.bytes, request.variable, request.timeIndex, request.size, request.url);
        this.onmessage?.({ data: { id: request.id, values } });
      } catch (error) {
        const usage = (error as Error).name === "DataUsageError";
        this.onmessage?.({ data: { id: request.id, error: (error as Error).message, usage } });
      }
    });
  }
  terminate() {
    this.terminated = true;
  }
}

const realWorker = (globalThis as { Worker?: unknown }).Worker;
beforeEach(() => {
  FakeWorker.started = [];
  FakeWorker.failToStart = false;
  (globalThis as { Worker?: unknown }).Worker = FakeWorker;
});
afterAll(() => {
  (globalThis as { Worker?: unknown }).Worker = realWorker;
});

describe("TileDecoder", () => {
  test("without a worker script it decodes on the calling thread, with decodeTile's results and errors", async () => {
    const decoder = new TileDecoder({ workerSource: "" });
    expect(decoder.workerCount).toBe(0);
    const values = await decoder.decode(png(), META, 0, SIZE, URL_);
    expect(Array.from(values.subarray(0, 3))).toEqual([1, 2, 3]);
    expect(values[3]).toBeNaN();
    await expect(decoder.decode(new Uint8Array([1, 2, 3]), META, 0, SIZE, URL_)).rejects.toBeInstanceOf(TileDataError);
    expect(FakeWorker.started).toHaveLength(0);
  });

  test("the workers start with the first tile that needs one, and take tiles in turn", async () => {
    const decoder = new TileDecoder({
      workerSource: "self.onmessage = () => {};",
      workerCount: 2,
      workerMinimumBytes: 0,
    });
    expect(decoder.workerCount).toBe(0);
    const results = await Promise.all([1, 2, 3].map(() => decoder.decode(png(), META, 0, SIZE, URL_)));
    for (const values of results) expect(Array.from(values.subarray(0, 3))).toEqual([1, 2, 3]);
    expect(decoder.workerCount).toBe(2);
    expect(FakeWorker.started.map((worker) => worker.posted.length)).toEqual([2, 1]);
    decoder.destroy();
    expect(FakeWorker.started.every((worker) => worker.terminated)).toBe(true);
  });

  test("tiles smaller than workerMinimumBytes decode on the calling thread, and start no worker", async () => {
    const small = new TileDecoder({ workerSource: "x", workerCount: 1, workerMinimumBytes: 1 << 20 });
    const values = await small.decode(png(), META, 0, SIZE, URL_);
    expect(values[1]).toBe(2);
    expect(small.workerCount).toBe(0);
    expect(FakeWorker.started).toHaveLength(0);
    small.destroy();
  });

  test("a worker's error comes back as the same kind of error decodeTile throws, naming the tile", async () => {
    const decoder = new TileDecoder({ workerSource: "x", workerCount: 1, workerMinimumBytes: 0 });
    const corrupt = decoder.decode(new Uint8Array(64), META, 0, SIZE, URL_);
    await expect(corrupt).rejects.toBeInstanceOf(TileDataError);
    await expect(decoder.decode(new Uint8Array(64), META, 0, SIZE, URL_)).rejects.toThrow(URL_);
    await expect(decoder.decode(png(), META, 7, SIZE, URL_)).rejects.toBeInstanceOf(DataUsageError);
    decoder.destroy();
  });

  test("a worker that fails to start fails its tiles once, then the decoder works on the calling thread", async () => {
    FakeWorker.failToStart = true;
    const decoder = new TileDecoder({ workerSource: "x", workerCount: 1, workerMinimumBytes: 0 });
    await expect(decoder.decode(png(), META, 0, SIZE, URL_)).rejects.toBeInstanceOf(TileDataError);
    expect(decoder.workerCount).toBe(0);
    const values = await decoder.decode(png(), META, 0, SIZE, URL_);
    expect(values[2]).toBe(3);
  });

  test("destroy rejects decodes still in flight", async () => {
    const decoder = new TileDecoder({ workerSource: "x", workerCount: 1, workerMinimumBytes: 0 });
    const pending = decoder.decode(png(), META, 0, SIZE, URL_);
    decoder.destroy();
    await expect(pending).rejects.toThrow("TileDecoder destroyed");
  });
});
