/** The library's version, replaced from package.json at build time. */
export const VERSION: string = "__VERSION__";
