// @ts-check
// The worker thread that owns h5wasm for one NetCDF4 file (see netcdf4.js).
// Messages in: { op: "open", path } once, then { op: "read", id, variable, start, count }.
// Messages out: { id, ok: true, value } or { id, ok: false, problem, isData }.
import { parentPort } from "node:worker_threads";
import { DataError } from "../errors.js";

// HDF5 prints its diagnostic stack (and h5wasm its warnings) for every corrupted file; the tool
// reports the problem in one line instead. Silenced before h5wasm loads, as it binds the console then.
for (const method of /** @type {const} */ (["log", "info", "warn", "error", "debug"]))
  console[method] = () => undefined;
const { openNetCDF4InThisThread } = await import("./netcdf4-hdf5.js");

if (!parentPort) throw new Error("netcdf4-worker.js runs as a worker thread");
const port = parentPort;
/** @type {import("./types.js").RawFile | undefined} */
let file;

port.on("message", async (/** @type {any} */ message) => {
  try {
    if (message.op === "open") {
      file = await openNetCDF4InThisThread(message.path);
      const { path, format, dimensions, globalAttributes, variables } = file;
      port.postMessage({ id: message.id, ok: true, value: { path, format, dimensions, globalAttributes, variables } });
    } else if (message.op === "read" && file) {
      const values = await file.readSlab(message.variable, message.start, message.count);
      port.postMessage({ id: message.id, ok: true, value: values }, [/** @type {ArrayBuffer} */ (values.buffer)]);
    }
  } catch (error) {
    const isData = error instanceof DataError;
    const problem = isData ? error.problem : error instanceof Error ? error.message : String(error);
    port.postMessage({ id: message.id, ok: false, problem, isData });
  }
});
