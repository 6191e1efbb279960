// @ts-check
// The machine a benchmark ran on, as its report names it.
import os from "node:os";

/**
 * "CPU model, N cores[, M GiB], Node vX": what the reports record beside their figures.
 * @param {{ memory?: boolean }} [options] memory: also the machine's memory, GiB
 */
export function machineDescription({ memory = false } = {}) {
  const cpus = os.cpus();
  const parts = [cpus[0]?.model ?? "unknown CPU", `${cpus.length} cores`];
  if (memory) parts.push(`${(os.totalmem() / 2 ** 30).toFixed(0)} GiB`);
  parts.push(`Node ${process.version}`);
  return parts.join(", ");
}
