// Prints one closing line, "<project>: N passed, N failed", that CI reads.
// Written at process exit so that it comes after Jest's own summary.
const { writeSync } = require("node:fs");

class SummaryReporter {
  onRunComplete(contexts, results) {
    const names = [...contexts].map((context) => context.config.displayName?.name).filter(Boolean);
    const label = names.length === 1 ? `${names[0]}: ` : "";
    const skipped = results.numPendingTests + results.numTodoTests;
    const tail = skipped > 0 ? `, ${skipped} skipped` : "";
    const line = `\n${label}${results.numPassedTests} passed, ${results.numFailedTests} failed${tail}\n`;
    process.once("exit", () => writeSync(1, line));
  }
}
module.exports = SummaryReporter;
