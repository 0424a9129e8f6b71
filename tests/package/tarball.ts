/**
 * Builds the npm package the way a user gets it: compile the library into a private staging
 * folder (never the shared dist/, so parallel test files cannot race), `npm pack` it there,
 * and install the tarball into an empty project. Used by the package and CLI tests.
 */
import { execFileSync } from 'node:child_process';
import { cpSync, mkdtempSync, mkdirSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

export const ROOT = resolve(import.meta.dirname, '../..');

const run = (cmd: string, args: string[], cwd: string) =>
  execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

/** Stages, packs and returns the path of `pspictures-<version>.tgz`. */
export function packTarball(): string {
  const stage = mkdtempSync(join(tmpdir(), 'pspictures-stage-'));
  run(
    process.execPath,
    [
      join(ROOT, 'node_modules/typescript/bin/tsc'),
      '-p',
      join(ROOT, 'tsconfig.build.json'),
      '--outDir',
      join(stage, 'dist/lib'),
    ],
    ROOT,
  );
  const pkg = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
  delete pkg.devDependencies;
  delete pkg.scripts;
  writeFileSync(join(stage, 'package.json'), JSON.stringify(pkg, null, 2));
  for (const f of ['README.md', 'LICENSE', 'public/pspictures.sty', 'public/spline.sty']) {
    if (existsSync(join(ROOT, f))) {
      mkdirSync(join(stage, f, '..'), { recursive: true });
      cpSync(join(ROOT, f), join(stage, f));
    }
  }
  const out = mkdtempSync(join(tmpdir(), 'pspictures-pack-'));
  const name = run('npm', ['pack', '--silent', '--pack-destination', out], stage).trim().split('\n').pop()!;
  return join(out, name);
}

/** Installs the tarball into a new empty ES-module project and returns its folder. */
export function installTarball(tarball: string): string {
  const dir = mkdtempSync(join(tmpdir(), 'pspictures-user-'));
  writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'user-project', private: true, type: 'module' }));
  run('npm', ['install', '--no-audit', '--no-fund', '--offline', tarball], dir);
  return dir;
}

export { run };
