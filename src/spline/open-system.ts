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
 * - Uniform knots: the factors c_i = 1/(4 - c_{i-1}) reach their floating-point fixed point
 *   (2 - sqrt 3) within about 20 rows; from there every c_i is that same double, so the
 *   divisions stop and the factors are not stored. The result is bit for bit the textbook one.
 * - Other knots: each row is multiplied by h_{i-1} h_i (no division by h; the chordal h_i^2 is
 *   the squared chord), and the pivots p_i are carried as ratios Q_i / Q_{i-1} of the
 *   continuants Q_i = diag_i Q_{i-1} - sub_i sup_{i-1} Q_{i-2}, with the right-hand sides as
 *   R_i = r_i Q_i = rhs_i Q_{i-1} - sub_i R_{i-1}: no division on the dependency chain, one
 *   reciprocal 1/Q_i per row beside it. Q and R are rescaled together when Q leaves
 *   [1e-100, 1e100]. The raw intervals are used while they lie in [1e-30, 1e30] and none is
 *   below KNOT_FLOOR times their mean; otherwise the solve is redone with intervals normalised
 *   to mean 1 and floored (knots.ts).
 * - No scratch memory: the eliminated right-hand sides, factors and intervals live in the
 *   output buffer, in the slots of z_i, w_i and a_{i+1}, and are read just before each slot
 *   is overwritten with the final value.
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

// Slots in out for point i: r_i at 6i+2, 6i+3; c_i at 6i+4; (closed: g_i at 6i+5); h_i at 6i+6.

/**
 * Solves the open system for the n >= 2 points `coords[off ..]` (for END_DIRECTED the guides
 * are `coords[off - 2 ..]` and `coords[off + 2n ..]`) and writes the Bezier path (2 + 6(n - 1)
 * numbers) into `out`. Returns the count written.
 * @internal
 */
export function solveOpenSystem(coords: Float64Array, off: number, n: number, knots: number, end: number, out: Float64Array): number {
  if (knots === UNIFORM) {
    const settled = forwardUniform(coords, off, n, end, out);
    backUniform(coords, off, n, end, out, settled);
  } else {
    if (!forwardKnots(coords, off, n, knots, end, out, false)) {
      writeKnotIntervals(coords, off, n, false, knots, out, 6, 6, true);
      forwardKnots(coords, off, n, knots, end, out, true);
    }
    backKnots(coords, off, n, end, out);
  }
  return 2 + 6 * (n - 1);
}

/** Forward elimination for uniform knots; returns the row from which c_i is constant (not stored). */
function forwardUniform(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): number {
  const dx = coords[off + 2] - coords[off];
  const dy = coords[off + 3] - coords[off + 1];
  let c: number;
  let rx: number;
  let ry: number;
  if (end === END_NATURAL) {
    c = 0.5; rx = dx * 0.5; ry = dy * 0.5;
  } else if (end === END_PARABOLIC) {
    c = 1; rx = (2 / 3) * dx; ry = (2 / 3) * dy;
  } else {
    c = 0; rx = coords[off] - coords[off - 2]; ry = coords[off + 1] - coords[off - 1];
  }
  out[2] = rx;
  out[3] = ry;
  out[4] = c;
  let i = 1;
  let j = off + 2;
  for (; i < n - 1; i++, j += 2) {
    const next = 1 / (4 - c);
    if (next === c) break;
    c = next;
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    const k = 6 * i;
    out[k + 2] = rx;
    out[k + 3] = ry;
    out[k + 4] = c;
  }
  const settled = i;
  for (; i < n - 1; i++, j += 2) {
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    const k = 6 * i;
    out[k + 2] = rx;
    out[k + 3] = ry;
  }
  return settled;
}

/** Back substitution for uniform knots: c_i is stored below `settled`, constant from there. */
function backUniform(coords: Float64Array, off: number, n: number, end: number, out: Float64Array, settled: number): void {
  const cs = out[6 * (settled - 1) + 4];
  const L = n - 1;
  const kL = 6 * L;
  const jL = off + 2 * L;
  const x = coords[jL];
  const y = coords[jL + 1];
  // c_i is the constant cs from row settled - 1 on (that is where the iteration stood still).
  let c = L - 1 >= settled - 1 ? cs : out[kL - 2];
  const rpx = out[kL - 4];
  const rpy = out[kL - 3];
  let dx: number;
  let dy: number;
  const ex = x - coords[jL - 2];
  const ey = y - coords[jL - 1];
  if (end === END_NATURAL) {
    // d_{n-2} + 2 d_{n-1} = D_{n-2}
    const inv = 1 / (2 - c);
    dx = (ex - rpx) * inv; dy = (ey - rpy) * inv;
  } else if (end === END_PARABOLIC) {
    const inv = 1 / (1 - c);
    dx = ((2 / 3) * ex - rpx) * inv; dy = ((2 / 3) * ey - rpy) * inv;
  } else {
    dx = coords[jL + 2] - x; dy = coords[jL + 3] - y;
  }
  out[kL] = x;
  out[kL + 1] = y;
  out[kL - 2] = x - dx;
  out[kL - 1] = y - dy;
  let i = L - 1;
  let k = 6 * i;
  let j = off + 2 * i;
  // Constant factor part.
  for (; i >= settled && i > 0; i--, k -= 6, j -= 2) {
    dx = out[k + 2] - cs * dx;
    dy = out[k + 3] - cs * dy;
    const xi = coords[j];
    const yi = coords[j + 1];
    out[k] = xi;
    out[k + 1] = yi;
    out[k + 2] = xi + dx;
    out[k + 3] = yi + dy;
    out[k - 2] = xi - dx;
    out[k - 1] = yi - dy;
  }
  if (i < L - 1) c = cs;
  for (; i > 0; i--, k -= 6, j -= 2) {
    dx = out[k + 2] - c * dx;
    dy = out[k + 3] - c * dy;
    c = out[k - 2];
    const xi = coords[j];
    const yi = coords[j + 1];
    out[k] = xi;
    out[k + 1] = yi;
    out[k + 2] = xi + dx;
    out[k + 3] = yi + dy;
    out[k - 2] = xi - dx;
    out[k - 1] = yi - dy;
  }
  // i = 0
  dx = out[2] - c * dx;
  dy = out[3] - c * dy;
  out[0] = coords[off];
  out[1] = coords[off + 1];
  out[2] = coords[off] + dx;
  out[3] = coords[off + 1] + dy;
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
    hp = out[6];
    sp = hp * hp;
  } else {
    const s = dpx * dpx + dpy * dpy;
    if (centripetal) { sp = Math.sqrt(s); hp = Math.sqrt(sp); } else { sp = s; hp = Math.sqrt(s); }
    if (!(hp > H_LO && hp < H_HI)) return false;
    out[6] = hp;
  }
  let sum = hp;
  let min = hp;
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
  out[2] = Rx * inv;
  out[3] = Ry * inv;
  out[4] = c0 * inv;
  for (let i = 1, j = off + 2, k = 6; i < n - 1; i++, j += 2, k += 6) {
    const dx = coords[j + 2] - coords[j];
    const dy = coords[j + 3] - coords[j + 1];
    let h: number;
    let s: number;
    if (pre) {
      h = out[k + 6];
      s = h * h;
    } else {
      const q = dx * dx + dy * dy;
      if (centripetal) { s = Math.sqrt(q); h = Math.sqrt(s); } else { s = q; h = Math.sqrt(q); }
      if (!(h > H_LO && h < H_HI)) return false;
      out[k + 6] = h;
      sum += h;
      if (h < min) min = h;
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
    out[k + 2] = Rx * inv;
    out[k + 3] = Ry * inv;
    out[k + 4] = sup * Qm * inv;
    supPrev = sup;
    hp = h;
    sp = s;
    dpx = dx;
    dpy = dy;
  }
  if (!pre && min < (1e-12 * sum) / (n - 1)) return false;
  return true;
}

/** Back substitution with the knot intervals in the h slots. */
function backKnots(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): void {
  const L = n - 1;
  const kL = 6 * L;
  const jL = off + 2 * L;
  const x = coords[jL];
  const y = coords[jL + 1];
  let h = out[kL]; // h_{n-2}
  let c = out[kL - 2];
  const rpx = out[kL - 4];
  const rpy = out[kL - 3];
  const ex = x - coords[jL - 2];
  const ey = y - coords[jL - 1];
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
  out[kL] = x;
  out[kL + 1] = y;
  out[kL - 2] = x - h * dx;
  out[kL - 1] = y - h * dy;
  let k = kL - 6;
  let j = jL - 2;
  for (let i = L - 1; i > 0; i--, k -= 6, j -= 2) {
    dx = out[k + 2] - c * dx;
    dy = out[k + 3] - c * dy;
    const hb = out[k]; // h_{i-1}, in the a_i slot
    c = out[k - 2];
    const xi = coords[j];
    const yi = coords[j + 1];
    out[k] = xi;
    out[k + 1] = yi;
    out[k + 2] = xi + h * dx;
    out[k + 3] = yi + h * dy;
    out[k - 2] = xi - hb * dx;
    out[k - 1] = yi - hb * dy;
    h = hb;
  }
  dx = out[2] - c * dx;
  dy = out[3] - c * dy;
  out[0] = coords[off];
  out[1] = coords[off + 1];
  out[2] = coords[off] + h * dx;
  out[3] = coords[off + 1] + h * dy;
}
