/**
 * Builds the npm package the way a user gets it: compile the library into a private staging
 * folder (never the shared dist/, so parallel test files cannot race), `npm pack` it there,
 * and install the tarball into an empty project. Used by the package and CLI tests.
 */
import { execFileSync } from 'node:child_process';
import { cpSync, mkdtempSync, mkdirSync, readFileSync, readdirSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { buildLib } from '../../scripts/build-lib.js';

export const ROOT = resolve(import.meta.dirname, '../..');

const run = (cmd: string, args: string[], cwd: string) =>
  execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

/** A `files` entry as the paths it names: `public/*.sty` is each .sty file in public/. */
function expand(entry: string): string[] {
  const star = entry.lastIndexOf('*');
  if (star < 0) return [entry];
  const dir = entry.slice(0, entry.lastIndexOf('/', star));
  const [before, after] = entry.slice(dir.length + 1).split('*');
  return readdirSync(join(ROOT, dir))
    .filter((name) => name.startsWith(before) && name.endsWith(after))
    .map((name) => `${dir}/${name}`);
}

/** Stages, packs and returns the path of `pspictures-<version>.tgz`. */
export function packTarball(): string {
  const stage = mkdtempSync(join(tmpdir(), 'pspictures-stage-'));
  buildLib(join(stage, 'dist'));
  const pkg = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
  delete pkg.devDependencies;
  delete pkg.scripts;
  writeFileSync(join(stage, 'package.json'), JSON.stringify(pkg, null, 2));
  // what package.json's files name besides the build, and the LICENSE npm always packs
  for (const f of [...(pkg.files as string[]).filter((f) => !f.startsWith('dist/')).flatMap(expand), 'LICENSE']) {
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
