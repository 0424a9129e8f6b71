/*
 * Chordal and centripetal knots: the forward and backward passes shared by open and closed
 * splines (the equations are in open.ts, the closed system's border in cyclic.ts).
 *
 * Row i of (C2) is multiplied by h_{i-1} h_i, so it holds no division by h (the chordal h_i^2
 * is the squared chord):
 *
 *     sub_i = h_i^2 h_{i-1},  diag_i = 2(h_{i-1} + h_i) h_{i-1} h_i,  sup_i = h_{i-1}^2 h_i,
 *     rhs_i = h_i^2 D_{i-1} + h_{i-1}^2 D_i.
 *
 * The pivots p_i are carried as ratios Q_i / Q_{i-1} of the continuants
 * Q_i = diag_i Q_{i-1} - sub_i sup_{i-1} Q_{i-2}, and the right-hand sides as
 * R_i = r_i Q_i = rhs_i Q_{i-1} - sub_i R_{i-1}: no division on the dependency chain, one
 * reciprocal 1/Q_i per row beside it. Q and R are rescaled together when Q leaves
 * [Q_LO, Q_HI]. The raw intervals are used while they lie in (H_LO, H_HI) and none is below
 * KNOT_FLOOR times the largest; otherwise eliminateKnots redoes the elimination with the
 * intervals normalised to mean 1 and floored (knots.ts), which the passes then read from their slots.
 *
 * One function serves every kind and parameterization, so the loops hold no branch that only
 * some of them take: V8 optimises a function for the paths it has seen, and a path taken later
 * for the first time (a closed spline after open ones) can leave a function with a long loop
 * running in its on-stack-replacement code, three times slower, for good (docs/performance.md).
 * So row 0 is set by firstRow, and the loop computes both raw intervals and reads the
 * normalised one, then chooses. One row a step: two sharing a division measured 10 to 12%
 * faster, below the 15% that would pay for a second copy of the row.
 *
 * Slots of out for point i while solving: a_i at 6i, 6i+1 (final), r_i = R_i / Q_i at 6i+2,
 * 6i+3, c_i = sup_i Q_{i-1} / Q_i at 6i+4, h_i at 6i+5 (closed: h_{n-1} at 6(n-1)+5).
 */
import type { Parameterization } from './types.js';
import { KNOT_FLOOR, writeKnotIntervals } from './knots.js';

/** Raw knot intervals outside (H_LO, H_HI) send the solve to the normalised intervals. */
const H_LO = 1e-30;
const H_HI = 1e30;
/** The continuants are kept in [Q_LO, Q_HI]. */
const Q_LO = 1e-100;
const Q_HI = 1e100;

/** How row 0 is set: an open spline's end condition, or the closed system's wrap-around row. */
export type FirstRow = 'natural' | 'parabolic' | 'directed' | 'closed';

/** Knots other than uniform. */
export type KnotKind = Exclude<Parameterization, 'uniform'>;

/** Where the passes take the intervals from: computed from the points, or stored in their slots. */
type Intervals = 'computed' | 'stored';

/**
 * Forward elimination of rows 0 .. n-2 of the n points `coords[off ..]` for chordal or
 * centripetal knots: with the raw intervals, or, when they are unusable, again with the
 * intervals normalised to mean 1 and floored (knots.ts). @internal
 */
export function eliminateKnots(
  coords: Float64Array,
  off: number,
  n: number,
  first: FirstRow,
  parameterization: KnotKind,
  out: Float64Array,
): void {
  const closed = first === 'closed';
  firstRow(coords, off, n, first, parameterization, 'computed', out);
  const extra = closed ? out[6 * n - 1] : out[5]; // h_{n-1} of a closed spline
  if (forwardKnots(coords, off, n, parameterization, 'computed', extra, out)) return;
  writeKnotIntervals(coords, out, { offset: off, count: n, closed, parameterization, start: 5, stride: 6 });
  firstRow(coords, off, n, first, parameterization, 'stored', out);
  forwardKnots(coords, off, n, parameterization, 'stored', extra, out);
}

/**
 * The interval of a chord (dx, dy) for `parameterization` (an overflow or underflow shows in the
 * range check of forwardKnots).
 */
function interval(dx: number, dy: number, parameterization: KnotKind): number {
  const c = Math.sqrt(dx * dx + dy * dy);
  return parameterization === 'centripetal' ? Math.sqrt(c) : c;
}

/**
 * Row 0 of the n points `coords[off ..]` (directed: the guide before them at `off - 2`),
 * divided by its pivot, into its slots: a_0, r_0, c_0, and h_0 (closed: also h_{n-1}), the
 * intervals computed or read from their slots.
 */
function firstRow(
  coords: Float64Array,
  off: number,
  n: number,
  first: FirstRow,
  parameterization: KnotKind,
  intervals: Intervals,
  out: Float64Array,
): void {
  const normalized = intervals === 'stored';
  const D0x = coords[off + 2] - coords[off];
  const D0y = coords[off + 3] - coords[off + 1];
  const h0 = normalized ? out[5] : interval(D0x, D0y, parameterization);
  out[5] = h0;
  out[0] = coords[off];
  out[1] = coords[off + 1];
  // Row 0, times h_0 (open) or h_{n-1} h_0 (closed): pivot Q, right-hand side R, sup_0.
  let Q = h0;
  let sup = h0;
  let Rx: number;
  let Ry: number;
  if (first === 'closed') {
    const L = off + 2 * (n - 1);
    const DBx = coords[off] - coords[L];
    const DBy = coords[off + 1] - coords[L + 1];
    const hB = normalized ? out[6 * n - 1] : interval(DBx, DBy, parameterization);
    out[6 * n - 1] = hB;
    Q = 2 * (hB + h0) * hB * h0;
    Rx = h0 * h0 * DBx + hB * hB * D0x;
    Ry = h0 * h0 * DBy + hB * hB * D0y;
    sup = hB * hB * h0;
  } else if (first === 'natural') {
    Q = 2 * h0;
    Rx = D0x;
    Ry = D0y;
  } else if (first === 'parabolic') {
    Rx = (2 / 3) * D0x;
    Ry = (2 / 3) * D0y;
  } else {
    sup = 0;
    Rx = coords[off] - coords[off - 2];
    Ry = coords[off + 1] - coords[off - 1];
  }
  const inv = 1 / Q;
  out[2] = Rx * inv;
  out[3] = Ry * inv;
  out[4] = sup * inv;
}

/**
 * Forward elimination of rows 1 .. n-2 from row 0 in its slots (firstRow), the intervals
 * computed and stored, or read from their slots. Returns false when computed intervals, these
 * and `hExtra` (another interval of the spline), are unusable.
 */
function forwardKnots(
  coords: Float64Array,
  off: number,
  n: number,
  parameterization: KnotKind,
  intervals: Intervals,
  hExtra: number,
  out: Float64Array,
): boolean {
  const normalized = intervals === 'stored';
  const centripetal = parameterization === 'centripetal';
  let hp = out[5];
  let sp = hp * hp;
  let min = Math.min(hp, hExtra);
  let max = Math.max(hp, hExtra);
  let dpx = coords[off + 2] - coords[off];
  let dpy = coords[off + 3] - coords[off + 1];
  // The pivots as continuant ratios from Q_0 = 1; P is sup_{i-1} Q_{i-2}.
  let Q = 1;
  let P = out[4];
  let Rx = out[2];
  let Ry = out[3];
  for (let i = 1, j = off + 2, k = 6; i < n - 1; i++, j = (j + 2) | 0, k = (k + 6) | 0) {
    const x = coords[j];
    const y = coords[(j + 1) | 0];
    const dx = coords[(j + 2) | 0] - x;
    const dy = coords[(j + 3) | 0] - y;
    // Both raw intervals and the normalised one, then the choice (no branch, see above).
    const q = dx * dx + dy * dy;
    const c = Math.sqrt(q);
    const r = Math.sqrt(c);
    const hn = out[(k + 5) | 0];
    const sn = hn * hn;
    const h = normalized ? hn : centripetal ? r : c;
    const s = normalized ? sn : centripetal ? c : q;
    out[(k + 5) | 0] = h;
    min = Math.min(min, h);
    max = Math.max(max, h);
    const sub = s * hp;
    const sup = sp * h;
    const Qn = 2 * (hp + h) * hp * h * Q - sub * P;
    Rx = (s * dpx + sp * dx) * Q - sub * Rx;
    Ry = (s * dpy + sp * dy) * Q - sub * Ry;
    P = sup * Q;
    Q = Qn;
    if (!(Q > Q_LO && Q < Q_HI)) {
      const f = 1 / Q;
      P *= f;
      Rx *= f;
      Ry *= f;
      Q = 1;
    }
    const inv = 1 / Q;
    out[k] = x;
    out[(k + 1) | 0] = y;
    out[(k + 2) | 0] = Rx * inv;
    out[(k + 3) | 0] = Ry * inv;
    out[(k + 4) | 0] = P * inv;
    hp = h;
    sp = s;
    dpx = dx;
    dpy = dy;
  }
  const kL = 6 * (n - 1);
  const jL = off + 2 * (n - 1);
  out[kL] = coords[jL];
  out[kL + 1] = coords[jL + 1];
  return normalized || (min > H_LO && max < H_HI && min >= KNOT_FLOOR * max);
}

/**
 * Back substitution d_i = r_i - c_i d_{i+1} from d_{n-1} = (dx, dy) down to d_0, writing
 * z_i = a_i + h_i d_i and w_{i-1} = a_i - h_{i-1} d_i over the slots it reads (each just before
 * it overwrites it). It leaves d_0 in the slot of a_0, for the caller to finish the path. @internal
 */
export function backKnots(n: number, dx0: number, dy0: number, out: Float64Array): void {
  let dx = +dx0; // a number, not a boxed parameter (see forwardUniform in uniform.ts)
  let dy = +dy0;
  const kL = 6 * (n - 1);
  const x = out[kL];
  const y = out[kL + 1];
  let h = out[kL - 1]; // h_{n-2}
  let c = out[kL - 2]; // c_{n-2}
  out[kL - 2] = x - h * dx;
  out[kL - 1] = y - h * dy;
  for (let k = kL - 6; k > 0; k = (k - 6) | 0) {
    dx = out[(k + 2) | 0] - c * dx;
    dy = out[(k + 3) | 0] - c * dy;
    const hb = out[(k - 1) | 0]; // h_{i-1}, in the w_{i-1} slot
    c = out[(k - 2) | 0];
    const xi = out[k];
    const yi = out[(k + 1) | 0];
    out[(k + 2) | 0] = xi + h * dx;
    out[(k + 3) | 0] = yi + h * dy;
    out[(k - 2) | 0] = xi - hb * dx;
    out[(k - 1) | 0] = yi - hb * dy;
    h = hb;
  }
  dx = out[2] - c * dx;
  dy = out[3] - c * dy;
  out[2] = out[0] + h * dx;
  out[3] = out[1] + h * dy;
  out[0] = dx;
  out[1] = dy;
}
