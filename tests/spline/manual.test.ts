import { describe, it, expect } from 'vitest';
import { spline } from '../../src/spline/index.js';

// The PostScript the manual prints for its "dirty trick" (the package's fixed-point arithmetic).
const PRINTED_1 = [
  0.0, 1.0, 1.26195, 1.006, 2.52391, 1.012, 3.0, 2.0, 3.47609, 2.988, 3.16669, 4.95839, 4.0, 5.0, 4.83331, 5.04161,
  6.80963, 3.15477, 8.0, 2.0, 9.19037, 0.84523, 9.59546, 0.42259, 10.0, 0.0,
];
const PRINTED_2 = [
  10.0, 3.0, 9.64455, 2.60002, 9.28911, 2.20006, 8.0, 2.0, 6.71089, 1.79994, 4.48886, 1.8, 3.0, 2.0, 1.51114, 2.2,
  0.75554, 2.6001, 0.0, 3.0,
];

describe("the manual's worked example", () => {
  it('\\spline{0 1 3 2 4 5 8 2 10 0} agrees with the printed PostScript to 3e-4', () => {
    const { closed, data } = spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]);
    expect(closed).toBe(false);
    expect(data.length).toBe(PRINTED_1.length);
    for (let i = 0; i < data.length; i++) expect(Math.abs(data[i] - PRINTED_1[i])).toBeLessThan(3e-4);
  });
  it('\\spline{10 3 8 2 3 2 0 3} agrees with the printed PostScript to 3e-4', () => {
    const { data } = spline([10, 3, 8, 2, 3, 2, 0, 3]);
    expect(data.length).toBe(PRINTED_2.length);
    for (let i = 0; i < data.length; i++) expect(Math.abs(data[i] - PRINTED_2[i])).toBeLessThan(3e-4);
  });
  it('gives the exact rational control points of the first example', () => {
    const { data } = spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]);
    // Exact arithmetic (NOTES.md): 1.261905 1.005952 2.523810 1.011905 = 53/42, 169/168, 53/21, 85/84.
    expect(data[2]).toBeCloseTo(53 / 42, 14);
    expect(data[3]).toBeCloseTo(169 / 168, 14);
    expect(data[4]).toBeCloseTo(106 / 42, 14);
    expect(data[5]).toBeCloseTo(170 / 168, 14);
  });
  it('draws four points on the unit circle as the closed spline with tangents 1/2', () => {
    const { closed, data } = spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed' });
    expect(closed).toBe(true);
    const expected = [
      1, 0, 1, 0.5, 0.5, 1, 0, 1, -0.5, 1, -1, 0.5, -1, 0, -1, -0.5, -0.5, -1, 0, -1, 0.5, -1, 1, -0.5, 1, 0,
    ];
    expect(data.length).toBe(expected.length);
    for (let i = 0; i < data.length; i++) expect(data[i]).toBeCloseTo(expected[i], 14);
  });
});

// The manual's algorithms SPLINE, CSPLINE (with f_1 = 1/4, see NOTES.md) and DSPLINE, transcribed
// literally (1-based, one coordinate at a time), then w_i = 2a_{i+1} - z_{i+1}.
function manualSpline(a: number[]): number[] {
  const n = a.length - 1; // a[1..n]
  const z = new Array(n + 2).fill(0);
  const f = new Array(n + 2).fill(0);
  f[1] = 1 / 2;
  z[1] = a[1] + 2 * a[2];
  for (let i = 2; i <= n - 1; i++) {
    z[i] = 4 * a[i] + 2 * a[i + 1] - z[i - 1] * f[i - 1];
    f[i] = 1 / (4 - f[i - 1]);
  }
  z[n] = 3 * a[n] - z[n - 1] * f[n - 1];
  f[n] = 1 / (2 - f[n - 1]);
  z[n] = z[n] * f[n];
  for (let i = n - 1; i >= 1; i--) z[i] = (z[i] - z[i + 1]) * f[i];
  return z;
}
function manualCspline(a: number[], f1 = 1 / 4): number[] {
  const n = a.length - 1;
  const z = new Array(n + 2).fill(0);
  const f = new Array(n + 2).fill(0);
  const q = new Array(n + 2).fill(0);
  f[1] = f1;
  q[1] = 1;
  z[1] = 4 * a[1] + 2 * a[2];
  f[n] = 4;
  z[n] = 4 * a[n] + 2 * a[1];
  for (let i = 2; i <= n - 1; i++) {
    z[i] = 4 * a[i] + 2 * a[i + 1] - z[i - 1] * f[i - 1];
    q[i] = -q[i - 1] * f[i - 1];
    f[i] = 1 / (4 - f[i - 1]);
    f[n] = f[n] + q[i] * q[i - 1];
    z[n] = z[n] + q[i] * z[i - 1];
  }
  q[n] = -(1 + q[n - 1]) * f[n - 1];
  z[n] = z[n] + q[n] * z[n - 1];
  f[n] = f[n] + q[n] * (1 + q[n - 1]);
  f[n] = 1 / f[n];
  z[n] = z[n] * f[n];
  for (let i = n - 1; i >= 1; i--) z[i] = (z[i] - z[i + 1] - q[i] * z[n]) * f[i];
  return z;
}
function manualDspline(a: number[]): number[] {
  const n = a.length - 2; // a[0..n+1]
  const z = new Array(n + 2).fill(0);
  const f = new Array(n + 2).fill(0);
  f[2] = 1 / 4;
  z[1] = 2 * a[1] - a[0];
  z[2] = 4 * a[2] + 2 * a[3] - z[1];
  for (let i = 3; i <= n - 1; i++) {
    z[i] = 4 * a[i] + 2 * a[i + 1] - z[i - 1] * f[i - 1];
    f[i] = 1 / (4 - f[i - 1]);
  }
  z[n] = a[n + 1];
  for (let i = n - 1; i >= 2; i--) z[i] = (z[i] - z[i + 1]) * f[i];
  return z;
}

/** Bezier data from the manual's z_i for points a_first .. a_last (one axis each). */
function fromManual(kind: 'natural' | 'closed' | 'directed', pts: number[]): number[] {
  const axis = (c: number) => {
    const a = [NaN, ...pts.filter((_, i) => i % 2 === c)];
    if (kind === 'directed') a.shift(); // a[0] is the guide
    return a;
  };
  const ax = axis(0),
    ay = axis(1);
  const solve = kind === 'natural' ? manualSpline : kind === 'closed' ? manualCspline : manualDspline;
  const zx = solve(ax),
    zy = solve(ay);
  const first = kind === 'directed' ? 1 : 1;
  const n = kind === 'directed' ? ax.length - 2 : ax.length - 1;
  const m = kind === 'closed' ? n : n - 1;
  const out = [ax[first], ay[first]];
  for (let i = 1; i <= m; i++) {
    const j = i === n ? 1 : i + 1;
    out.push(zx[i], zy[i], 2 * ax[j] - zx[j], 2 * ay[j] - zy[j], ax[j], ay[j]);
  }
  return out;
}

describe("uniform knots reproduce the manual's algorithms", () => {
  it('SPLINE, CSPLINE (f_1 = 1/4) and DSPLINE as printed, to 1e-13 relative, on random points', () => {
    let a = 7;
    const rand = () => ((a = (a * 16807) % 2147483647) / 2147483647) * 10 - 5;
    for (const kind of ['natural', 'closed', 'directed'] as const) {
      for (let c = 0; c < 50; c++) {
        const n = (kind === 'directed' ? 5 : 3) + (c % 12);
        const pts = Array.from({ length: 2 * n }, rand);
        const want = fromManual(kind, pts);
        const got = spline(pts, { kind }).data;
        expect(got.length).toBe(want.length);
        for (let i = 0; i < want.length; i++) expect(Math.abs(got[i] - want[i])).toBeLessThan(1e-13 * 20);
      }
    }
  });
  it('CSPLINE with the printed f_1 = 1/2 is wrong (NOTES.md): our closed spline differs from it by order 1', () => {
    // Four points on the unit circle; the printed algorithm's z_1 lands far from (1, 1/2).
    const pts = [1, 0, 0, 1, -1, 0, 0, -1];
    const ours = spline(pts, { kind: 'closed' }).data;
    expect(ours[2]).toBeCloseTo(1, 14);
    expect(ours[3]).toBeCloseTo(0.5, 14);
    const zx = manualCspline([NaN, 1, 0, -1, 0], 1 / 2);
    const zy = manualCspline([NaN, 0, 1, 0, -1], 1 / 2);
    expect(Math.hypot(zx[1] - ours[2], zy[1] - ours[3])).toBeGreaterThan(0.1);
    expect(manualCspline([NaN, 1, 0, -1, 0])[1]).toBeCloseTo(ours[2], 14);
  });
});
