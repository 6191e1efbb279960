// Serves dist/ on http://127.0.0.1:8080 (or $PORT). Any static server works, as long as it sends real MIME
// types: Cesium's widgets.css served as text/plain is ignored by the browser and the globe's canvas stays 300×150.
import { createReadStream, promises as fs } from "node:fs";
import http from "node:http";
import path from "node:path";

const root = path.resolve("dist");
const port = Number(process.env.PORT ?? 8080);
const types = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".map": "application/json; charset=utf-8",
  ".png": "image/png",
  ".jpg": "image/jpeg",
  ".svg": "image/svg+xml",
  ".wasm": "application/wasm",
  ".xml": "application/xml",
};

http
  .createServer(async (request, response) => {
    const { pathname } = new URL(request.url ?? "/", "http://localhost");
    let file = path.join(root, path.normalize(decodeURIComponent(pathname)));
    if (file !== root && !file.startsWith(root + path.sep)) return response.writeHead(403).end();
    if ((await fs.stat(file).catch(() => undefined))?.isDirectory()) file = path.join(file, "index.html");
    if (!(await fs.stat(file).catch(() => undefined))?.isFile()) return response.writeHead(404).end();
    response.writeHead(200, { "content-type": types[path.extname(file)] ?? "application/octet-stream" });
    createReadStream(file).pipe(response);
  })
  .listen(port, "127.0.0.1", () => console.log(`http://127.0.0.1:${port}/`));
