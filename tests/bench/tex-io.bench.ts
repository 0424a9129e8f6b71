/**
 * PSpicture TeX reading and writing of a figure of 10^5 points, in ms, against JSON.parse /
 * JSON.stringify of the same figure in the same process (the ratio is TeX time / JSON time).
 * Two figures: a \PSline of 10^5 points (written and read through the macros), and a natural
 * spline of 10^5 points (above the package's limit, so written precomputed: the Bezier curve is
 * solved and printed, and the reader takes back the points from the comment block).
 * Run alone: `npx tsx tests/bench/tex-io.bench.ts [points]`.
 */
import { parse, write } from '../../src/tex/index.js';
import { defaultStyle } from '../../src/figure/style.js';
import type { Figure, Item } from '../../src/figure/types.js';
import { consume, fmt, measure, printTable } from './measure.js';

const n = Number(process.argv[2] ?? 100_000);

function figureOf(item: Omit<Item, 'style'>): Figure {
  let seed = 12345;
  const rand = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 4294967296);
  const points = Array.from({ length: 2 * n }, () => Math.round((rand() * 2 - 1) * 1e6) / 1e3);
  return {
    version: 1, width: { value: 2000, unit: 'PSunit' }, height: { value: 2000, unit: 'PSunit' },
    unit: { value: 1, unit: 'bp' }, origin: [0, 0],
    items: [{ ...item, points, style: defaultStyle() } as Item],
  };
}

const opts = { samples: 7, minSampleMs: 0, warmupMs: 300 };
const rows: (string | number)[][] = [['figure', 'op', 'TeX ms', 'JSON ms', 'TeX / JSON', 'chars']];
for (const [name, item] of [
  [`\\PSline, ${n} points`, { type: 'polyline', closed: false }],
  [`natural spline, ${n} points`, { type: 'spline', kind: 'natural', parameterization: 'uniform' }],
] as const) {
  const f = figureOf(item as unknown as Omit<Item, 'style'>);
  const tex = write(f);
  const json = JSON.stringify(f);
  const check = parse(tex);
  if (check.diagnostics.length || JSON.stringify(check.figures[0]) !== JSON.stringify(parse(tex).figures[0])) {
    throw new Error('benchmark figure did not read back cleanly');
  }
  const w = measure(() => consume(write(f).length), opts);
  const s = measure(() => consume(JSON.stringify(f).length), opts);
  const p = measure(() => consume(parse(tex).figures.length), opts);
  const j = measure(() => consume((JSON.parse(json) as Figure).items.length), opts);
  rows.push([name, 'write / stringify', fmt(w.medianNs / 1e6), fmt(s.medianNs / 1e6), fmt(w.medianNs / s.medianNs, 2), tex.length]);
  rows.push([name, 'parse / JSON.parse', fmt(p.medianNs / 1e6), fmt(j.medianNs / 1e6), fmt(p.medianNs / j.medianNs, 2), json.length]);
}
printTable(`PSpicture TeX I/O, medians of ${opts.samples} runs (node ${process.version})`, rows);
