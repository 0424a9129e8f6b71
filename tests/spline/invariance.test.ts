import { describe, it, expect } from 'vitest';
import { spline } from '../../src/spline/index.js';
import type { Parameterization } from '../../src/spline/index.js';
import { d1, d2, knots, mulberry32, randomPoints, segment } from './helpers.js';

// Long inputs exercise the solvers' steady-state loops (constant factors, the part of a closed
// spline where the border terms have underflowed to zero), which short random cases do not.
const PARAMS: Parameterization[] = ['uniform', 'chordal', 'centripetal'];
const SIZES = [50, 700, 3001];

describe('long splines', () => {
  it.each(PARAMS)('closed (%s): relabelling the points cyclically gives the same curve', (parameterization) => {
    const rand = mulberry32(51);
    for (const n of SIZES) {
      const pts = randomPoints(rand, n, 10);
      const shift = Math.floor(n / 3);
      const rotated = [...pts.slice(2 * shift), ...pts.slice(0, 2 * shift)];
      const a = spline(pts, { kind: 'closed', parameterization }).data;
      const b = spline(rotated, { kind: 'closed', parameterization }).data;
      let worst = 0;
      for (let s = 0; s < n; s++) {
        const t = (s + n - shift) % n; // segment s of a is segment t of b
        for (let q = 0; q < 8; q++) worst = Math.max(worst, Math.abs(a[6 * s + q] - b[6 * t + q]));
      }
      expect(worst).toBeLessThan(1e-11);
    }
  });
  it.each(PARAMS)('natural (%s): reversing the points reverses the curve', (parameterization) => {
    const rand = mulberry32(53);
    for (const n of SIZES) {
      const pts = randomPoints(rand, n, 10);
      const rev: number[] = [];
      for (let i = n - 1; i >= 0; i--) rev.push(pts[2 * i], pts[2 * i + 1]);
      const a = spline(pts, { parameterization }).data;
      const b = spline(rev, { parameterization }).data;
      const m = n - 1;
      let worst = 0;
      for (let s = 0; s < m; s++) {
        const t = m - 1 - s;
        for (let q = 0; q < 4; q++) {
          // Point q of segment s is point 3 - q of segment t.
          worst = Math.max(
            worst,
            Math.abs(a[6 * s + 2 * q] - b[6 * t + 2 * (3 - q)]),
            Math.abs(a[6 * s + 2 * q + 1] - b[6 * t + 2 * (3 - q) + 1]),
          );
        }
      }
      expect(worst).toBeLessThan(1e-11);
    }
  });
  it.each(['natural', 'closed', 'parabolic'] as const)(
    '%s: C1 and C2 at every knot of 3001 points, every parameterization',
    (kind) => {
      const rand = mulberry32(57);
      for (const parameterization of PARAMS) {
        const pts = randomPoints(rand, 3001, 10);
        const { data, closed } = spline(pts, { kind, parameterization });
        const h = knots(pts, closed, parameterization);
        const m = h.length;
        let worst = 0;
        for (let j = closed ? 0 : 1; j < (closed ? m : m); j++) {
          const p = (j - 1 + m) % m;
          const q = j % m;
          const A = segment(data, p);
          const B = segment(data, q);
          const u = d1(A, 1),
            v = d1(B, 0);
          const s1 = Math.max(1, Math.hypot(...u) / h[p]);
          worst = Math.max(worst, Math.abs(u[0] / h[p] - v[0] / h[q]) / s1, Math.abs(u[1] / h[p] - v[1] / h[q]) / s1);
          const e = d2(A, 1),
            f = d2(B, 0);
          const s2 = Math.max(1, Math.hypot(...e) / h[p] ** 2, Math.hypot(...f) / h[q] ** 2);
          worst = Math.max(
            worst,
            Math.abs(e[0] / h[p] ** 2 - f[0] / h[q] ** 2) / s2,
            Math.abs(e[1] / h[p] ** 2 - f[1] / h[q] ** 2) / s2,
          );
        }
        expect(worst).toBeLessThan(1e-9);
      }
    },
  );
});
