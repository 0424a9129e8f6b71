/**
 * Label layout speed: 1,000 different labels (the 50 of the comparison with TeX, each with 20
 * endings) laid out from scratch, in ms per 1,000 labels, beside a plain measureText of the
 * same strings: in Node the sum of the characters' advances from a map (what measureText does
 * for a string, without shaping), and in Chromium the canvas's own measureText, in the same page
 * as the editor's layout with the metrics measured from the web font. In Chromium, 30 rounds of
 * fresh strings in each of several fresh pages (labels-page.ts): round 1 alone (what a user
 * opening a figure of 1,000 labels waits for), the median of rounds 1-9 (V8 still optimising the
 * layout) and of the 21 after them, each with the main thread's CPU time; medians over the
 * pages. Also the cached layout (what a repaint of an unchanged figure costs).
 * Run alone: npx tsx tests/bench/labels.bench.ts [pages] [--against DIR]; with `--against`,
 * another checkout's site is built and its pages alternate with this tree's (the same load for both).
 * Where the cold time goes: labels-profile.ts.
 */
import { existsSync } from 'node:fs';
import { layoutLabel, cachedLayout } from '../../src/figure/label-layout/index.js';
import { builtinMetrics } from '../../src/figure/label-layout/metrics.js';
import { CHROMIUM } from '../e2e/browser.js';
import { buildAndServe, LABELS as labels, N, openLabelsPage, runRounds, type PageRuns } from './labels-page.js';
import { compare, consume, fmt, median, pageArgs, printTable } from './measure.js';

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
const { pages: PAGES, against } = pageArgs(5);
const ROUNDS = 30,
  COLD = 9;
// this tree's site, and another checkout's to compare with (`--against DIR`): their pages alternate
const site = await buildAndServe();
const baseline = against ? await buildAndServe({ root: against }) : null;
const sites = [{ name: 'this tree', url: site.url, pages: [] as PageRuns[] }];
if (baseline) sites.push({ name: `baseline (${against})`, url: baseline.url, pages: [] });
for (let k = 0; k < PAGES; k++)
  for (const s of k % 2 ? [...sites].reverse() : sites) {
    const p = await openLabelsPage(s.url);
    s.pages.push(await runRounds(p, ROUNDS));
    await p.close();
  }
await site.close();
await baseline?.close();
// per page: round 1, the median of rounds 1-9, the median of the rounds after; then the median over the pages
const parts = {
  'round 1': (v: number[]) => v[0],
  [`rounds 1-${COLD}`]: (v: number[]) => median(v.slice(0, COLD)),
  [`rounds ${COLD + 1}-${ROUNDS}`]: (v: number[]) => median(v.slice(COLD)),
};
for (const { name, pages } of sites) {
  const of = (key: keyof PageRuns, part: (v: number[]) => number) => median(pages.map((r) => part(r[key])));
  printTable(
    `${name}: laying out ${N} labels in Chromium, the metrics of the web font: ms per ${N} (fresh strings each round, measureText of the same strings just before; medians over ${PAGES} fresh pages; wall clock, the main thread's CPU time beside)`,
    [
      ['', 'layout ms', 'measureText ms', 'x measureText', 'layout CPU ms', 'measureText CPU ms', 'target'],
      ...Object.entries(parts).map(([name, part]) => [
        name,
        fmt(of('layout', part), 2),
        fmt(of('plain', part), 2),
        fmt(of('layout', part) / of('plain', part), 1),
        fmt(of('layoutCpu', part), 2),
        fmt(of('plainCpu', part), 2),
        '< 10',
      ]),
    ],
  );
  console.log(
    `round 1 per page (layout wall ms; CPU ms): ${pages.map((r) => `${fmt(r.layout[0], 1)}; ${fmt(r.layoutCpu[0], 1)}`).join(', ')}`,
  );
}
