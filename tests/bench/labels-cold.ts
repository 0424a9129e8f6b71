/**
 * The floor of a fresh page's first labels: the label layout alone (the built-in metrics, no
 * canvas, no cache, no editor), bundled on its own, laying out the 1,000 labels of
 * labels.bench.ts once in a fresh JavaScript engine, beside `measureText` of the same strings
 * in a fresh page of the same browser. What it shows: how long V8 takes to run the layout's
 * code the first time (parsing, the interpreter and baseline tiers, the first optimised
 * compiles, the collector), which no change to the editor around it can take away.
 * - Node: fresh processes (`node` with default settings), round 1 alone and the median of
 *   rounds 2-30, wall clock and the process's CPU time (every thread: the compilers and the collector run beside);
 * - Chromium: fresh pages (about:blank, the bundle as a script), round 1 alone; and
 *   `measureText` of the same 1,000 strings in a fresh page (a system serif), round 1 alone.
 * Run alone: npx tsx tests/bench/labels-cold.ts [runs]
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { CHROMIUM, launch } from '../e2e/browser.js';
import { LABELS } from './labels-page.js';
import { fmt, median, plainEnvironment, printTable } from './measure.js';

const RUNS = Number(process.argv[2] ?? 7);
const root = fileURLToPath(new URL('../..', import.meta.url));

/** The layout and a driver as one classic script: `benchLayout(labels, rounds)` gives each round's ms. */
async function bundle(): Promise<string> {
  const dir = mkdtempSync(join(tmpdir(), 'pspictures-cold-'));
  const entry = join(dir, 'entry.ts');
  writeFileSync(
    entry,
    `import { layoutLabel } from ${JSON.stringify(join(root, 'src/figure/label-layout/index.ts'))};
(globalThis as any).benchLayout = (labels: string[], rounds: number) => {
  const out: number[] = [];
  for (let r = 0; r < rounds; r++) {
    const set = labels.map((s) => s + ' r' + r);
    let sink = 0;
    const t0 = performance.now();
    for (const s of set) sink += layoutLabel(s).width;
    out.push(performance.now() - t0 + (sink > 0 ? 0 : 1e-9));
  }
  return out;
};`,
  );
  const { build } = await import('vite');
  const r = (await build({
    configFile: false,
    logLevel: 'warn',
    build: { write: false, minify: true, lib: { entry, formats: ['iife'], name: 'cold' } },
  })) as { output: { code?: string }[] }[];
  rmSync(dir, { recursive: true, force: true });
  return r[0].output[0].code!;
}

const code = await bundle();
const dir = mkdtempSync(join(tmpdir(), 'pspictures-cold-'));
const script = join(dir, 'run.js');
writeFileSync(
  script,
  `${code}
const labels = ${JSON.stringify(LABELS)};
const c0 = process.cpuUsage();
const first = globalThis.benchLayout(labels, 1)[0];
const c = process.cpuUsage(c0);
const rest = globalThis.benchLayout(labels, 29).sort((a, b) => a - b)[14];
console.log(JSON.stringify({ first, firstCpu: (c.user + c.system) / 1000, rest }));`,
);
const node = { first: [] as number[], firstCpu: [] as number[], rest: [] as number[] };
const env = plainEnvironment();
for (let k = 0; k < RUNS; k++) {
  const out = spawnSync(process.execPath, [script], { encoding: 'utf8', env });
  const r = JSON.parse(out.stdout) as { first: number; firstCpu: number; rest: number };
  node.first.push(r.first);
  node.firstCpu.push(r.firstCpu);
  node.rest.push(r.rest);
}
rmSync(dir, { recursive: true, force: true });

const rows = [
  ['', 'round 1 ms', 'round 1 CPU ms (all threads)', 'rounds 2-30 ms', 'target'],
  [
    'Node, fresh process: the layout alone',
    fmt(median(node.first), 1),
    fmt(median(node.firstCpu), 1),
    fmt(median(node.rest), 2),
    '< 10',
  ],
];
if (existsSync(CHROMIUM)) {
  const layout: number[] = [],
    measure: number[] = [];
  for (let k = 0; k < RUNS; k++)
    for (const which of ['layout', 'measure'] as const) {
      const b = await launch();
      const page = b.context.pages()[0] ?? (await b.context.newPage());
      await page.goto('about:blank');
      if (which === 'layout') {
        await page.addScriptTag({ content: code });
        layout.push(
          await page.evaluate(
            (labels) =>
              (globalThis as never as { benchLayout: (l: string[], r: number) => number[] }).benchLayout(labels, 1)[0],
            [...LABELS],
          ),
        );
      } else
        measure.push(
          await page.evaluate(
            (labels) => {
              const ctx = document.createElement('canvas').getContext('2d')!;
              ctx.font = '10px serif';
              const set = labels.map((s) => s + ' r0');
              let sink = 0;
              const t0 = performance.now();
              for (const s of set) sink += ctx.measureText(s).width;
              return performance.now() - t0 + (sink > 0 ? 0 : 1e-9);
            },
            [...LABELS],
          ),
        );
      await b.close();
    }
  rows.push(['Chromium, fresh page: the layout alone', fmt(median(layout), 1), '', '', '< 10']);
  rows.push(['Chromium, fresh page: measureText of the same strings', fmt(median(measure), 1), '', '', '']);
}
printTable(`The first ${LABELS.length} labels in a fresh engine, medians of ${RUNS} runs`, rows);
