// `npm start` on a clone: builds the library, makes the sample if it is missing, serves the examples and prints
// the URL, from which the demo, the embed page and the UMD build load.
import { spawn } from "node:child_process";
import { REPO_ROOT } from "../../support/server.js";

test("npm start builds, serves the examples on localhost and prints their URL", async () => {
  // PORT=0: a free port, so the test never collides with a server already running.
  const child = spawn(process.execPath, ["examples/start.js"], {
    cwd: REPO_ROOT,
    env: { ...process.env, PORT: "0" },
    stdio: ["ignore", "pipe", "pipe"],
  });
  try {
    let output = "";
    // However long the build takes here: a start that hangs is ended by jest's test timeout.
    const url = await new Promise((resolve, reject) => {
      const read = (chunk) => {
        output += chunk;
        const match = output.match(/cesium-typhoon examples: (http:\/\/127\.0\.0\.1:\d+\/examples\/)/);
        if (match) resolve(match[1]);
      };
      child.stdout.on("data", read);
      child.stderr.on("data", read);
      child.once("exit", (code) => reject(new Error(`npm start exited with ${code}; output:\n${output}`)));
    });
    expect(output).toMatch(/start: building the library/);
    for (const page of ["", "embed.html", "../dist/cesium-typhoon.umd.js", "data/tiles/manifest.json"]) {
      const response = await fetch(new URL(page, url));
      expect([page, response.status]).toEqual([page, 200]);
    }
    const index = await (await fetch(url)).text();
    expect(index).toMatch(/<script src="\/dist\/cesium-typhoon\.umd\.js"><\/script>/);
  } finally {
    child.kill("SIGTERM");
  }
});
