import { startServer } from "../../../examples/server.js";

let server: Awaited<ReturnType<typeof startServer>>;
beforeAll(async () => {
  server = await startServer();
});
afterAll(async () => {
  await server.close();
});

describe("examples/server.js", () => {
  test("serves CSS as text/css, or Cesium's widget CSS is ignored and the canvas stays 300×150", async () => {
    const response = await fetch(`${server.url}/node_modules/cesium/Build/Cesium/Widgets/widgets.css`);
    expect(response.status).toBe(200);
    expect(response.headers.get("content-type")).toBe("text/css; charset=utf-8");
  });

  test("serves JavaScript modules with a JavaScript MIME type", async () => {
    const response = await fetch(`${server.url}/examples/server.js`);
    expect(response.headers.get("content-type")).toBe("text/javascript; charset=utf-8");
  });

  test("answers 404 for a missing file", async () => {
    const response = await fetch(`${server.url}/no/such/file.txt`);
    expect(response.status).toBe(404);
  });

  test("refuses paths that leave the served root through encoded slashes", async () => {
    const response = await fetch(`${server.url}/..%2f..%2f..%2f..%2fetc%2fpasswd`);
    expect(response.status).toBe(403);
  });
});

test("onRequest takes over the requests it answers; the rest are served as files", async () => {
  const own = await startServer({
    onRequest(request, response) {
      if (!request.url?.startsWith("/answered-here")) return false;
      response.writeHead(418).end("mine");
      return true;
    },
  });
  try {
    const taken = await fetch(`${own.url}/answered-here/examples/server.js`);
    expect([taken.status, await taken.text()]).toEqual([418, "mine"]);
    const served = await fetch(`${own.url}/examples/server.js`);
    expect(served.status).toBe(200);
  } finally {
    await own.close();
  }
});
