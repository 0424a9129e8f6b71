// Builds the npm package's code: the ES modules and their types into OUT/lib (the CLI among
// them), and the same library as CommonJS into OUT/cjs, marked CommonJS by a package.json of
// its own so that Node and TypeScript both read its .js and .d.ts as CommonJS.
//   npx tsx scripts/build-lib.ts [OUT]      (OUT defaults to dist)
import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(import.meta.dirname, '..');

/** Compiles both builds into `out` (an absolute path); throws with tsc's report on a type error. */
export function buildLib(out: string): void {
  const tsc = join(ROOT, 'node_modules/typescript/bin/tsc');
  for (const [config, dir] of [
    ['tsconfig.build.json', 'lib'],
    ['tsconfig.cjs.json', 'cjs'],
  ]) {
    execFileSync(process.execPath, [tsc, '-p', join(ROOT, config), '--outDir', join(out, dir)], {
      cwd: ROOT,
      stdio: ['ignore', 'pipe', 'pipe'],
    });
  }
  writeFileSync(join(out, 'cjs/package.json'), '{ "type": "commonjs" }\n');
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  buildLib(resolve(ROOT, process.argv[2] ?? 'dist'));
}
