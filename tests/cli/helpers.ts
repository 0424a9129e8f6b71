// The CLI as the tests run it: compiled once per test file into a private folder (never the
// shared dist/), with the package.json beside it for --version, and spawned with node.
import { spawnSync } from 'node:child_process';
import { chmodSync, copyFileSync, existsSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

export const ROOT = resolve(import.meta.dirname, '../..');

/** Compiles the library and the CLI into a new folder and returns the path of cli.js. */
export function compileCli(): string {
  const stage = mkdtempSync(join(tmpdir(), 'pspictures-cli-'));
  chmodSync(stage, 0o755); // readable by the unprivileged user of runCliUnprivileged
  // tsc emits even when some other file has a type error; the CLI's own files must be there.
  spawnSync(
    process.execPath,
    [
      join(ROOT, 'node_modules/typescript/bin/tsc'),
      '-p',
      join(ROOT, 'tsconfig.build.json'),
      '--outDir',
      join(stage, 'dist/lib'),
    ],
    { cwd: ROOT, encoding: 'utf8' },
  );
  copyFileSync(join(ROOT, 'package.json'), join(stage, 'package.json'));
  const cli = join(stage, 'dist/lib/cli.js');
  if (!existsSync(cli)) throw new Error('the CLI did not compile');
  return cli;
}

/** Runs `pspictures ARGS` in `cwd` with `input` on standard input. */
export function runCli(cli: string, cwd: string, args: string[], input?: string) {
  const r = spawnSync(process.execPath, [cli, ...args], { cwd, encoding: 'utf8', input });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** Runs a bash command line in `cwd` with `$CLI` set to `node cli.js`. */
export function runShell(cli: string, cwd: string, script: string) {
  const r = spawnSync('bash', ['-c', script], {
    cwd,
    encoding: 'utf8',
    env: { ...process.env, CLI: `"${process.execPath}" "${cli}"` },
  });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** Whether the tests run as root, whom file permissions do not stop. */
export const IS_ROOT = process.getuid?.() === 0;

/**
 * Runs `pspictures ARGS` as a user whom permissions stop: as root (CI), through `setpriv` as
 * nobody; otherwise as the user running the tests. `cwd` must be open to that user.
 */
export function runCliUnprivileged(cli: string, cwd: string, args: string[]) {
  const command = IS_ROOT
    ? ['setpriv', ['--reuid=65534', '--regid=65534', '--clear-groups', process.execPath, cli, ...args]]
    : [process.execPath, [cli, ...args]];
  const r = spawnSync(command[0] as string, command[1] as string[], { cwd, encoding: 'utf8' });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}
