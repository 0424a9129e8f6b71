/**
 * Runs the benchmarks: every tests/bench/*.bench.ts in turn, each in its own Node process (so
 * one benchmark's JIT state and heap do not colour the next), or only those named on the
 * command line: `npm run bench -- spline` or `npx tsx tests/bench/index.ts spline.bench.ts`.
 *
 * Each benchmark runs in a plain `node` process with default settings, what a user gets: no
 * V8 flags (no --expose-gc, so no forced collections between samples) and no allocator
 * variables (any MALLOC_* or GLIBC_TUNABLES in the caller's environment are removed).
 *
 * `--tuned` runs each benchmark a second time, after the plain run and labelled as tuned, with
 * glibc told to keep freed memory and to back big buffers with transparent huge pages. It shows
 * how much of a figure is the allocator's and the kernel's (see docs/performance.md); it is
 * never the figure to quote.
 *
 * `--cpu` makes the samples read the process's CPU time instead of the wall clock (for a busy
 * machine, where other processes' load would inflate wall-clock samples); tables say which.
 */
import { spawnSync } from 'node:child_process';
import { readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { CLOCK_VARIABLE, GLIBC_TUNABLES, plainEnvironment, TUNED_VARIABLE } from './measure.js';

/** glibc settings for the labelled tuned run only: keep freed memory, huge pages for big buffers. */
const TUNED_ALLOCATOR: Record<string, string> = {
  MALLOC_TRIM_THRESHOLD_: String(2 ** 30),
  MALLOC_MMAP_THRESHOLD_: String(2 ** 25),
  MALLOC_TOP_PAD_: String(2 ** 28),
  [GLIBC_TUNABLES]: 'glibc.malloc.hugetlb=1',
};

function run(file: string, env: NodeJS.ProcessEnv): boolean {
  const r = spawnSync(process.execPath, ['--import', 'tsx', join(here, file)], { stdio: 'inherit', env });
  if (r.status === 0) return true;
  console.error(`${file} exited with ${r.status ?? r.signal}`);
  return false;
}

const here = dirname(fileURLToPath(import.meta.url));
{
  const all = readdirSync(here)
    .filter((f) => f.endsWith('.bench.ts'))
    .sort();
  const args = process.argv.slice(2);
  const tuned = args.includes('--tuned');
  const cpu = args.includes('--cpu');
  const wanted = args.filter((a) => a !== '--tuned' && a !== '--cpu');
  const unknown = wanted.filter((a) => a.startsWith('-'));
  if (unknown.length > 0) {
    console.error(`unknown option ${unknown.join(', ')}; usage: npm run bench -- [--tuned] [--cpu] [name ...]`);
    process.exit(2);
  }
  const chosen =
    wanted.length === 0
      ? all
      : all.filter((f) => wanted.some((w) => f === w || f === `${w}.bench.ts` || f.startsWith(w)));
  if (wanted.length > 0 && chosen.length === 0) {
    console.error(`no benchmark matches ${wanted.join(', ')}; there are: ${all.join(', ')}`);
    process.exit(1);
  }
  let failed = 0;
  const plain = plainEnvironment();
  if (cpu) plain[CLOCK_VARIABLE] = 'cpu';
  for (const file of chosen) {
    console.log(`\n=== ${file} (plain node process, default settings) ===`);
    if (!run(file, plain)) failed++;
    if (tuned) {
      console.log(`\n=== ${file} (TUNED allocator: glibc keeps freed memory, huge pages; not what users get) ===`);
      if (!run(file, { ...plain, ...TUNED_ALLOCATOR, [TUNED_VARIABLE]: '1' })) failed++;
    }
  }
  process.exit(failed ? 1 : 0);
}
