// @ts-check
// A local HTTP server for a Zarr store folder, for the reader's tests and bench:tiles: it logs every
// request (so a test can hold a build to the chunks it needs) and can be told to fail in the ways
// object stores do (a missing key, 5xx a few times, no answer, corrupted bytes, Range ignored).
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import path from "node:path";

/**
 * @typedef {{ status: number, times?: number } | { hang: true } | { corrupt: true } | { drop: true, times?: number }} Fault
 *   status: answer with it (the first `times` requests, else every one); hang: never answer; corrupt: flip
 *   bytes; drop: send half the body and close the connection (the first `times` requests, else every one)
 */

/**
 * Serves `root` on 127.0.0.1 at a free port.
 * @param {string} root the folder holding the store(s)
 * @param {{ honourRange?: boolean }} [options] honourRange false answers a Range request with the whole file (200)
 */
export async function serveFolder(root, { honourRange = true } = {}) {
  /** @type {{ key: string, range?: string, status: number, bytes: number }[]} */
  const requests = [];
  /** @type {Map<string, Fault>} */
  const faults = new Map();
  /** @type {Set<import("node:http").ServerResponse>} */
  const hanging = new Set();
  const server = createServer(async (request, response) => {
    const key = decodeURIComponent(new URL(request.url ?? "/", "http://localhost").pathname).replace(/^\/+/, "");
    const range = request.headers.range;
    const log = (/** @type {number} */ status, /** @type {number} */ bytes) =>
      requests.push({ key, range, status, bytes });
    const fault = faults.get(key);
    if (fault && "hang" in fault) {
      hanging.add(response);
      log(0, 0);
      return;
    }
    if (fault && "status" in fault && (fault.times === undefined || fault.times-- > 0)) {
      log(fault.status, 0);
      response.writeHead(fault.status).end();
      return;
    }
    const file = path.join(root, ...key.split("/"));
    if (
      !file.startsWith(root) ||
      !(await stat(file).then(
        (info) => info.isFile(),
        () => false,
      ))
    ) {
      log(404, 0);
      response.writeHead(404).end();
      return;
    }
    let body = await readFile(file);
    if (fault && "corrupt" in fault) {
      body = Buffer.from(body);
      for (let index = 0; index < body.length; index += 7) body[index] ^= 0x5a;
    }
    const match = honourRange && range ? /^bytes=(\d*)-(\d*)$/.exec(range) : null;
    if (match) {
      const [first, last] =
        match[1] === ""
          ? [body.length - Number(match[2]), body.length - 1]
          : [Number(match[1]), match[2] === "" ? body.length - 1 : Number(match[2])];
      const part = body.subarray(first, last + 1);
      log(206, part.length);
      response.writeHead(206, {
        "Content-Range": `bytes ${first}-${last}/${body.length}`,
        "Content-Length": part.length,
      });
      response.end(part);
      return;
    }
    if (fault && "drop" in fault && (fault.times === undefined || fault.times-- > 0)) {
      log(200, Math.floor(body.length / 2));
      response.writeHead(200, { "Content-Length": body.length });
      response.write(body.subarray(0, Math.floor(body.length / 2)), () => response.destroy());
      return;
    }
    log(200, body.length);
    response.writeHead(200, { "Content-Length": body.length });
    response.end(body);
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(undefined)));
  const address = /** @type {import("node:net").AddressInfo} */ (server.address());
  return {
    url: `http://127.0.0.1:${address.port}`,
    requests,
    faults,
    async close() {
      for (const response of hanging) response.destroy();
      server.closeAllConnections();
      await new Promise((resolve) => server.close(() => resolve(undefined)));
    },
  };
}
