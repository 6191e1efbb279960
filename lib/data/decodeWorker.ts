/**
 * The body of the tile-decoding Web Worker. rollup bundles this file (with
 * fast-png) into a standalone script that is inlined into the library as a
 * string (`worker-source:` imports, rollup.config.js), so no file is fetched
 * to start a worker. Requests and replies are the messages of tileDecoder.ts.
 */
import { decodeTile } from "./tileCodec";
import type { DecodeReply, DecodeRequest } from "./tileDecoder";

const scope = self as unknown as {
  onmessage: ((event: MessageEvent<DecodeRequest>) => void) | null;
  postMessage(message: DecodeReply, transfer?: Transferable[]): void;
};

scope.onmessage = (event) => {
  const { id, bytes, variable, timeIndex, size, url } = event.data;
  try {
    const values = decodeTile(bytes, variable, timeIndex, size, url);
    scope.postMessage({ id, values }, [values.buffer]);
  } catch (error) {
    scope.postMessage({ id, error: (error as Error).message, usage: (error as Error).name === "DataUsageError" });
  }
};
