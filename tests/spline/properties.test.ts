import { describe, it, expect } from 'vitest';
import { spline } from '../../src/spline/index.js';
import type { SplineKind } from '../../src/spline/index.js';
import { d1, d2, knots, mulberry32, randomPoints, referenceSpline, segment, type Param } from './helpers.js';

const KINDS: SplineKind[] = ['natural', 'closed', 'directed', 'parabolic'];
const PARAMS: Param[] = ['uniform', 'chordal', 'centripetal'];
const CASES = 300;

/** |p - q| <= tol * scale, componentwise. */
function near(p: [number, number], q: [number, number], scale: number, tol: number): boolean {
  return Math.abs(p[0] - q[0]) <= tol * scale && Math.abs(p[1] - q[1]) <= tol * scale;
}
const norm = (p: [number, number]) => Math.hypot(p[0], p[1]);

/** spline()'s largest difference from the dense reference solve, relative to the largest coordinate. */
function referenceError(input: number[], kind: SplineKind, param: Param): number {
  const { data } = spline(input, { kind, parameterization: param });
  const ref = referenceSpline(input, kind, param);
  expect(data.length).toBe(ref.length);
  const scale = Math.max(...ref.map(Math.abs));
  let worst = 0;
  for (let i = 0; i < ref.length; i++) worst = Math.max(worst, Math.abs(data[i] - ref[i]) / scale);
  return worst;
}

describe.each(KINDS)('%s spline, property tests', (kind) => {
  describe.each(PARAMS)('%s knots', (param) => {
    it(`passes through every point, is C1 and C2 in the knot parameter, meets its end conditions (${CASES} seeded cases)`, () => {
      const rand = mulberry32(kind.length * 1000 + param.length);
      let failures = 0;
      for (let c = 0; c < CASES; c++) {
        const n = 2 + Math.floor(rand() * 20) + (kind === 'directed' ? 2 : 0);
        const input = randomPoints(rand, n, 1 + 10 * rand(), 5 * rand());
        const { data, closed } = spline(input, { kind, parameterization: param });
        expect(closed).toBe(kind === 'closed');
        const pts = kind === 'directed' ? input.slice(2, -2) : input;
        const np = pts.length / 2;
        const m = closed ? np : np - 1;
        expect(data.length).toBe(2 + 6 * m);
        // Interpolation: exact (the points are copied).
        for (let i = 0; i <= m; i++) {
          const j = i % np;
          if (data[6 * i] !== pts[2 * j] || data[6 * i + 1] !== pts[2 * j + 1]) failures++;
        }
        const h = knots(pts, closed, param);
        const segs = Array.from({ length: m }, (_, k) => segment(data, k));
        // Scale of derivatives in the knot parameter, for relative comparison.
        let s1 = 0;
        let s2 = 0;
        for (let k = 0; k < m; k++) {
          for (const t of [0, 1] as const) {
            s1 = Math.max(s1, norm(d1(segs[k], t)) / h[k]);
            s2 = Math.max(s2, norm(d2(segs[k], t)) / h[k] ** 2);
          }
        }
        const scale1 = Math.max(s1, 1e-300);
        // A straight segment has second derivative 0 up to rounding: s1 / min h bounds that noise.
        const scale2 = Math.max(s2, s1 / Math.min(...h), 1e-300);
        const knotsToCheck = closed ? m : m - 1;
        for (let j = 0; j < knotsToCheck; j++) {
          const p = closed ? (j - 1 + m) % m : j; // segment ending at the knot
          const q = closed ? j : j + 1; // segment starting there
          const dp = d1(segs[p], 1).map((v) => v / h[p]) as [number, number];
          const dq = d1(segs[q], 0).map((v) => v / h[q]) as [number, number];
          if (!near(dp, dq, scale1, 1e-9)) failures++;
          const ep = d2(segs[p], 1).map((v) => v / h[p] ** 2) as [number, number];
          const eq = d2(segs[q], 0).map((v) => v / h[q] ** 2) as [number, number];
          if (!near(ep, eq, scale2, 1e-9)) failures++;
        }
        const L = m - 1;
        if (kind === 'natural' || (kind === 'parabolic' && np === 2)) {
          if (!near(d2(segs[0], 0), [0, 0], scale2 * h[0] ** 2, 1e-9)) failures++;
          if (!near(d2(segs[L], 1), [0, 0], scale2 * h[L] ** 2, 1e-9)) failures++;
        } else if (kind === 'parabolic') {
          if (!near(d2(segs[0], 0), d2(segs[0], 1), scale2 * h[0] ** 2, 1e-9)) failures++;
          if (!near(d2(segs[L], 0), d2(segs[L], 1), scale2 * h[L] ** 2, 1e-9)) failures++;
        } else if (kind === 'directed') {
          const sc = Math.max(...input.map(Math.abs));
          if (!near([data[2], data[3]], [2 * input[2] - input[0], 2 * input[3] - input[1]], sc, 1e-12)) failures++;
          const e = data.length;
          const k = input.length;
          const w: [number, number] = [2 * input[k - 4] - input[k - 2], 2 * input[k - 3] - input[k - 1]];
          if (!near([data[e - 4], data[e - 3]], w, sc, 1e-12)) failures++;
        }
      }
      expect(failures).toBe(0);
    });

    it('agrees with an independent dense solve of the full C1/C2 system to 1e-12 relative', () => {
      const rand = mulberry32(77 + kind.length * 31 + param.length);
      let worst = 0;
      for (let c = 0; c < 200; c++) {
        const n = 2 + Math.floor(rand() * 16) + (kind === 'directed' ? 2 : 0);
        const input = randomPoints(rand, n, 1 + 10 * rand(), 5 * rand());
        worst = Math.max(worst, referenceError(input, kind, param));
      }
      expect(worst).toBeLessThan(1e-12);
    });

    it('agrees with the dense solve on long lists too (the two-row loops; closed: the dropped border terms)', () => {
      const rand = mulberry32(4242 + kind.length * 31 + param.length);
      let worst = 0;
      for (const n of [150 + Math.floor(rand() * 20), 301, 420]) {
        const input = randomPoints(rand, n + (kind === 'directed' ? 2 : 0), 1 + 10 * rand(), 5 * rand());
        worst = Math.max(worst, referenceError(input, kind, param));
      }
      expect(worst).toBeLessThan(1e-12);
    });
  });
});

describe('no valid input yields NaN, at any scale (seeded)', () => {
  /** A random coordinate for the scale mode: subnormal, deep subnormal, tiny, huge, or each its own. */
  function coordinate(rand: () => number, mode: number): number {
    const sign = rand() < 0.5 ? -1 : 1;
    if (mode === 0) return sign * rand() * 1e-308; // spacings about 1e-310: subnormal chords
    if (mode === 1) return sign * Math.floor(rand() * 1000) * 5e-324; // deep subnormal, many repeats
    if (mode === 2) return sign * rand() * 1e-290; // tiny but normal: squared chords underflow
    if (mode === 3) return sign * rand() * 1e150; // huge: squared chords near the top of the range
    return sign * 10 ** (-320 + rand() * 470); // mixed: every coordinate at its own scale
  }
  it.each(KINDS)('%s: finite and through every point, for every parameterization and scale', (kind) => {
    const rand = mulberry32(97 + kind.length);
    for (const parameterization of PARAMS) {
      for (let c = 0; c < 150; c++) {
        const mode = c % 5;
        const n = (kind === 'directed' ? 4 : 2) + Math.floor(rand() * 12);
        const input: number[] = [];
        for (let i = 0; i < n; i++) {
          if (i > 0 && rand() < 0.15) input.push(input[input.length - 2], input[input.length - 1]);
          else input.push(coordinate(rand, mode), coordinate(rand, mode));
        }
        const { data, closed } = spline(input, { kind, parameterization });
        expect(data.every(Number.isFinite), `${kind} ${parameterization} mode ${mode}: ${input}`).toBe(true);
        const pts = kind === 'directed' ? input.slice(2, -2) : input;
        const np = pts.length / 2;
        for (let i = 0; i <= (closed ? np : np - 1); i++) {
          expect(data[6 * i]).toBe(pts[2 * (i % np)]);
          expect(data[6 * i + 1]).toBe(pts[2 * (i % np) + 1]);
        }
      }
    }
  });
  it.each(PARAMS)(
    'points 1e-310 apart (%s) give the unit-spaced curve scaled down, to subnormal rounding',
    (parameterization) => {
      const rand = mulberry32(101);
      for (const kind of KINDS) {
        const unit = randomPoints(rand, 8 + (kind === 'directed' ? 2 : 0), 5);
        const base = spline(unit, { kind, parameterization }).data;
        const tiny = spline(
          unit.map((v) => v * 1e-310),
          { kind, parameterization },
        ).data;
        const scale = Math.max(...Array.from(base, Math.abs));
        for (let i = 0; i < base.length; i++) expect(Math.abs(tiny[i] / 1e-310 - base[i])).toBeLessThan(1e-6 * scale);
      }
    },
  );
});
