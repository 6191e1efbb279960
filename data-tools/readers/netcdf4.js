// @ts-check
// NetCDF4 (HDF5) files, read through h5wasm in a worker thread. HDF5 loops
// forever on some corrupted files (seen by the fuzz test: a zeroed block in a
// DIMENSION_LIST reference), and synchronous WebAssembly cannot be interrupted;
// a worker can be terminated. So every HDF5 call has a time limit, and a file
// that exceeds it is reported as corrupted instead of hanging the tool.
import { Worker } from "node:worker_threads";
import { DataError } from "../errors.js";
import { ARRAY_TYPES } from "./array-types.js";

/**
 * Time for HDF5 to read a file's metadata, ms: ERA5 files take milliseconds.
 * `TYPHOON_TILES_HDF5_TIME_LIMIT_MS` changes it (the fuzz test shortens it).
 */
function metadataTimeLimitMs() {
  return Number(process.env.TYPHOON_TILES_HDF5_TIME_LIMIT_MS) || 30_000;
}
/** Reads get this long plus one second per 4 MB requested (zlib inflates at well over 4 MB/s). */
const READ_BASE_TIME_LIMIT_MS = 30_000;
const READ_BYTES_PER_SECOND = 4e6;

/**
 * Opens a NetCDF4 (HDF5) file in its own worker thread; `close()` ends the worker.
 * @param {string} path
 * @returns {Promise<import("./types.js").RawFile>}
 */
export async function openNetCDF4(path) {
  const worker = new Worker(new URL("./netcdf4-worker.js", import.meta.url));
  const calls = workerCalls(worker, path);
  try {
    const description = await calls.send({ op: "open", path }, metadataTimeLimitMs(), "read its metadata");
    return {
      ...description,
      readSlab: async (variable, start, count) => {
        const bytes = count.reduce((a, b) => a * b, 1) * (ARRAY_TYPES[variable.type]?.BYTES_PER_ELEMENT ?? 8);
        const limitMs = READ_BASE_TIME_LIMIT_MS + (1000 * bytes) / READ_BYTES_PER_SECOND;
        return calls.send({ op: "read", variable, start, count }, limitMs, `read variable "${variable.name}"`);
      },
      close: async () => {
        await worker.terminate();
      },
    };
  } catch (error) {
    await worker.terminate();
    throw error;
  }
}

/**
 * Request/response over the worker's port, each request with a time limit.
 * @param {Worker} worker
 * @param {string} path
 */
function workerCalls(worker, path) {
  /** @type {Map<number, { resolve: (value: any) => void, reject: (error: Error) => void }>} */
  const pending = new Map();
  let nextId = 1;
  const failAll = (/** @type {Error} */ error) => {
    for (const call of pending.values()) call.reject(error);
    pending.clear();
  };
  worker.on("message", (/** @type {any} */ reply) => {
    const call = pending.get(reply.id);
    if (!call) return;
    pending.delete(reply.id);
    if (reply.ok) call.resolve(reply.value);
    else call.reject(reply.isData ? new DataError(path, reply.problem) : new Error(reply.problem));
  });
  worker.on("error", (error) => failAll(error));
  worker.on("exit", () => failAll(new DataError(path, "the NetCDF4 reader stopped")));
  return {
    /**
     * @param {object} message
     * @param {number} limitMs
     * @param {string} what for the time-out message
     * @returns {Promise<any>}
     */
    send(message, limitMs, what) {
      const id = nextId++;
      return new Promise((resolve, reject) => {
        const timer = setTimeout(() => {
          pending.delete(id);
          reject(
            new DataError(
              path,
              `HDF5 did not ${what} within ${Math.round(limitMs / 1000)} s; the file is probably corrupted`,
            ),
          );
          void worker.terminate();
        }, limitMs);
        pending.set(id, {
          resolve: (value) => (clearTimeout(timer), resolve(value)),
          reject: (error) => (clearTimeout(timer), reject(error)),
        });
        worker.postMessage({ id, ...message });
      });
    },
  };
}
