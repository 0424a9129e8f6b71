/**
 * External programs for the real-renderer tests. Locally a test whose program is missing is
 * skipped; under CI=true it must fail instead (the brief's rule), so `requireTool` throws.
 */
import { spawnSync } from 'node:child_process';

export function hasTool(cmd: string): boolean {
  return spawnSync('sh', ['-c', `command -v ${cmd}`], { encoding: 'utf8' }).status === 0;
}

/** Whether to run a test needing `cmd`: true if present; false (skip) locally; throws under CI. */
export function requireTool(cmd: string): boolean {
  if (hasTool(cmd)) return true;
  if (process.env.CI === 'true') throw new Error(`${cmd} is not installed, and CI=true: this test must run`);
  return false;
}
