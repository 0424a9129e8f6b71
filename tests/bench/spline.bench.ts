/**
 * Spline solve speed, ns per point, against d3-shape's curveNatural on the same points in the
 * same process. d3 draws into a context that only stores the numbers (the baseline, a
 * reused store); our low-level solvers write into reused buffers; spline() allocates its result
 * each call, as users call it. The last two columns are the like-for-like comparison for
 * spline(): d3 drawing into a store allocated afresh each call (the same 2 + 6n numbers).
 * Run alone: `npx tsx tests/bench/spline.bench.ts [n ...]`.
 */
import { curveNatural } from 'd3-shape';
import { solveClosed, solveNatural, spline, splineDataLength } from '../../src/spline/index.js';
import type { Parameterization, SplineKind } from '../../src/spline/index.js';
import { compare, consume, fmt, printTable } from './measure.js';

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

const rows: (string | number)[][] = [
  [
    'n',
    'kind',
    'knots',
    'd3 ns/pt',
    'solve ns/pt',
    'x d3',
    'spline() ns/pt',
    'x d3',
    'd3 fresh ns/pt',
    'spline() x d3 fresh',
  ],
];
let worstSolve = Infinity;
let worstSpline = Infinity;
let worstFresh = Infinity;
for (const n of NS) {
  const pts = makePoints(n);
  const ctx = new StoringContext(2 + 6 * n);
  const d3 = () => {
    ctx.reset();
    const curve = curveNatural(ctx as unknown as CanvasRenderingContext2D);
    curve.lineStart();
    for (let i = 0; i < 2 * n; i += 2) curve.point(pts[i], pts[i + 1]);
    curve.lineEnd();
    consume(ctx.data[ctx.i - 1]);
  };
  // The same drawing into a store allocated afresh each call, as spline() allocates its result.
  const d3Fresh = () => {
    const store = new StoringContext(2 + 6 * n);
    const curve = curveNatural(store as unknown as CanvasRenderingContext2D);
    curve.lineStart();
    for (let i = 0; i < 2 * n; i += 2) curve.point(pts[i], pts[i + 1]);
    curve.lineEnd();
    consume(store.data[store.i - 1]);
  };
  const candidates: Record<string, () => void> = { 'd3 fresh': d3Fresh };
  for (const [kind, param] of CONFIGS) {
    const out = new Float64Array(splineDataLength(kind, n));
    const solve = kind === 'closed' ? solveClosed : solveNatural;
    candidates[`solve ${kind} ${param}`] = () => {
      consume(solve(pts, out, param) + out[out.length - 3]);
    };
    candidates[`spline ${kind} ${param}`] = () => {
      const p = spline(pts, { kind, parameterization: param });
      consume(p.data[p.data.length - 3]);
    };
  }
  const { baseline, results } = compare(d3, candidates, { samples: n >= 1e6 ? 9 : 60, minSampleMs: 1, rounds: 3 });
  const fresh = results['d3 fresh'];
  for (const [kind, param] of CONFIGS) {
    const s = results[`solve ${kind} ${param}`];
    const f = results[`spline ${kind} ${param}`];
    worstSolve = Math.min(worstSolve, s.speedup);
    worstSpline = Math.min(worstSpline, f.speedup);
    const overFresh = fresh.medianNs / f.medianNs;
    worstFresh = Math.min(worstFresh, overFresh);
    rows.push([
      String(n),
      kind,
      param,
      fmt(baseline.medianNs / n),
      fmt(s.medianNs / n, 2),
      fmt(s.speedup),
      fmt(f.medianNs / n, 2),
      fmt(f.speedup),
      fmt(fresh.medianNs / n),
      fmt(overFresh),
    ]);
  }
}
printTable('Spline solve, median ns per point (d3-shape curveNatural measured in the same run)', rows);
if (!process.env.MALLOC_TRIM_THRESHOLD_) {
  console.log(
    '\nnote: run through tests/bench/index.ts (npm run bench) for glibc settings that keep page faults out of spline()',
  );
}
console.log(
  `\nworst speed-up over d3: low-level solve ${fmt(worstSolve)}x (target 10x), spline() ${fmt(worstSpline)}x (target 5x)` +
    `; spline() over d3 into a fresh store ${fmt(worstFresh)}x`,
);
