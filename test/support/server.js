// @ts-check
// The tests' server: the examples' static server over the repository (examples/server.js, which `npm start` runs
// for users), plus requests a test holds open. A tile that "hangs" is held here, unanswered, until the page gives
// up on it (its own timeout aborts the request) or the test releases it; every other request is served at once.
// Tests and benchmarks take the server from here, never from examples/.
import { REPO_ROOT, startServer } from "../../examples/server.js";

export { REPO_ROOT };

/**
 * Starts the server on a free port of 127.0.0.1 (`root`: the folder served, default the repository).
 * @param {{ root?: string }} [options]
 */
export async function startTestServer({ root } = {}) {
  /** @type {((pathname: string) => boolean)[]} */
  const holds = [];
  /** @type {Set<import("node:http").ServerResponse>} */
  const open = new Set();
  /** @type {string[]} */
  const heldPaths = [];
  const server = await startServer({
    root,
    onRequest(request, response) {
      const { pathname } = new URL(request.url ?? "/", "http://localhost");
      if (!holds.some((matches) => matches(pathname))) return false;
      heldPaths.push(pathname);
      open.add(response);
      response.on("close", () => open.delete(response));
      return true;
    },
  });
  const release = () => {
    holds.length = 0;
    for (const response of open) response.destroy();
    open.clear();
  };
  return {
    url: server.url,
    port: server.port,
    /**
     * Holds every later request whose URL path matches, unanswered, until the client aborts it or `release()`.
     * @param {RegExp} pattern
     */
    hold(pattern) {
      holds.push((pathname) => pattern.test(pathname));
    },
    /** The URL paths held so far, in order; one the client has since aborted stays in the list. */
    held: () => [...heldPaths],
    /** Drops every held request (the client sees the connection close) and holds no more. */
    release,
    /** Releases what is held, then stops the server. */
    async close() {
      release();
      await server.close();
    },
  };
}
