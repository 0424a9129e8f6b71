/**
 * Shared benchmark helpers: warm up, time repeated samples, take medians, compare with a
 * baseline measured in the same process, print a small table. Benchmarks never assert times.
 */

export interface MeasureOptions {
  /** Timed samples; the median is reported. Default 11. */
  samples?: number;
  /** Minimum milliseconds per sample: a sample repeats the function that long. Default 20. */
  minSampleMs?: number;
  /** Milliseconds of warm-up (untimed calls) before sampling, so the JIT has settled. Default 150. */
  warmupMs?: number;
  /**
   * The clock a sample reads: `wall` (performance.now()) or `cpu` (the process's user and
   * system time, process.cpuUsage(), which other processes on a busy machine do not inflate;
   * page faults count, as system time). Default: `cpu` when the runner was given `--cpu`
   * (it sets PSPICTURES_BENCH_CLOCK), else `wall`.
   */
  clock?: 'wall' | 'cpu';
}

export interface Measurement {
  /** Median time of one call, in nanoseconds. */
  medianNs: number;
  /** Fastest and slowest sample (per call), in nanoseconds. */
  minNs: number;
  maxNs: number;
  /** Calls per sample and number of samples. */
  callsPerSample: number;
  samples: number;
}

/** Set by `npm run bench -- --cpu` (index.ts): measure() then reads the CPU clock by default. */
export const CLOCK_VARIABLE = 'PSPICTURES_BENCH_CLOCK';

function defaultClock(): 'wall' | 'cpu' {
  return process.env[CLOCK_VARIABLE] === 'cpu' ? 'cpu' : 'wall';
}

/** Milliseconds of the process's CPU time (user and system). */
function cpuNow(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}

/** Set by `npm run bench -- --tuned` for its second, tuned run (index.ts). */
export const TUNED_VARIABLE = 'PSPICTURES_BENCH_TUNED';

export const GLIBC_TUNABLES = 'GLIBC_TUNABLES';

/** The caller's environment without allocator variables or the bench runner's own: a plain process's. */
export function plainEnvironment(): NodeJS.ProcessEnv {
  const env = { ...process.env };
  for (const name of Object.keys(env)) {
    if (name.startsWith('MALLOC_') || [GLIBC_TUNABLES, TUNED_VARIABLE, CLOCK_VARIABLE].includes(name)) delete env[name];
  }
  return env;
}

/** The label a benchmark puts on its tables: the plain process, or the labelled tuned run. */
export function runLabel(): string {
  const clock = defaultClock() === 'cpu' ? 'CPU time' : 'wall time';
  return `${process.env[TUNED_VARIABLE] ? 'TUNED allocator, not what users get' : 'plain node process'}, ${clock}`;
}

/** A place for results so that the JIT cannot drop the measured work. */
export let sink = 0;
export function consume(x: number): void {
  sink = (sink + x) % 1e9;
}

/** The median of a list of numbers. */
export function median(values: number[]): number {
  const v = [...values].sort((a, b) => a - b);
  const m = v.length >> 1;
  return v.length % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

/**
 * CPU time (ms, process.cpuUsage) and minor page faults of each call of the named cases: one
 * warm-up call each, then `rounds` rounds, the cases in a rotating order each round (so that
 * none always follows the same one); `ratio` is the median of the per-round ratios of two cases.
 */
export function cpuRounds(cases: Record<string, () => unknown>, names: string[], rounds: number) {
  const times: Record<string, number[]> = Object.fromEntries(names.map((k) => [k, []]));
  const faults: Record<string, number[]> = Object.fromEntries(names.map((k) => [k, []]));
  for (const name of names) cases[name]();
  for (let r = 0; r < rounds; r++) {
    for (let j = 0; j < names.length; j++) {
      const name = names[(j + r) % names.length];
      const pf = process.resourceUsage().minorPageFault;
      const t = process.cpuUsage();
      cases[name]();
      const d = process.cpuUsage(t);
      faults[name].push(process.resourceUsage().minorPageFault - pf);
      times[name].push((d.user + d.system) / 1000);
    }
  }
  const ratio = (a: string, b: string) => median(times[a].map((t, i) => t / times[b][i]));
  return { times, faults, ratio };
}

/**
 * Times `fn`: warm-up, then `samples` samples of enough calls to fill `minSampleMs` each;
 * returns the median time per call.
 *
 * @example const m = measure(() => solveNatural(coords, out)); m.medianNs / n // ns per point
 */
export function measure(fn: () => void, options: MeasureOptions = {}): Measurement {
  const { samples = 11, minSampleMs = 20, warmupMs = 150, clock = defaultClock() } = options;
  const now = clock === 'cpu' ? cpuNow : () => performance.now();
  // Warm up (untimed), so that the JIT has settled.
  let calls = 0;
  let t0 = now();
  do {
    fn();
    calls++;
  } while (now() - t0 < warmupMs || calls < 3);
  // Then learn how long one call takes now, doubling a batch until it lasts a millisecond.
  let batch = 1;
  let perCall: number;
  for (;;) {
    t0 = now();
    for (let i = 0; i < batch; i++) fn();
    const elapsed = now() - t0;
    if (elapsed >= 1 || batch >= 1 << 20) {
      perCall = elapsed / batch;
      break;
    }
    batch *= 2;
  }
  const callsPerSample = Math.max(1, Math.ceil(minSampleMs / Math.max(perCall, 1e-6)));
  const times: number[] = [];
  for (let s = 0; s < samples; s++) {
    t0 = now();
    for (let i = 0; i < callsPerSample; i++) fn();
    times.push(((now() - t0) * 1e6) / callsPerSample);
  }
  return {
    medianNs: median(times),
    minNs: Math.min(...times),
    maxNs: Math.max(...times),
    callsPerSample,
    samples,
  };
}

/**
 * Measures a baseline and candidates in the same process, interleaving them round by round (so
 * that a noisy neighbour slows all alike), and returns each one's median per call and its
 * speed-up over the baseline (baseline median / candidate median).
 */
export function compare(
  baseline: () => void,
  candidates: Record<string, () => void>,
  options: MeasureOptions & { rounds?: number } = {},
): { baseline: Measurement; results: Record<string, Measurement & { speedup: number }> } {
  const { rounds = 3, ...rest } = options;
  const per = Math.max(3, Math.ceil((rest.samples ?? 11) / rounds));
  const base: number[] = [];
  const cand: Record<string, number[]> = {};
  let baseM: Measurement | undefined;
  const candM: Record<string, Measurement> = {};
  for (let r = 0; r < rounds; r++) {
    const warm = r === 0 ? rest.warmupMs : 20;
    baseM = measure(baseline, { ...rest, samples: per, warmupMs: warm });
    base.push(baseM.medianNs);
    for (const [name, fn] of Object.entries(candidates)) {
      const m = measure(fn, { ...rest, samples: per, warmupMs: warm });
      (cand[name] ??= []).push(m.medianNs);
      candM[name] = m;
    }
  }
  const baseMedian = median(base);
  const results: Record<string, Measurement & { speedup: number }> = {};
  for (const [name, values] of Object.entries(cand)) {
    const med = median(values);
    results[name] = { ...candM[name], medianNs: med, speedup: baseMedian / med };
  }
  return { baseline: { ...baseM!, medianNs: baseMedian }, results };
}

/** Prints rows as an aligned text table (first row the header). */
export function printTable(title: string, rows: (string | number)[][]): void {
  const cells = rows.map((r) => r.map(String));
  const widths = cells[0].map((_, c) => Math.max(...cells.map((r) => (r[c] ?? '').length)));
  console.log(`\n${title}`);
  cells.forEach((r, i) => {
    console.log(r.map((v, c) => (c === 0 ? v.padEnd(widths[c]) : v.padStart(widths[c]))).join('  '));
    if (i === 0) console.log(widths.map((w) => '-'.repeat(w)).join('  '));
  });
}

/** A number with `digits` significant-ish decimals for a table cell. */
export function fmt(x: number, digits = 1): string {
  return x >= 100 ? x.toFixed(0) : x.toFixed(digits);
}

/**
 * The command line of a benchmark that runs fresh browser pages: `[pages] [--against DIR]`,
 * the number of pages (`pages` when not given) and another checkout whose site is built and
 * run beside this one's (null for none).
 */
export function pageArgs(pages: number): { pages: number; against: string | null } {
  const args = process.argv.slice(2);
  const at = args.indexOf('--against');
  return {
    pages: Number(args.find((a, i) => /^\d+$/.test(a) && i !== at + 1) ?? pages),
    against: at >= 0 ? args[at + 1] : null,
  };
}
