/* Open splines with chordal or centripetal knots: the forward and backward passes (equations in open-system.ts). */
/* Index arithmetic in the hot loops is written (k + 2) | 0: V8 then adds without an overflow check (see open-system.ts, Speed). */
import { CENTRIPETAL, END_NATURAL, END_PARABOLIC, H_HI, H_LO, Q_HI, Q_LO } from './solver-constants.js';

/**
 * Forward elimination with knot intervals (computed here unless `pre`, then read from the h
 * slots). Returns false when the raw intervals are unusable (see open-system.ts). @internal
 */
export function forwardKnots(
  coords: Float64Array,
  off: number,
  n: number,
  knots: number,
  end: number,
  out: Float64Array,
  pre: boolean,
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
    if (centripetal) {
      sp = Math.sqrt(s);
      hp = Math.sqrt(sp);
    } else {
      sp = s;
      hp = Math.sqrt(s);
    }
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
    b0 = 2 * hp;
    c0 = hp;
    Rx = dpx;
    Ry = dpy;
  } else if (end === END_PARABOLIC) {
    b0 = hp;
    c0 = hp;
    Rx = (2 / 3) * dpx;
    Ry = (2 / 3) * dpy;
  } else {
    b0 = hp;
    c0 = 0;
    Rx = coords[off] - coords[off - 2];
    Ry = coords[off + 1] - coords[off - 1];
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
  for (let i = 1, j = off + 2, k = 6; i < n - 1; i++, j = (j + 2) | 0, k = (k + 6) | 0) {
    const x = coords[j];
    const y = coords[(j + 1) | 0];
    const dx = coords[(j + 2) | 0] - x;
    const dy = coords[(j + 3) | 0] - y;
    let h: number;
    let s: number;
    if (pre) {
      h = out[(k + 5) | 0];
      s = h * h;
    } else {
      const q = dx * dx + dy * dy;
      if (centripetal) {
        s = Math.sqrt(q);
        h = Math.sqrt(s);
      } else {
        s = q;
        h = Math.sqrt(q);
      }
      out[(k + 5) | 0] = h;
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
    out[(k + 1) | 0] = y;
    out[(k + 2) | 0] = Rx * inv;
    out[(k + 3) | 0] = Ry * inv;
    out[(k + 4) | 0] = sup * Qm * inv;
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
 * per step, sharing one division for both reciprocals (1/Q_i = Q_{i+1}/(Q_i Q_{i+1})). @internal
 */
export function forwardChordal(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): boolean {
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
    b0 = 2 * hp;
    c0 = hp;
    Rx = dpx;
    Ry = dpy;
  } else if (end === END_PARABOLIC) {
    b0 = hp;
    c0 = hp;
    Rx = (2 / 3) * dpx;
    Ry = (2 / 3) * dpy;
  } else {
    b0 = hp;
    c0 = 0;
    Rx = coords[off] - coords[off - 2];
    Ry = coords[off + 1] - coords[off - 1];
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
  // a_i carried from one step to the next.
  let x1 = coords[j],
    y1 = coords[(j + 1) | 0];
  for (; i + 1 < last; i += 2, j = (j + 4) | 0, k = (k + 12) | 0) {
    // Row i.
    const x2 = coords[(j + 2) | 0],
      y2 = coords[(j + 3) | 0];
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
    const x3 = coords[(j + 4) | 0],
      y3 = coords[(j + 5) | 0];
    const ex = x3 - x2;
    const ey = y3 - y2;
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
      Qam *= f;
      Rax *= f;
      Ray *= f;
      Qa = 1;
      Qb *= f;
      Rx *= f;
      Ry *= f;
      if (!(Qb > Q_LO && Qb < Q_HI)) {
        const e = 1 / Qb;
        Qa *= e;
        Rax *= e;
        Ray *= e;
        Qam *= e;
        Rx *= e;
        Ry *= e;
        Qb = 1;
      }
    }
    const w = 1 / (Qa * Qb);
    const ia = w * Qb;
    const ib = w * Qa;
    out[k] = x1;
    out[(k + 1) | 0] = y1;
    out[(k + 2) | 0] = Rax * ia;
    out[(k + 3) | 0] = Ray * ia;
    out[(k + 4) | 0] = sup * Qam * ia;
    out[(k + 5) | 0] = h;
    out[(k + 6) | 0] = x2;
    out[(k + 7) | 0] = y2;
    out[(k + 8) | 0] = Rx * ib;
    out[(k + 9) | 0] = Ry * ib;
    out[(k + 10) | 0] = sup2 * Qa * ib;
    out[(k + 11) | 0] = g;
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
    x1 = x3;
    y1 = y3;
  }
  for (; i < last; i++, j = (j + 2) | 0, k = (k + 6) | 0) {
    const x = coords[j];
    const y = coords[(j + 1) | 0];
    const dx = coords[(j + 2) | 0] - x;
    const dy = coords[(j + 3) | 0] - y;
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
      Qm *= f;
      Rx *= f;
      Ry *= f;
      Q = 1;
    }
    const inv = 1 / Q;
    out[k] = x;
    out[(k + 1) | 0] = y;
    out[(k + 2) | 0] = Rx * inv;
    out[(k + 3) | 0] = Ry * inv;
    out[(k + 4) | 0] = sup * Qm * inv;
    out[(k + 5) | 0] = h;
    supPrev = sup;
    hp = h;
    sp = s;
    dpx = dx;
    dpy = dy;
  }
  const kL = 6 * last;
  out[kL] = coords[off + 2 * last];
  out[kL + 1] = coords[off + 2 * last + 1];
  // Intervals out of range may have overflowed or underflowed above: then the solve is redone.
  return min > H_LO && max < H_HI && min >= (1e-12 * sum) / last;
}

/** @internal Back substitution with the knot intervals in the h slots: z_i = a_i + h_i d_i, w_{i-1} = a_i - h_{i-1} d_i. */
export function backKnots(coords: Float64Array, off: number, n: number, end: number, out: Float64Array): void {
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
    dx = (ex - h * rpx) * inv;
    dy = (ey - h * rpy) * inv;
  } else if (end === END_PARABOLIC) {
    const inv = 1 / (h * (1 - c));
    dx = ((2 / 3) * ex - h * rpx) * inv;
    dy = ((2 / 3) * ey - h * rpy) * inv;
  } else {
    dx = (coords[jL + 2] - x) / h;
    dy = (coords[jL + 3] - y) / h;
  }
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
}
