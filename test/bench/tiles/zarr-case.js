// @ts-check
// The Zarr row of bench:tiles: a store in ARCO-ERA5's layout (global 0.25°, 37 levels, 48 hours, one
// chunk per variable and hour) served over HTTP from this process, and a Hato crop of 24 hours built
// from its URL in a child process. The server's log says which chunks were read: only those of the
// 24 hours asked for, each once.
import { spawn } from "node:child_process";
import { rmSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { serveFolder } from "../../support/zarr-server.js";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const FIRST_HOUR = new Date(Date.UTC(2017, 7, 21));
const STORE_HOURS = 48;
/** The second day of the store: hours 24 … 47. */
const BUILD_TIME = "2017-08-22T00:00:00Z/2017-08-22T23:00:00Z";
const HATO_BBOX = "105,10,135,35";

/**
 * @param {string} workDir
 * @param {{ keep: boolean }} options
 */
export async function measureZarrCase(workDir, { keep }) {
  const folder = path.join(workDir, "arco");
  const store = path.join(folder, "arco-era5.zarr");
  console.log("bench:tiles: writing an ARCO-layout Zarr store (global 0.25°, 37 levels, 48 hours)");
  // Written by a child process, so that the process serving it stays as small as a real server's share of this
  // machine would be (the writer holds numcodecs' WebAssembly heap, 600 MB).
  const written = await runNode([
    path.join(HERE, "arco-store.js"),
    store,
    FIRST_HOUR.toISOString(),
    String(STORE_HOURS),
  ]);
  const { chunkBytes } = JSON.parse(written.trim().split("\n").pop() ?? "{}");
  const server = await serveFolder(folder);
  const out = path.join(workDir, "arco.tiles");
  try {
    console.log(`bench:tiles: building a Hato crop of 24 hours from ${server.url}/arco-era5.zarr`);
    const argv = [path.join(HERE, "measure-build.js"), `${server.url}/arco-era5.zarr`, "--out", out, "--force"];
    const measured = await runNode([...argv, "--bbox", HATO_BBOX, "--time", BUILD_TIME]);
    const { maxRssBytes, seconds } = JSON.parse(measured.trim().split("\n").pop() ?? "{}");
    const chunkReads = server.requests.filter((request) => /\/c\/\d+\/0\/0\/0$/.test(request.key));
    const hoursRead = chunkReads.map((request) => Number(request.key.split("/")[2]));
    const distinct = new Set(chunkReads.map((request) => request.key));
    const fetchedBytes = server.requests.reduce((sum, request) => sum + request.bytes, 0);
    return {
      case: "ARCO-ERA5 layout, Zarr v3 over HTTP",
      format: "zarr-v3 blosc-lz4",
      inputMB: fetchedBytes / 1e6,
      seconds,
      inputMBps: fetchedBytes / 1e6 / seconds,
      peakRssMB: maxRssBytes / 1e6,
      storeMB: chunkBytes / 1e6,
      requests: server.requests.length,
      chunksRead: chunkReads.length,
      chunksDistinct: distinct.size,
      chunksInStore: 3 * STORE_HOURS,
      chunksOutsideSelection: hoursRead.filter((hour) => hour < 24 || hour > 47).length,
    };
  } finally {
    await server.close();
    if (!keep) {
      rmSync(folder, { recursive: true, force: true });
      rmSync(out, { recursive: true, force: true });
    }
  }
}

/**
 * Runs a Node script in a child process without blocking this one (its HTTP server must answer); its stdout.
 * @param {string[]} args
 * @returns {Promise<string>}
 */
function runNode(args) {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, args, { stdio: ["ignore", "pipe", "pipe"] });
    let stdout = "";
    let stderr = "";
    child.stdout.on("data", (data) => (stdout += data));
    child.stderr.on("data", (data) => (stderr += data));
    child.on("close", (code) => {
      if (code !== 0) reject(new Error(`${path.basename(args[0])} failed (exit ${code}):\n${stderr}${stdout}`));
      else resolve(stdout);
    });
  });
}
