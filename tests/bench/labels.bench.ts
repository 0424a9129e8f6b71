/**
 * Label layout speed: 1,000 different labels (the 50 of the comparison with TeX, each with 20
 * endings) laid out from scratch, in ms per 1,000 labels, beside a plain measureText of the
 * same strings: in Node the sum of the characters' advances from a map (what measureText does
 * for a string, without shaping), and in Chromium the canvas's own measureText, in the same page
 * as the editor's layout with the metrics measured from the web font (30 rounds of fresh
 * strings in a fresh page: the first 9, while V8 is still optimising the layout, and the 21
 * after them, each with the main thread's CPU time). Also the cached layout (what a repaint of
 * an unchanged figure costs). Run alone: npx tsx tests/bench/labels.bench.ts
 */
import { existsSync } from 'node:fs';
import { layoutLabel, cachedLayout } from '../../src/figure/label-layout/index.js';
import { builtinMetrics } from '../../src/figure/label-layout/metrics.js';
import { LABEL_CASES } from '../tex/real/label-cases.js';
import { buildAndServe, CHROMIUM, launch } from '../e2e/browser.js';
import { compare, consume, fmt, printTable } from './measure.js';

const N = 1000;
const labels = Array.from({ length: N }, (_, i) => `${LABEL_CASES[i % LABEL_CASES.length]} ${Math.floor(i / 50)}`);

// The baseline's advances: the built-in roman face's, for every character of the strings.
const advances = new Map<string, number>();
for (const s of labels) for (const ch of s) advances.set(ch, builtinMetrics.glyph('rm', ch)?.width ?? 0.5);
const plainMeasure = () => {
  let total = 0;
  for (const s of labels) {
    let w = 0;
    for (const ch of s) w += advances.get(ch)!;
    total += w * 10;
  }
  consume(total);
};

const candidates = {
  layoutLabel: () => {
    let total = 0;
    for (const s of labels) total += layoutLabel(s).width;
    consume(total);
  },
  cachedLayout: () => {
    let total = 0;
    for (const s of labels) total += cachedLayout(s, false).width;
    consume(total);
  },
};
// A long warm-up: each call lays out 1,000 labels, and V8 takes a few dozen calls to optimise
// the layout's many small functions.
const r = compare(plainMeasure, candidates, { warmupMs: 3000, samples: 15, rounds: 5 });

/** Median CPU time of one call (this process's user and system time, ms), over 31 calls: less at the mercy of other processes on a shared machine than the wall clock. */
function cpuMs(fn: () => void): number {
  const t: number[] = [];
  for (let i = 0; i < 31; i++) {
    const c0 = process.cpuUsage();
    fn();
    const c = process.cpuUsage(c0);
    t.push((c.user + c.system) / 1000);
  }
  return t.sort((a, b) => a - b)[15];
}
const ms = (ns: number) => fmt(ns / 1e6, 2);
printTable(`Laying out ${N} labels in Node (plain process), ms per ${N}, medians (wall clock; CPU time beside)`, [
  ['', 'ms', 'x the plain measure', 'CPU ms', 'target'],
  ['plain measure (advances summed from a map)', ms(r.baseline.medianNs), '1', fmt(cpuMs(plainMeasure), 2), ''],
  [
    'layoutLabel (from scratch)',
    ms(r.results.layoutLabel.medianNs),
    fmt(1 / r.results.layoutLabel.speedup, 1),
    fmt(cpuMs(candidates.layoutLabel), 2),
    '< 10',
  ],
  [
    'cachedLayout (remembered)',
    ms(r.results.cachedLayout.medianNs),
    fmt(1 / r.results.cachedLayout.speedup, 2),
    fmt(cpuMs(candidates.cachedLayout), 2),
    '',
  ],
]);

if (!existsSync(CHROMIUM)) {
  console.log(`Chromium part skipped: Chromium not found at ${CHROMIUM}`);
  process.exit(process.env.CI === 'true' ? 1 : 0);
}
const site = await buildAndServe();
const b = await launch();
const page = b.context.pages()[0] ?? (await b.context.newPage());
await page.goto(site.url);
await page.waitForSelector('html[data-labels=measured]', { timeout: 60_000 });
await page.evaluate('window.__name = (f) => f');
// The main thread's CPU time (Chrome's ThreadTime metric), beside the wall clock: less at the
// mercy of other processes on a shared machine.
const cdp = await page.context().newCDPSession(page);
await cdp.send('Performance.enable');
const threadMs = async () => {
  const { metrics } = await cdp.send('Performance.getMetrics');
  return (metrics.find((m) => m.name === 'ThreadTime')?.value ?? NaN) * 1000;
};
await page.evaluate(() => {
  const ctx = document.createElement('canvas').getContext('2d')!;
  ctx.font = '10px KaTeX_Main';
  (window as unknown as { benchCtx: CanvasRenderingContext2D }).benchCtx = ctx;
});
const ROUNDS = 30,
  COLD = 9;
const runs = { plain: [] as number[], layout: [] as number[], plainCpu: [] as number[], layoutCpu: [] as number[] };
// a fresh set of strings each round, so that neither the layout cache nor the canvas's word cache helps
for (let round = 0; round < ROUNDS; round++) {
  for (const which of ['plain', 'layout'] as const) {
    const cpu0 = await threadMs();
    const wall = await page.evaluate(
      ({ labels, round, which }) => {
        const set = labels.map((s: string) => `${s} r${round}`);
        const ctx = (window as unknown as { benchCtx: CanvasRenderingContext2D }).benchCtx;
        const ed = window.pspictures!.editor;
        let sink = 0;
        const t0 = performance.now();
        // a label as the Scene holds it (\RTX at the origin)
        const label = { align: 'right', x: 0, y: 0, rotate: 0, anchor: 'start', baseline: 'middle' };
        if (which === 'plain') for (const s of set) sink += ctx.measureText(s).width;
        else for (const tex of set) sink += ed.labels!.layout({ ...label, tex } as never).width;
        return performance.now() - t0 + (sink > 0 ? 0 : 1e-9);
      },
      { labels, round, which },
    );
    runs[which].push(wall);
    runs[`${which}Cpu`].push((await threadMs()) - cpu0);
  }
}
await b.close();
await site.close();
const med = (v: number[]) => [...v].sort((a, b) => a - b)[v.length >> 1];
const row = (name: string, v: number[], cpu: number[], base: number[], target: string) => [
  name,
  fmt(med(v), 2),
  fmt(med(v) / med(base), 1),
  fmt(med(cpu), 2),
  target,
];
const cold = (v: number[]) => v.slice(0, COLD),
  warm = (v: number[]) => v.slice(COLD);
printTable(
  `Laying out ${N} labels in Chromium, the metrics measured from the web font: ms per ${N}, medians of the first ${COLD} rounds in a fresh page and of the ${ROUNDS - COLD} after them (wall clock; the main thread's CPU time beside)`,
  [
    ['', 'ms', 'x measureText', 'CPU ms', 'target'],
    [
      'canvas measureText of the same strings, first rounds',
      fmt(med(cold(runs.plain)), 2),
      '1',
      fmt(med(cold(runs.plainCpu)), 2),
      '',
    ],
    row(
      'the editor\u2019s label layout, first rounds',
      cold(runs.layout),
      cold(runs.layoutCpu),
      cold(runs.plain),
      '< 10',
    ),
    ['canvas measureText, later rounds', fmt(med(warm(runs.plain)), 2), '1', fmt(med(warm(runs.plainCpu)), 2), ''],
    row(
      'the editor\u2019s label layout, later rounds',
      warm(runs.layout),
      warm(runs.layoutCpu),
      warm(runs.plain),
      '< 10',
    ),
  ],
);
