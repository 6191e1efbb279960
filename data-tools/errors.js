// @ts-check
// The two kinds of failure the tool reports without a stack trace.

/** The command line is wrong: an unknown flag, a missing or impossible option value. Exit code 2. */
export class UsageError extends Error {
  /** @param {string} message */
  constructor(message) {
    super(message);
    this.name = "UsageError";
  }
}

/** The input data is wrong or unreadable. The message names the file (and variable) at fault. Exit code 1. */
export class DataError extends Error {
  /**
   * @param {string} file the file (or folder) at fault, as the user named it
   * @param {string} problem what is wrong with it
   * @param {{ cause?: unknown }} [options]
   */
  constructor(file, problem, options) {
    super(`${file}: ${problem}`, options);
    this.name = "DataError";
    this.file = file;
    this.problem = problem;
  }
}
