/* Closed splines with chordal or centripetal knots: forward and backward passes (the method is in cyclic-system.ts). */
/* Index arithmetic in the hot loops is written (k + 2) | 0: V8 then adds without an overflow check (see open-system.ts, Speed). */
import { CENTRIPETAL, H_HI, H_LO, Q_HI, Q_LO } from './solver-constants.js';
import { cyclic, TINY } from './cyclic-state.js';

/** @internal Forward elimination with knot intervals (computed here unless `pre`, then read from the h slots); false when they are unusable. */
export function forwardKnots(coords: Float64Array, n: number, knots: number, out: Float64Array, pre: boolean): boolean {
  const centripetal = knots === CENTRIPETAL;
  const L2 = 2 * (n - 1);
  // h_{n-1}, from a_{n-1} back to a_0, and h_0: rows n-1 and 0 need both.
  const Dlx = coords[0] - coords[L2];
  const Dly = coords[1] - coords[L2 + 1];
  const D0x = coords[2] - coords[0];
  const D0y = coords[3] - coords[1];
  let hB: number;
  let sB: number;
  let h0: number;
  let s0: number;
  if (pre) {
    hB = out[6 * n];
    sB = hB * hB;
    h0 = out[6];
    s0 = h0 * h0;
  } else {
    const qB = Dlx * Dlx + Dly * Dly;
    const q0 = D0x * D0x + D0y * D0y;
    if (centripetal) {
      sB = Math.sqrt(qB);
      hB = Math.sqrt(sB);
      s0 = Math.sqrt(q0);
      h0 = Math.sqrt(s0);
    } else {
      sB = qB;
      hB = Math.sqrt(qB);
      s0 = q0;
      h0 = Math.sqrt(q0);
    }
    out[6 * n] = hB;
    out[6] = h0;
  }
  let sum = hB + h0;
  let min = Math.min(hB, h0);
  let max = Math.max(hB, h0);
  // Row 0 times h_{n-1} h_0 (see open-system.ts): the corner h_0^2 h_{n-1} starts the border column.
  let Q = 2 * (hB + h0) * hB * h0;
  let Qm = 1;
  let Rx = s0 * Dlx + sB * D0x;
  let Ry = s0 * Dly + sB * D0y;
  let G = s0 * hB;
  let supPrev = sB * h0;
  let inv = 1 / Q;
  let rx = Rx * inv;
  let ry = Ry * inv;
  let g = G * inv;
  let c = supPrev * inv;
  out[2] = rx;
  out[3] = ry;
  out[4] = c;
  out[5] = g;
  // Row n-1's elimination for a unit leading coefficient: lam, and the sums M and P.
  let M = g;
  let Px = rx;
  let Py = ry;
  let lam = -c;
  let hp = h0;
  let sp = s0;
  let dpx = D0x;
  let dpy = D0y;
  let i = 1;
  let j = 2;
  let k = 6;
  for (; i < n - 2 && (G !== 0 || lam !== 0); i++, j = (j + 2) | 0, k = (k + 6) | 0) {
    const dx = coords[(j + 2) | 0] - coords[j];
    const dy = coords[(j + 3) | 0] - coords[(j + 1) | 0];
    let h: number;
    let s: number;
    if (pre) {
      h = out[(k + 6) | 0];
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
      out[(k + 6) | 0] = h;
      sum += h;
      min = Math.min(min, h);
      max = Math.max(max, h);
    }
    const sub = s * hp;
    const sup = sp * h;
    const Qn = 2 * (hp + h) * hp * h * Q - sub * supPrev * Qm;
    Rx = (s * dpx + sp * dx) * Q - sub * Rx;
    Ry = (s * dpy + sp * dy) * Q - sub * Ry;
    G = -sub * G;
    Qm = Q;
    Q = Qn;
    if (!(Q > Q_LO && Q < Q_HI)) {
      const f = 1 / Q;
      Qm *= f;
      Rx *= f;
      Ry *= f;
      G *= f;
      Q = 1;
    }
    inv = 1 / Q;
    rx = Rx * inv;
    ry = Ry * inv;
    g = G * inv;
    if (g < TINY && g > -TINY) {
      g = 0;
      G = 0;
    }
    c = sup * Qm * inv;
    out[(k + 2) | 0] = rx;
    out[(k + 3) | 0] = ry;
    out[(k + 4) | 0] = c;
    out[(k + 5) | 0] = g;
    M += lam * g;
    Px += lam * rx;
    Py += lam * ry;
    lam = -lam * c;
    if (lam < TINY && lam > -TINY) lam = 0;
    supPrev = sup;
    hp = h;
    sp = s;
    dpx = dx;
    dpy = dy;
  }
  cyclic.head = i;
  // The body: the border terms are exactly zero, an open spline's rows.
  if (!pre && !centripetal) {
    // Chordal knots, the common case: two rows a step sharing one division (as open-knots.ts).
    // a_i carried from one step to the next.
    let x1 = coords[j],
      y1 = coords[(j + 1) | 0];
    for (; i + 1 < n - 2; i += 2, j = (j + 4) | 0, k = (k + 12) | 0) {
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
      const x3 = coords[(j + 4) | 0],
        y3 = coords[(j + 5) | 0];
      const ex = x3 - x2;
      const ey = y3 - y2;
      const t = ex * ex + ey * ey;
      const hq = Math.sqrt(t);
      const sub2 = t * h;
      const sup2 = s * hq;
      let Qb = 2 * (h + hq) * h * hq * Qa - sub2 * sup * Qam;
      Rx = (t * dx + s * ex) * Qa - sub2 * Rax;
      Ry = (t * dy + s * ey) * Qa - sub2 * Ray;
      if (!(Qb > Q_LO && Qb < Q_HI && Qa > Q_LO && Qa < Q_HI)) {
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
      out[(k + 2) | 0] = Rax * ia;
      out[(k + 3) | 0] = Ray * ia;
      out[(k + 4) | 0] = sup * Qam * ia;
      out[(k + 6) | 0] = h;
      out[(k + 8) | 0] = Rx * ib;
      out[(k + 9) | 0] = Ry * ib;
      out[(k + 10) | 0] = sup2 * Qa * ib;
      out[(k + 12) | 0] = hq;
      sum += h + hq;
      min = Math.min(min, h, hq);
      max = Math.max(max, h, hq);
      Qm = Qa;
      Q = Qb;
      supPrev = sup2;
      hp = hq;
      sp = t;
      dpx = ex;
      dpy = ey;
      x1 = x3;
      y1 = y3;
    }
  }
  for (; i < n - 2; i++, j = (j + 2) | 0, k = (k + 6) | 0) {
    const dx = coords[(j + 2) | 0] - coords[j];
    const dy = coords[(j + 3) | 0] - coords[(j + 1) | 0];
    let h: number;
    let s: number;
    if (pre) {
      h = out[(k + 6) | 0];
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
      out[(k + 6) | 0] = h;
      sum += h;
      min = Math.min(min, h);
      max = Math.max(max, h);
    }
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
    rx = Rx * inv;
    ry = Ry * inv;
    c = sup * Qm * inv;
    out[(k + 2) | 0] = rx;
    out[(k + 3) | 0] = ry;
    out[(k + 4) | 0] = c;
    supPrev = sup;
    hp = h;
    sp = s;
    dpx = dx;
    dpy = dy;
  }
  // Row n-2 (n >= 3): its d_{n-1} entry h_{n-3}^2 h_{n-2} joins the border column.
  {
    const k = 6 * (n - 2);
    const j = L2 - 2;
    const dx = coords[(j + 2) | 0] - coords[j];
    const dy = coords[(j + 3) | 0] - coords[(j + 1) | 0];
    let h: number;
    let s: number;
    if (pre) {
      h = out[(k + 6) | 0];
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
      out[(k + 6) | 0] = h;
      sum += h;
      min = Math.min(min, h);
      max = Math.max(max, h);
    }
    const sub = s * hp;
    const sup = sp * h;
    // For n = 3 this row is row 1 and Q, Qm are still those of row 0.
    const Qn = 2 * (hp + h) * hp * h * Q - sub * supPrev * Qm;
    Rx = (s * dpx + sp * dx) * Q - sub * Rx;
    Ry = (s * dpy + sp * dy) * Q - sub * Ry;
    G = sup * Q - sub * G;
    inv = 1 / Qn;
    rx = Rx * inv;
    ry = Ry * inv;
    g = G * inv;
    out[(k + 2) | 0] = rx;
    out[(k + 3) | 0] = ry;
    out[(k + 5) | 0] = g;
    hp = h;
    sp = s;
    dpx = dx;
    dpy = dy;
  }
  if (!pre && !(min > H_LO && max < H_HI && min >= (1e-12 * sum) / n)) return false;
  // Row n-1 times h_{n-2} h_{n-1}; here hp = h_{n-2}, dp = D_{n-2}.
  const supL = sp * hB;
  const subL = sB * hp;
  const diagL = 2 * (hp + hB) * hp * hB;
  const l = supL * lam + subL;
  const mu = diagL - supL * M - l * g;
  cyclic.dx = (sB * dpx + sp * Dlx - supL * Px - l * rx) / mu;
  cyclic.dy = (sB * dpy + sp * Dly - supL * Py - l * ry) / mu;
  return true;
}

/** d_i = r_i - c_i d_{i+1} - g_i d_{n-1}, writing a_i, z_i, w_{i-1} (reading each slot first). */
export function backSubstitute(coords: Float64Array, n: number, hasKnots: boolean, out: Float64Array): void {
  const dlx = cyclic.dx;
  const dly = cyclic.dy;
  const head6 = 6 * cyclic.head;
  const kL = 6 * (n - 1);
  const hB = hasKnots ? out[6 * n] : 1; // h_{n-1}
  let h = hasKnots ? out[kL] : 1; // h_{n-2}
  let g = out[kL - 1];
  let c: number;
  const xl = coords[2 * (n - 1)];
  const yl = coords[2 * (n - 1) + 1];
  out[kL] = xl;
  out[kL + 1] = yl;
  out[kL + 2] = xl + hB * dlx;
  out[kL + 3] = yl + hB * dly;
  let k = kL - 6;
  let dx = out[(k + 2) | 0] - g * dlx;
  let dy = out[(k + 3) | 0] - g * dly;
  out[kL - 2] = xl - h * dlx;
  out[kL - 1] = yl - h * dly;
  for (let j = 2 * (n - 2); k > 0; k = (k - 6) | 0, j = (j - 2) | 0) {
    // Here d = d_i for the point i = k/6; read c_{i-1}, g_{i-1}, h_{i-1} before overwriting.
    const hb = hasKnots ? out[k] : 1;
    c = out[(k - 2) | 0];
    g = k - 6 < head6 ? out[(k - 1) | 0] : 0;
    const x = coords[j];
    const y = coords[(j + 1) | 0];
    out[k] = x;
    out[(k + 1) | 0] = y;
    out[(k + 2) | 0] = x + h * dx;
    out[(k + 3) | 0] = y + h * dy;
    out[(k - 2) | 0] = x - hb * dx;
    out[(k - 1) | 0] = y - hb * dy;
    h = hb;
    dx = out[(k - 4) | 0] - c * dx - g * dlx;
    dy = out[(k - 3) | 0] - c * dy - g * dly;
  }
  const x0 = coords[0];
  const y0 = coords[1];
  out[0] = x0;
  out[1] = y0;
  out[2] = x0 + h * dx;
  out[3] = y0 + h * dy;
  out[kL + 4] = x0 - hB * dx;
  out[kL + 5] = y0 - hB * dy;
  out[kL + 6] = x0;
  out[kL + 7] = y0;
}
