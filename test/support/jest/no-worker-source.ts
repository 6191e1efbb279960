// Jest maps `worker-source:` imports here: Node has no Web Workers, so the
// library's TileDecoder decodes on the calling thread (it treats "" as no worker).
export default "";
