// @ts-check
// A small static file server for the examples (`npm start`), which the tests serve through too
// (test/support/server.js). It serves the repository root read-only on localhost, with real MIME types:
// Cesium's widgets.css is ignored by the browser when served as text/plain,
// and the canvas then stays 300×150.
import { createReadStream, promises as fs } from "node:fs";
import http from "node:http";
import path from "node:path";
import { fileURLToPath } from "node:url";

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

const MIME_TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".cjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".map": "application/json; charset=utf-8",
  ".png": "image/png",
  ".jpg": "image/jpeg",
  ".jpeg": "image/jpeg",
  ".gif": "image/gif",
  ".svg": "image/svg+xml",
  ".wasm": "application/wasm",
  ".glb": "model/gltf-binary",
  ".gltf": "model/gltf+json",
  ".xml": "application/xml",
  ".txt": "text/plain; charset=utf-8",
  ".md": "text/markdown; charset=utf-8",
  ".nc": "application/x-netcdf",
};

/**
 * Starts a server on 127.0.0.1. Port 0 picks a free port.
 * `onRequest` sees each request first and returns true for one it takes over (answers or holds open) itself.
 * @param {{ root?: string, port?: number, quiet?: boolean,
 *   onRequest?: (request: http.IncomingMessage, response: http.ServerResponse) => boolean }} [options]
 * @returns {Promise<{ url: string, port: number, close: () => Promise<void> }>}
 */
export async function startServer({ root = REPO_ROOT, port = 0, quiet = true, onRequest } = {}) {
  const rootResolved = path.resolve(root);
  const server = http.createServer(async (request, response) => {
    if (onRequest?.(request, response)) return;
    try {
      const url = new URL(request.url ?? "/", "http://localhost");
      let filePath = path.normalize(path.join(rootResolved, decodeURIComponent(url.pathname)));
      if (filePath !== rootResolved && !filePath.startsWith(rootResolved + path.sep)) {
        response.writeHead(403).end("forbidden");
        return;
      }
      let stat = await fs.stat(filePath).catch(() => undefined);
      if (stat?.isDirectory()) {
        filePath = path.join(filePath, "index.html");
        stat = await fs.stat(filePath).catch(() => undefined);
      }
      if (!stat?.isFile()) {
        if (!quiet) console.warn(`404 ${url.pathname}`);
        response.writeHead(404, { "content-type": "text/plain" }).end(`not found: ${url.pathname}`);
        return;
      }
      const type = MIME_TYPES[/** @type {keyof MIME_TYPES} */ (path.extname(filePath).toLowerCase())];
      response.writeHead(200, {
        "content-type": type ?? "application/octet-stream",
        "content-length": stat.size,
        "cache-control": "no-cache",
      });
      if (request.method === "HEAD") response.end();
      else createReadStream(filePath).pipe(response);
    } catch (error) {
      response.writeHead(500).end(String(error));
    }
  });
  await new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(port, "127.0.0.1", () => resolve(undefined));
  });
  const address = server.address();
  const actualPort = typeof address === "object" && address ? address.port : port;
  return {
    url: `http://127.0.0.1:${actualPort}`,
    port: actualPort,
    close: () => new Promise((resolve) => server.close(() => resolve())),
  };
}
