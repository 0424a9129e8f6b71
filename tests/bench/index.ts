/**
 * Runs the benchmarks: every tests/bench/*.bench.ts in turn, each in its own Node process (so
 * one benchmark's JIT state and heap do not colour the next), or only those named on the
 * command line: `npm run bench -- spline` or `npx tsx tests/bench/index.ts spline.bench.ts`.
 * Node runs with --expose-gc so that measure() can start each measurement from a collected heap,
 * and with glibc told to keep freed memory (MALLOC_TRIM_THRESHOLD_, MALLOC_MMAP_THRESHOLD_,
 * MALLOC_TOP_PAD_, unless already set): by default glibc hands each freed typed-array buffer
 * back to the kernel and the next allocation faults its pages in again, which on these virtual
 * machines costs about 10 us a page and made a 48 kB allocation take 130 us, burying what is
 * measured under the VM's page faults; and glibc.malloc.hugetlb=1 backs big buffers (a million
 * points give a 48 MB result) with transparent huge pages, which this VM faults in some hundred
 * times faster. Browsers' allocators keep and reuse their memory likewise. These settings apply
 * to the baselines in the same process as well; run a bench file directly to see without them.
 */
import { spawnSync } from 'node:child_process';
import { readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const all = readdirSync(here)
  .filter((f) => f.endsWith('.bench.ts'))
  .sort();
const wanted = process.argv.slice(2);
const chosen =
  wanted.length === 0
    ? all
    : all.filter((f) => wanted.some((w) => f === w || f === `${w}.bench.ts` || f.startsWith(w)));
if (wanted.length > 0 && chosen.length === 0) {
  console.error(`no benchmark matches ${wanted.join(', ')}; there are: ${all.join(', ')}`);
  process.exit(1);
}
let failed = 0;
for (const file of chosen) {
  console.log(`\n=== ${file} ===`);
  const env = {
    MALLOC_TRIM_THRESHOLD_: String(2 ** 30),
    MALLOC_MMAP_THRESHOLD_: String(2 ** 25), // glibc's maximum (32 MB); larger buffers are mmapped anyway
    MALLOC_TOP_PAD_: String(2 ** 28),
    // Transparent huge pages for big malloc'd buffers: a 48 MB result faults in 24 pages, not 12,000.
    GLIBC_TUNABLES: 'glibc.malloc.hugetlb=1',
    ...process.env,
  };
  const r = spawnSync(process.execPath, ['--expose-gc', '--import', 'tsx', join(here, file)], {
    stdio: 'inherit',
    env,
  });
  if (r.status !== 0) {
    failed++;
    console.error(`${file} exited with ${r.status ?? r.signal}`);
  }
}
process.exit(failed ? 1 : 0);
