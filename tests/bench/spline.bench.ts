/**
 * Spline speed in ns per point, beside d3-shape's curveNatural drawing the same points into a
 * reused store of numbers (the baseline, measured in the same process, interleaved):
 * - solve: the allocation-free solvers (solveNatural, solveClosed) into a reused buffer;
 * - spline(out): spline() writing into a caller's buffer (its checks, no allocation);
 * - spline(): allocating its result each call, as most callers use it.
 * Ratios: each over d3 (speed-up), and spline() over the solve (its cost of fresh memory). The
 * last column counts the page faults of one spline() call (process.resourceUsage), which is
 * where that cost goes at large n (docs/performance.md). Medians of interleaved samples.
 * Run alone: `npx tsx tests/bench/spline.bench.ts [n ...]`.
 */
import { curveNatural } from 'd3-shape';
import { solveClosed, solveNatural, spline, splineDataLength } from '../../src/spline/index.js';
import type { Parameterization, SplineKind } from '../../src/spline/index.js';
import { compare, consume, fmt, printTable, runLabel } from './measure.js';

/** A Canvas-like context that only stores the numbers it is given. */
class StoringContext {
  data: Float64Array;
  i = 0;
  constructor(size: number) {
    this.data = new Float64Array(size);
  }
  reset(): void {
    this.i = 0;
  }
  moveTo(x: number, y: number): void {
    this.data[this.i++] = x;
    this.data[this.i++] = y;
  }
  lineTo(x: number, y: number): void {
    this.data[this.i++] = x;
    this.data[this.i++] = y;
  }
  bezierCurveTo(a: number, b: number, c: number, d: number, x: number, y: number): void {
    const t = this.data;
    let i = this.i;
    t[i++] = a;
    t[i++] = b;
    t[i++] = c;
    t[i++] = d;
    t[i++] = x;
    t[i++] = y;
    this.i = i;
  }
  closePath(): void {}
}

/** Seeded points: a wandering walk, so chordal intervals vary. */
function makePoints(n: number): Float64Array {
  let a = 12345;
  const rand = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), a | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const p = new Float64Array(2 * n);
  let x = 0;
  let y = 0;
  for (let i = 0; i < n; i++) {
    x += 0.2 + rand();
    y += rand() - 0.5;
    p[2 * i] = x;
    p[2 * i + 1] = y;
  }
  return p;
}

/** d3-shape's curveNatural drawing the points into a reused store of numbers: the baseline. */
function d3Natural(pts: Float64Array): () => void {
  const n = pts.length / 2;
  const ctx = new StoringContext(2 + 6 * n);
  return () => {
    ctx.reset();
    const curve = curveNatural(ctx as unknown as CanvasRenderingContext2D);
    curve.lineStart();
    for (let i = 0; i < 2 * n; i += 2) curve.point(pts[i], pts[i + 1]);
    curve.lineEnd();
    consume(ctx.data[ctx.i - 1]);
  };
}

/** Minor page faults per call of `fn`, over enough calls to fill about 200 ms. */
function faultsPerCall(fn: () => void, n: number): number {
  const calls = Math.max(4, Math.round(2e7 / n));
  const before = process.resourceUsage().minorPageFault;
  for (let i = 0; i < calls; i++) fn();
  return (process.resourceUsage().minorPageFault - before) / calls;
}

/** Whether this spline() reads [x, y] pairs (the code before they were added refuses them). */
function readsPairs(): boolean {
  try {
    spline([
      [0, 0],
      [1, 1],
    ] as never);
    return true;
  } catch {
    return false;
  }
}

/** Whether this spline() writes into `options.out` (the code before it was added ignores it). */
function writesIntoOut(): boolean {
  const out = new Float64Array(8);
  const options = { out } as Parameters<typeof spline>[1];
  return spline(new Float64Array([0, 0, 1, 1]), options).data.buffer === out.buffer;
}

const sizes = process.argv
  .slice(2)
  .map(Number)
  .filter((v) => v > 0);
const NS = sizes.length ? sizes : [1e3, 1e4, 1e5, 1e6];
const CONFIGS: [SplineKind, Parameterization][] = [
  ['natural', 'uniform'],
  ['natural', 'chordal'],
  ['closed', 'uniform'],
  ['closed', 'chordal'],
];
const hasOut = writesIntoOut();

const rows: (string | number)[][] = [
  [
    'n',
    'kind',
    'knots',
    'd3',
    'solve',
    'spline(out)',
    'spline()',
    'solve x d3',
    'spline() x d3',
    'spline()/solve',
    'out/solve',
    'faults/call',
  ],
];
let worstSolve = Infinity;
let worstSpline = Infinity;
let worstOverSolve = 0;
for (const n of NS) {
  const pts = makePoints(n);
  const d3 = d3Natural(pts);
  const candidates: Record<string, () => void> = {};
  const fresh: Record<string, () => void> = {};
  for (const [kind, parameterization] of CONFIGS) {
    const out = new Float64Array(splineDataLength(kind, n));
    const solve = kind === 'closed' ? solveClosed : solveNatural;
    const name = `${kind} ${parameterization}`;
    candidates[`solve ${name}`] = () => {
      consume(solve(pts, out, parameterization) + out[out.length - 3]);
    };
    if (hasOut) {
      const options = { kind, parameterization, out } as Parameters<typeof spline>[1];
      candidates[`out ${name}`] = () => {
        const p = spline(pts, options);
        consume(p.data[p.data.length - 3]);
      };
    }
    candidates[`spline ${name}`] = fresh[name] = () => {
      const p = spline(pts, { kind, parameterization });
      consume(p.data[p.data.length - 3]);
    };
  }
  const { baseline, results } = compare(d3, candidates, { samples: n >= 1e6 ? 9 : 60, minSampleMs: 1, rounds: 3 });
  for (const [kind, parameterization] of CONFIGS) {
    const name = `${kind} ${parameterization}`;
    const s = results[`solve ${name}`];
    const o = results[`out ${name}`];
    const f = results[`spline ${name}`];
    worstSolve = Math.min(worstSolve, s.speedup);
    worstSpline = Math.min(worstSpline, f.speedup);
    worstOverSolve = Math.max(worstOverSolve, f.medianNs / s.medianNs);
    rows.push([
      String(n),
      kind,
      parameterization,
      fmt(baseline.medianNs / n),
      fmt(s.medianNs / n, 2),
      o ? fmt(o.medianNs / n, 2) : 'n/a',
      fmt(f.medianNs / n, 2),
      fmt(s.speedup),
      fmt(f.speedup),
      fmt(f.medianNs / s.medianNs, 2),
      o ? fmt(o.medianNs / s.medianNs, 2) : 'n/a',
      fmt(faultsPerCall(fresh[name], n)),
    ]);
  }
}
printTable(`Spline, median ns per point (${runLabel()}; d3-shape curveNatural in the same run)`, rows);
console.log(
  `\nworst: solve ${fmt(worstSolve)}x d3, spline() ${fmt(worstSpline)}x d3` +
    `; spline() at most ${fmt(worstOverSolve, 2)} x the solve into a reused buffer`,
);

// The input forms: spline() on the same points as a Float64Array (used as it is), a number[],
// [x, y] pairs and {x, y} objects (copied and checked), natural chordal, beside d3 again.
const formRows: (string | number)[][] = [['n', 'd3', 'Float64Array', 'number[]', '[x, y][]', '{x, y}[]']];
for (const n of NS.filter((v) => v <= 1e5)) {
  const pts = makePoints(n);
  const flat = Array.from(pts);
  const pairs = Array.from({ length: n }, (_, i) => [pts[2 * i], pts[2 * i + 1]] as [number, number]);
  const objects = pairs.map(([x, y]) => ({ x, y }));
  const d3 = d3Natural(pts);
  const run = (list: Parameters<typeof spline>[0]) => () => {
    const p = spline(list, { parameterization: 'chordal' });
    consume(p.data[p.data.length - 3]);
  };
  const forms: Record<string, () => void> = { typed: run(pts), flat: run(flat) };
  if (readsPairs()) Object.assign(forms, { pairs: run(pairs as never), objects: run(objects as never) });
  const { baseline, results } = compare(d3, forms, { samples: 30, minSampleMs: 1, rounds: 3 });
  formRows.push([
    String(n),
    fmt(baseline.medianNs / n),
    ...['typed', 'flat', 'pairs', 'objects'].map((k) => (results[k] ? fmt(results[k].medianNs / n, 2) : 'n/a')),
  ]);
}
printTable(`spline() by input form, natural chordal, median ns per point (${runLabel()})`, formRows);
