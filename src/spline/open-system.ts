/*
 * The spline equations for unequal knot intervals, and their solution for open curves.
 *
 * Points a_0 .. a_{n-1} (0-based here; the manual counts from 1). Segment i runs from a_i to
 * a_{i+1} with control points z_i, w_i over a knot interval h_i: the global parameter is
 * s = s_i + h_i t, 0 <= t <= 1, and d/ds = (1/h_i) d/dt. Let d_i be one third of the tangent
 * dP/ds at knot i, and put
 *
 *     z_i = a_i + h_i d_i,        w_i = a_{i+1} - h_i d_{i+1}.                       (C1)
 *
 * Then dP/ds = 3(z_i - a_i)/h_i = 3 d_i at the start of segment i and 3(a_{i+1} - w_i)/h_i =
 * 3 d_{i+1} at its end: the curve is C1 whatever the d_i. With D_i = a_{i+1} - a_i and
 * u_i = D_i / h_i the second derivatives at the two ends of segment i are
 *
 *     P''(s_i+)     = 6(a_i - 2z_i + w_i)/h_i^2     = 6(u_i - 2d_i - d_{i+1}) / h_i,
 *     P''(s_{i+1}-) = 6(z_i - 2w_i + a_{i+1})/h_i^2 = 6(d_i + 2d_{i+1} - u_i) / h_i.
 *
 * C2 at an inner knot i, P''(s_i-) = P''(s_i+), multiplied by h_{i-1} h_i, is
 *
 *     h_i d_{i-1} + 2(h_{i-1} + h_i) d_i + h_{i-1} d_{i+1} = h_i u_{i-1} + h_{i-1} u_i.  (C2)
 *
 * End conditions:
 *   natural    P''(s_0) = 0, P''(s_{n-1}) = 0:   2d_0 + d_1 = u_0,   d_{n-2} + 2d_{n-1} = u_{n-2}
 *   directed   guides g, g' before and after the points, z_0 = 2a_0 - g, w_{n-2} = 2a_{n-1} - g':
 *              d_0 = (a_0 - g)/h_0,   d_{n-1} = (g' - a_{n-1})/h_{n-2}
 *   parabolic  P''' = 0 on the first and last segments, i.e. P''(s_0+) = P''(s_1-):
 *              d_0 + d_1 = 2u_0/3,   d_{n-2} + d_{n-1} = 2u_{n-2}/3
 *   closed     (C2) at every knot, indices modulo n (h_{n-1} and D_{n-1} from a_{n-1} to a_0).
 *
 * Uniform knots (every h_i = 1) with d_i = z_i - a_i turn these into exactly the manual's
 * equations: (C2) is d_{i-1} + 4d_i + d_{i+1} = a_{i+1} - a_{i-1}, i.e. (*)
 * z_{i-1} + 4z_i + z_{i+1} = 4a_i + 2a_{i+1}; natural is (**) 2z_0 + z_1 = a_0 + 2a_1,
 * z_{n-2} + 2z_{n-1} = 3a_{n-1} (where z_{n-1} := 2a_{n-1} - w_{n-2}); directed is (***)
 * z_0 = 2a_0 - g, z_{n-1} = g'; parabolic is z_0 + z_1 = (a_0 + 5a_1)/3 and its mirror.
 *
 * We solve for the d_i rather than the z_i: the system is then invariant under translation
 * (coordinates of 1e12 with unit spacing lose nothing) and a tiny interval cannot blow up z.
 *
 * Solution: Gaussian elimination without pivoting (the Thomas algorithm), as the manual's
 * SPLINE. The inner rows are strictly diagonally dominant (2(h_{i-1} + h_i) > h_i + h_{i-1}),
 * so are the natural and directed end rows. The parabolic end rows (1 1) are not, but after
 * eliminating the first one the next pivot is 2h_0 + h_1 > h_0, and every later pivot p_i
 * exceeds h_{i-1}, so the last pivot 1 - h_{n-3}/p_{n-2} is above 1/2: the elimination is stable.
 *
 * Speed (the editor solves on every pointer move):
 * - Uniform knots: the factors c_i = 1/(4 - c_{i-1}) depend only on the end condition and
 *   reach their floating-point fixed point (2 - sqrt 3) within about 20 rows; they are tabled
 *   once (settleTable) and constant from there, so the uniform solve divides only at the ends.
 *   With a constant factor the two recurrences are stepped two rows at a time,
 *   r_{i+1} = c b_{i+1} - c^2 b_i + c^2 r_{i-1}, halving their dependency chains.
 * - Other knots: each row is multiplied by h_{i-1} h_i (no division by h; the chordal h_i^2 is
 *   the squared chord), and the pivots p_i are carried as ratios Q_i / Q_{i-1} of the
 *   continuants Q_i = diag_i Q_{i-1} - sub_i sup_{i-1} Q_{i-2}, with the right-hand sides as
 *   R_i = r_i Q_i = rhs_i Q_{i-1} - sub_i R_{i-1}: no division on the dependency chain, one
 *   reciprocal 1/Q_i per row beside it. Q and R are rescaled together when Q leaves
 *   [1e-100, 1e100]. The raw intervals are used while they lie in [1e-30, 1e30] and none is
 *   below KNOT_FLOOR times their mean; otherwise the solve is redone with intervals normalised
 *   to mean 1 and floored (knots.ts).
 * - No scratch memory: the forward pass writes the points a_i into place and keeps r_i, c_i
 *   and h_i in the slots of z_i and w_i; the backward pass reads each slot just before it
 *   overwrites it with the final control point.
 */
import { writeKnotIntervals } from './knots.js';

/** End conditions of an open spline. @internal */
export const END_NATURAL = 0;
/** @internal */
export const END_PARABOLIC = 1;
/** @internal */
export const END_DIRECTED = 2;
/** Parameterizations as numbers inside the solvers. @internal */
export const UNIFORM = 0;
/** @internal */
export const CHORDAL = 1;
/** @internal */
export const CENTRIPETAL = 2;

/** Raw knot intervals outside this range send the solve to the normalised path. */
const H_LO = 1e-30;
const H_HI = 1e30;
const Q_LO = 1e-100;
const Q_HI = 1e100;

/**
 * c_0, c_1, ... for uniform knots, c_i = 1/(4 - c_{i-1}), up to the first repeated value (its
 * floating-point fixed point): c_i = table[min(i, length - 1)]. @internal
 */
export function settleTable(c0: number): Float64Array {
  const v = [c0];
  let c = c0;
  for (;;) {
    const next = 1 / (4 - c);
    if (next === c) break;
    v.push(next);
    c = next;
    if (v.length > 500) throw new Error('settleTable: no fixed point'); // cannot happen: a contraction by 0.07
  }
  return Float64Array.from(v);
}

/** First-row factor c_0 of each end condition (natural 2d_0 + d_1, parabolic d_0 + d_1, directed d_0). */
const TABLES = [settleTable(0.5), settleTable(1), settleTable(0)];

// Slots in out for point i while solving: a_i at 6i, 6i+1 (final); r_i at 6i+2, 6i+3;
// c_i at 6i+4 (knots only); h_i at 6i+5.

/**
 * Solves the open system for the n >= 2 points `coords[off ..]` (for END_DIRECTED the guides
 * are `coords[off - 2 ..]` and `coords[off + 2n ..]`) and writes the Bezier path (2 + 6(n - 1)
 * numbers) into `out`. Returns the count written.
 * @internal
 */
export function solveOpenSystem(coords: Float64Array, off: number, n: number, knots: number, end: number, out: Float64Array): number {
  if (knots === UNIFORM) {
    forwardUniform(coords, off, n, end, out);
    backUniform(coords, off, n, end, out);
  } else {
    const fast = knots === CHORDAL ? forwardChordal(coords, off, n, end, out) : forwardKnots(coords, off, n, knots, end, out, false);
    if (!fast) {
      writeKnotIntervals(coords, off, n, false, knots, out, 5, 6, true);
      forwardKnots(coords, off, n, knots, end, out, true);
    }
    backKnots(coords, off, n, end, out);
  }
  return 2 + 6 * (n - 1);
}

/** Forward elimination for uniform knots: r_i = (b_i - r_{i-1}) c_i, b_i = a_{i+1} - a_{i-1}. */
function forwardUniform(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): void {
  const table = TABLES[end];
  const T = table.length;
  let rx: number;
  let ry: number;
  if (end === END_NATURAL) {
    rx = (coords[off + 2] - coords[off]) * 0.5;
    ry = (coords[off + 3] - coords[off + 1]) * 0.5;
  } else if (end === END_PARABOLIC) {
    rx = (2 / 3) * (coords[off + 2] - coords[off]);
    ry = (2 / 3) * (coords[off + 3] - coords[off + 1]);
  } else {
    rx = coords[off] - coords[off - 2];
    ry = coords[off + 1] - coords[off - 1];
  }
  out[0] = coords[off];
  out[1] = coords[off + 1];
  out[2] = rx;
  out[3] = ry;
  const last = n - 1;
  let i = 1;
  let j = off + 2;
  let k = 6;
  for (; i < last && i < T; i++, j += 2, k += 6) {
    const c = table[i];
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    out[k] = coords[j];
    out[k + 1] = coords[j + 1];
    out[k + 2] = rx;
    out[k + 3] = ry;
  }
  const c = table[T - 1];
  const c2 = c * c;
  for (; i + 1 < last; i += 2, j += 4, k += 12) {
    const x0 = coords[j - 2], y0 = coords[j - 1];
    const x1 = coords[j], y1 = coords[j + 1];
    const x2 = coords[j + 2], y2 = coords[j + 3];
    const x3 = coords[j + 4], y3 = coords[j + 5];
    const tx = c * (x2 - x0);
    const ty = c * (y2 - y0);
    const sx = tx - c * rx;
    const sy = ty - c * ry;
    rx = (c * (x3 - x1) - c * tx) + c2 * rx;
    ry = (c * (y3 - y1) - c * ty) + c2 * ry;
    out[k] = x1;
    out[k + 1] = y1;
    out[k + 2] = sx;
    out[k + 3] = sy;
    out[k + 6] = x2;
    out[k + 7] = y2;
    out[k + 8] = rx;
    out[k + 9] = ry;
  }
  for (; i < last; i++, j += 2, k += 6) {
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    out[k] = coords[j];
    out[k + 1] = coords[j + 1];
    out[k + 2] = rx;
    out[k + 3] = ry;
  }
  out[6 * last] = coords[off + 2 * last];
  out[6 * last + 1] = coords[off + 2 * last + 1];
}

/** Back substitution for uniform knots: d_i = r_i - c_i d_{i+1}, z_i = a_i + d_i, w_{i-1} = a_i - d_i. */
function backUniform(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): void {
  const table = TABLES[end];
  const T = table.length;
  const cs = table[T - 1];
  const L = n - 1;
  const kL = 6 * L;
  const jL = off + 2 * L;
  const x = coords[jL];
  const y = coords[jL + 1];
  const cl = table[Math.min(L - 1, T - 1)];
  const rpx = out[kL - 4];
  const rpy = out[kL - 3];
  const ex = x - coords[jL - 2];
  const ey = y - coords[jL - 1];
  let dx: number;
  let dy: number;
  if (end === END_NATURAL) {
    // d_{n-2} + 2 d_{n-1} = D_{n-2}
    const inv = 1 / (2 - cl);
    dx = (ex - rpx) * inv; dy = (ey - rpy) * inv;
  } else if (end === END_PARABOLIC) {
    const inv = 1 / (1 - cl);
    dx = ((2 / 3) * ex - rpx) * inv; dy = ((2 / 3) * ey - rpy) * inv;
  } else {
    dx = coords[jL + 2] - x; dy = coords[jL + 3] - y;
  }
  out[kL - 2] = x - dx;
  out[kL - 1] = y - dy;
  let i = L - 1;
  let k = 6 * i;
  let j = off + 2 * i;
  const cs2 = cs * cs;
  // Two rows at a time where c is constant: d_{i-1} = r_{i-1} - c r_i + c^2 d_{i+1}.
  for (; i - 1 >= T && i - 1 >= 1; i -= 2, k -= 12, j -= 4) {
    const r1x = out[k + 2], r1y = out[k + 3];
    const r0x = out[k - 4], r0y = out[k - 3];
    const ax = out[k], ay = out[k + 1];
    const bx = out[k - 6], by = out[k - 5];
    const ux = r1x - cs * dx;
    const uy = r1y - cs * dy;
    dx = (r0x - cs * r1x) + cs2 * dx;
    dy = (r0y - cs * r1y) + cs2 * dy;
    out[k + 2] = ax + ux;
    out[k + 3] = ay + uy;
    out[k - 2] = ax - ux;
    out[k - 1] = ay - uy;
    out[k - 4] = bx + dx;
    out[k - 3] = by + dy;
    out[k - 8] = bx - dx;
    out[k - 7] = by - dy;
  }
  for (; i > 0; i--, k -= 6, j -= 2) {
    const c = i < T ? table[i] : cs;
    dx = out[k + 2] - c * dx;
    dy = out[k + 3] - c * dy;
    const ax = out[k], ay = out[k + 1];
    out[k + 2] = ax + dx;
    out[k + 3] = ay + dy;
    out[k - 2] = ax - dx;
    out[k - 1] = ay - dy;
  }
  dx = out[2] - table[0] * dx;
  dy = out[3] - table[0] * dy;
  out[2] = out[0] + dx;
  out[3] = out[1] + dy;
}

/**
 * Forward elimination with knot intervals (computed here unless `pre`, then read from the h
 * slots). Returns false when the raw intervals are unusable (see the file comment).
 */
function forwardKnots(
  coords: Float64Array, off: number, n: number, knots: number, end: number, out: Float64Array, pre: boolean,
): boolean {
  const centripetal = knots === CENTRIPETAL;
  let dpx = coords[off + 2] - coords[off];
  let dpy = coords[off + 3] - coords[off + 1];
  let hp: number;
  let sp: number;
  if (pre) {
    hp = out[5];
    sp = hp * hp;
  } else {
    const s = dpx * dpx + dpy * dpy;
    if (centripetal) { sp = Math.sqrt(s); hp = Math.sqrt(sp); } else { sp = s; hp = Math.sqrt(s); }
    out[5] = hp;
  }
  let sum = hp;
  let min = hp;
  let max = hp;
  // First row times h_0.
  let b0: number;
  let c0: number;
  let Rx: number;
  let Ry: number;
  if (end === END_NATURAL) {
    b0 = 2 * hp; c0 = hp; Rx = dpx; Ry = dpy;
  } else if (end === END_PARABOLIC) {
    b0 = hp; c0 = hp; Rx = (2 / 3) * dpx; Ry = (2 / 3) * dpy;
  } else {
    b0 = hp; c0 = 0; Rx = coords[off] - coords[off - 2]; Ry = coords[off + 1] - coords[off - 1];
  }
  let Qm = 1;
  let Q = b0;
  let supPrev = c0;
  let inv = 1 / Q;
  out[0] = coords[off];
  out[1] = coords[off + 1];
  out[2] = Rx * inv;
  out[3] = Ry * inv;
  out[4] = c0 * inv;
  for (let i = 1, j = off + 2, k = 6; i < n - 1; i++, j += 2, k += 6) {
    const x = coords[j];
    const y = coords[j + 1];
    const dx = coords[j + 2] - x;
    const dy = coords[j + 3] - y;
    let h: number;
    let s: number;
    if (pre) {
      h = out[k + 5];
      s = h * h;
    } else {
      const q = dx * dx + dy * dy;
      if (centripetal) { s = Math.sqrt(q); h = Math.sqrt(s); } else { s = q; h = Math.sqrt(q); }
      out[k + 5] = h;
      sum += h;
      min = Math.min(min, h);
      max = Math.max(max, h);
    }
    // Row i times h_{i-1} h_i: sub = h_i^2 h_{i-1}, diag = 2(h_{i-1} + h_i) h_{i-1} h_i,
    // sup = h_{i-1}^2 h_i, rhs = h_i^2 D_{i-1} + h_{i-1}^2 D_i.
    const sub = s * hp;
    const sup = sp * h;
    const Qn = 2 * (hp + h) * hp * h * Q - sub * supPrev * Qm;
    Rx = (s * dpx + sp * dx) * Q - sub * Rx;
    Ry = (s * dpy + sp * dy) * Q - sub * Ry;
    Qm = Q;
    Q = Qn;
    if (!(Q > Q_LO && Q < Q_HI)) {
      const f = 1 / Q;
      Qm *= f;
      Rx *= f;
      Ry *= f;
      Q = 1;
    }
    inv = 1 / Q;
    out[k] = x;
    out[k + 1] = y;
    out[k + 2] = Rx * inv;
    out[k + 3] = Ry * inv;
    out[k + 4] = sup * Qm * inv;
    supPrev = sup;
    hp = h;
    sp = s;
    dpx = dx;
    dpy = dy;
  }
  const kL = 6 * (n - 1);
  out[kL] = coords[off + 2 * (n - 1)];
  out[kL + 1] = coords[off + 2 * (n - 1) + 1];
  return pre || (min > H_LO && max < H_HI && min >= (1e-12 * sum) / (n - 1));
}

/**
 * `forwardKnots` for chordal knots computed on the fly, the common case, specialised: two rows
 * per step, sharing one division for both reciprocals (1/Q_i = Q_{i+1}/(Q_i Q_{i+1})).
 */
function forwardChordal(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): boolean {
  let dpx = coords[off + 2] - coords[off];
  let dpy = coords[off + 3] - coords[off + 1];
  let sp = dpx * dpx + dpy * dpy;
  let hp = Math.sqrt(sp);
  out[5] = hp;
  let sum = hp;
  let min = hp;
  let max = hp;
  let b0: number;
  let c0: number;
  let Rx: number;
  let Ry: number;
  if (end === END_NATURAL) {
    b0 = 2 * hp; c0 = hp; Rx = dpx; Ry = dpy;
  } else if (end === END_PARABOLIC) {
    b0 = hp; c0 = hp; Rx = (2 / 3) * dpx; Ry = (2 / 3) * dpy;
  } else {
    b0 = hp; c0 = 0; Rx = coords[off] - coords[off - 2]; Ry = coords[off + 1] - coords[off - 1];
  }
  let Qm = 1;
  let Q = b0;
  let supPrev = c0;
  const inv0 = 1 / Q;
  out[0] = coords[off];
  out[1] = coords[off + 1];
  out[2] = Rx * inv0;
  out[3] = Ry * inv0;
  out[4] = c0 * inv0;
  const last = n - 1;
  let i = 1;
  let j = off + 2;
  let k = 6;
  for (; i + 1 < last; i += 2, j += 4, k += 12) {
    // Row i.
    const x1 = coords[j], y1 = coords[j + 1];
    const x2 = coords[j + 2], y2 = coords[j + 3];
    const dx = x2 - x1;
    const dy = y2 - y1;
    const s = dx * dx + dy * dy;
    const h = Math.sqrt(s);
    const sub = s * hp;
    const sup = sp * h;
    let Qa = 2 * (hp + h) * hp * h * Q - sub * supPrev * Qm;
    let Rax = (s * dpx + sp * dx) * Q - sub * Rx;
    let Ray = (s * dpy + sp * dy) * Q - sub * Ry;
    let Qam = Q;
    // Row i + 1.
    const ex = coords[j + 4] - x2;
    const ey = coords[j + 5] - y2;
    const t = ex * ex + ey * ey;
    const g = Math.sqrt(t);
    const sub2 = t * h;
    const sup2 = s * g;
    let Qb = 2 * (h + g) * h * g * Qa - sub2 * sup * Qam;
    Rx = (t * dx + s * ex) * Qa - sub2 * Rax;
    Ry = (t * dy + s * ey) * Qa - sub2 * Ray;
    if (!(Qb > Q_LO && Qb < Q_HI && Qa > Q_LO && Qa < Q_HI)) {
      // Rescale both rows' continuants (the stored values are ratios, unchanged).
      const f = 1 / Qa;
      Qam *= f; Rax *= f; Ray *= f; Qa = 1; Qb *= f; Rx *= f; Ry *= f;
      if (!(Qb > Q_LO && Qb < Q_HI)) {
        const e = 1 / Qb;
        Qa *= e; Rax *= e; Ray *= e; Qam *= e; Rx *= e; Ry *= e; Qb = 1;
      }
    }
    const w = 1 / (Qa * Qb);
    const ia = w * Qb;
    const ib = w * Qa;
    out[k] = x1;
    out[k + 1] = y1;
    out[k + 2] = Rax * ia;
    out[k + 3] = Ray * ia;
    out[k + 4] = sup * Qam * ia;
    out[k + 5] = h;
    out[k + 6] = x2;
    out[k + 7] = y2;
    out[k + 8] = Rx * ib;
    out[k + 9] = Ry * ib;
    out[k + 10] = sup2 * Qa * ib;
    out[k + 11] = g;
    sum += h + g;
    min = Math.min(min, h, g);
    max = Math.max(max, h, g);
    Qm = Qa;
    Q = Qb;
    supPrev = sup2;
    hp = g;
    sp = t;
    dpx = ex;
    dpy = ey;
  }
  for (; i < last; i++, j += 2, k += 6) {
    const x = coords[j];
    const y = coords[j + 1];
    const dx = coords[j + 2] - x;
    const dy = coords[j + 3] - y;
    const s = dx * dx + dy * dy;
    const h = Math.sqrt(s);
    sum += h;
    min = Math.min(min, h);
    max = Math.max(max, h);
    const sub = s * hp;
    const sup = sp * h;
    const Qn = 2 * (hp + h) * hp * h * Q - sub * supPrev * Qm;
    Rx = (s * dpx + sp * dx) * Q - sub * Rx;
    Ry = (s * dpy + sp * dy) * Q - sub * Ry;
    Qm = Q;
    Q = Qn;
    if (!(Q > Q_LO && Q < Q_HI)) {
      const f = 1 / Q;
      Qm *= f; Rx *= f; Ry *= f; Q = 1;
    }
    const inv = 1 / Q;
    out[k] = x;
    out[k + 1] = y;
    out[k + 2] = Rx * inv;
    out[k + 3] = Ry * inv;
    out[k + 4] = sup * Qm * inv;
    out[k + 5] = h;
    supPrev = sup; hp = h; sp = s; dpx = dx; dpy = dy;
  }
  const kL = 6 * last;
  out[kL] = coords[off + 2 * last];
  out[kL + 1] = coords[off + 2 * last + 1];
  // Intervals out of range may have overflowed or underflowed above: then the solve is redone.
  return min > H_LO && max < H_HI && min >= (1e-12 * sum) / last;
}

/** Back substitution with the knot intervals in the h slots: z_i = a_i + h_i d_i, w_{i-1} = a_i - h_{i-1} d_i. */
function backKnots(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): void {
  const L = n - 1;
  const kL = 6 * L;
  const jL = off + 2 * L;
  const x = out[kL];
  const y = out[kL + 1];
  let h = out[kL - 1]; // h_{n-2}
  let c = out[kL - 2];
  const rpx = out[kL - 4];
  const rpy = out[kL - 3];
  const ex = x - out[kL - 6];
  const ey = y - out[kL - 5];
  let dx: number;
  let dy: number;
  // Last row times h_{n-2}.
  if (end === END_NATURAL) {
    const inv = 1 / (h * (2 - c));
    dx = (ex - h * rpx) * inv; dy = (ey - h * rpy) * inv;
  } else if (end === END_PARABOLIC) {
    const inv = 1 / (h * (1 - c));
    dx = ((2 / 3) * ex - h * rpx) * inv; dy = ((2 / 3) * ey - h * rpy) * inv;
  } else {
    dx = (coords[jL + 2] - x) / h; dy = (coords[jL + 3] - y) / h;
  }
  out[kL - 2] = x - h * dx;
  out[kL - 1] = y - h * dy;
  for (let k = kL - 6; k > 0; k -= 6) {
    dx = out[k + 2] - c * dx;
    dy = out[k + 3] - c * dy;
    const hb = out[k - 1]; // h_{i-1}, in the w_{i-1} slot
    c = out[k - 2];
    const xi = out[k];
    const yi = out[k + 1];
    out[k + 2] = xi + h * dx;
    out[k + 3] = yi + h * dy;
    out[k - 2] = xi - hb * dx;
    out[k - 1] = yi - hb * dy;
    h = hb;
  }
  dx = out[2] - c * dx;
  dy = out[3] - c * dy;
  out[2] = out[0] + h * dx;
  out[3] = out[1] + h * dy;
}
