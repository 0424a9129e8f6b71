/** Test helpers for the spline tests: a seeded PRNG, knots, Bezier derivatives, a dense solve. */

export { mulberry32 } from '../seeded-random.js';

/** n random points in [-scale, scale]^2, optionally shifted. */
export function randomPoints(rand: () => number, n: number, scale = 1, shift = 0): number[] {
  const out: number[] = [];
  for (let i = 0; i < 2 * n; i++) out.push(shift + scale * (2 * rand() - 1));
  return out;
}

export type Param = 'uniform' | 'chordal' | 'centripetal';

/** Knot intervals computed here, independently of the library (no coincident points assumed). */
export function knots(points: number[], closed: boolean, param: Param): number[] {
  const n = points.length / 2;
  const m = closed ? n : n - 1;
  const h: number[] = [];
  for (let i = 0; i < m; i++) {
    const j = (i + 1) % n;
    const c = Math.hypot(points[2 * j] - points[2 * i], points[2 * j + 1] - points[2 * i + 1]);
    h.push(param === 'uniform' ? 1 : param === 'chordal' ? c : Math.sqrt(c));
  }
  return h;
}

/** The 8 numbers (4 points) of segment k of path data. */
export function segment(data: ArrayLike<number>, k: number): number[] {
  return Array.from({ length: 8 }, (_, i) => data[6 * k + i]);
}

/** First derivative d/dt of a cubic (8 numbers) at t = 0 or 1. */
export function d1(c: number[], t: 0 | 1): [number, number] {
  return t === 0 ? [3 * (c[2] - c[0]), 3 * (c[3] - c[1])] : [3 * (c[6] - c[4]), 3 * (c[7] - c[5])];
}

/** Second derivative d2/dt2 of a cubic at t = 0 or 1. */
export function d2(c: number[], t: 0 | 1): [number, number] {
  return t === 0
    ? [6 * (c[0] - 2 * c[2] + c[4]), 6 * (c[1] - 2 * c[3] + c[5])]
    : [6 * (c[2] - 2 * c[4] + c[6]), 6 * (c[3] - 2 * c[5] + c[7])];
}

/** Dense Gaussian elimination with partial pivoting: solves A x = b for each column of B. */
export function denseSolve(A: number[][], B: number[][]): number[][] {
  const n = A.length;
  const M = A.map((row, i) => [...row, ...B[i]]);
  const w = M[0].length;
  for (let col = 0; col < n; col++) {
    let p = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(M[r][col]) > Math.abs(M[p][col])) p = r;
    [M[col], M[p]] = [M[p], M[col]];
    for (let r = col + 1; r < n; r++) {
      const f = M[r][col] / M[col][col];
      if (f === 0) continue;
      for (let c = col; c < w; c++) M[r][c] -= f * M[col][c];
    }
  }
  const X = Array.from({ length: n }, () => new Array(w - n).fill(0));
  for (let r = n - 1; r >= 0; r--) {
    for (let k = 0; k < w - n; k++) {
      let s = M[r][n + k];
      for (let c = r + 1; c < n; c++) s -= M[r][c] * X[c][k];
      X[r][k] = s / M[r][r];
    }
  }
  return X;
}

/**
 * The spline's Bezier data by a dense solve of the full system in the control points
 * (unknowns z_i, w_i of every segment), assembled from the definitions: C1 and C2 with respect
 * to the knot parameter at each inner knot (every knot when closed) and the end conditions.
 * Independent of the library's tangent formulation and recurrences.
 */
export function referenceSpline(
  input: number[],
  kind: 'natural' | 'closed' | 'directed' | 'parabolic',
  param: Param,
): number[] {
  const pts = kind === 'directed' ? input.slice(2, -2) : input;
  const n = pts.length / 2;
  const closed = kind === 'closed';
  const m = closed ? n : n - 1;
  const h = knots(pts, closed, param);
  const N = 2 * m; // unknowns: z_k at 2k, w_k at 2k+1
  const A: number[][] = [];
  const B: number[][] = [];
  const a = (i: number, c: number) => pts[2 * (((i % n) + n) % n) + c];
  const row = () => new Array(N).fill(0);
  // Knot j joins segment j-1 (ending there) and segment j (starting there).
  const first = closed ? 0 : 1;
  for (let j = first; j < (closed ? n : n - 1); j++) {
    const p = (j - 1 + m) % m;
    const q = j % m;
    const hp = h[p];
    const hq = h[q];
    // C1: (a_j - w_p)/hp = (z_q - a_j)/hq  ->  -w_p/hp - z_q/hq = -a_j/hp - a_j/hq
    let r = row();
    r[2 * p + 1] = -1 / hp;
    r[2 * q] = -1 / hq;
    A.push(r);
    B.push([0, 1].map((c) => -a(j, c) / hp - a(j, c) / hq));
    // C2: (z_p - 2w_p + a_j)/hp^2 = (a_j - 2z_q + w_q)/hq^2
    r = row();
    r[2 * p] += 1 / hp ** 2;
    r[2 * p + 1] += -2 / hp ** 2;
    r[2 * q] += 2 / hq ** 2;
    r[2 * q + 1] += -1 / hq ** 2;
    A.push(r);
    B.push([0, 1].map((c) => -a(j, c) / hp ** 2 + a(j, c) / hq ** 2));
  }
  if (!closed) {
    const L = m - 1;
    if (kind === 'natural' || (kind === 'parabolic' && n === 2)) {
      // a_0 - 2z_0 + w_0 = 0 ; z_L - 2w_L + a_{n-1} = 0
      let r = row();
      r[0] = -2;
      r[1] = 1;
      A.push(r);
      B.push([-a(0, 0), -a(0, 1)]);
      r = row();
      r[2 * L] = 1;
      r[2 * L + 1] = -2;
      A.push(r);
      B.push([-a(n - 1, 0), -a(n - 1, 1)]);
    } else if (kind === 'parabolic') {
      // a_0 - 2z_0 + w_0 = z_0 - 2w_0 + a_1  ->  -3z_0 + 3w_0 = a_1 - a_0
      let r = row();
      r[0] = -3;
      r[1] = 3;
      A.push(r);
      B.push([a(1, 0) - a(0, 0), a(1, 1) - a(0, 1)]);
      r = row();
      r[2 * L] = -3;
      r[2 * L + 1] = 3;
      A.push(r);
      B.push([a(n - 1, 0) - a(n - 2, 0), a(n - 1, 1) - a(n - 2, 1)]);
    } else {
      const g = input.slice(0, 2);
      const g2 = input.slice(-2);
      let r = row();
      r[0] = 1;
      A.push(r);
      B.push([2 * a(0, 0) - g[0], 2 * a(0, 1) - g[1]]);
      r = row();
      r[2 * L + 1] = 1;
      A.push(r);
      B.push([2 * a(n - 1, 0) - g2[0], 2 * a(n - 1, 1) - g2[1]]);
    }
  }
  const X = denseSolve(A, B);
  const data: number[] = [pts[0], pts[1]];
  for (let k = 0; k < m; k++)
    data.push(X[2 * k][0], X[2 * k][1], X[2 * k + 1][0], X[2 * k + 1][1], a(k + 1, 0), a(k + 1, 1));
  return data;
}
