/*
 * The closed spline: equations (C2) of open-system.ts at every knot, indices modulo n,
 *
 *     h_i d_{i-1} + 2(h_{i-1} + h_i) d_i + h_{i-1} d_{i+1} = h_i u_{i-1} + h_{i-1} u_i,
 *
 * a cyclic tridiagonal system (uniform: the manual's matrix, 4 on the diagonal, 1 beside it and
 * in the corners). It is solved exactly by bordered Gaussian elimination, which is what the
 * manual's CSPLINE does (with f_1 = 1/4; the printed 1/2 is wrong, see NOTES.md): d_{n-1} is
 * the border unknown. Eliminating down rows 0 .. n-2 leaves each as
 *
 *     d_i + c_i d_{i+1} + g_i d_{n-1} = r_i        (row n-2: d_{n-2} + g_{n-2} d_{n-1} = r_{n-2}),
 *
 * where the border column g starts as h_0 in row 0 (the corner) and gets h_{n-3} in row n-2.
 * Row n-1 is eliminated along the way (its leading coefficient is lambda_{i+1} = -lambda_i c_i,
 * and its own sub-diagonal entry joins it at column n-2), which leaves mu d_{n-1} = rho; then one back substitution
 * d_i = r_i - c_i d_{i+1} - g_i d_{n-1} gives every d_i. Two passes, as for an open spline.
 * The matrix is strictly diagonally dominant, so no pivoting is needed. As in open-system.ts,
 * rows are multiplied by h_{i-1} h_i for unequal knots and the pivots are carried as continuant
 * ratios; row n-1's coefficients involve h_{n-2}, which is known only at the end, so its
 * elimination is accumulated for a unit leading coefficient and scaled at the end (it is linear).
 * Two points: both tangents are zero (the right-hand sides cancel), the path runs straight
 * there and back with its control points on the points.
 */
import { writeKnotIntervals } from './knots.js';
import { UNIFORM, CENTRIPETAL, settleTable } from './open-system.js';

const H_LO = 1e-30;
const H_HI = 1e30;
const Q_LO = 1e-100;
const Q_HI = 1e100;

/** Result of the forward pass: d_{n-1}. Module state, so that nothing is allocated. */
let dLastX = 0;
let dLastY = 0;

/**
 * Solves the cyclic system for n >= 2 points `coords[0 ..]` and writes the closed Bezier path
 * (2 + 6n numbers, ending at the first point) into `out`. Returns the count written.
 * Slots for point i while solving: r_i at 6i+2, 6i+3, c_i at 6i+4, g_i at 6i+5, h_i at 6i+6.
 * @internal
 */
export function solveCyclicSystem(coords: Float64Array, n: number, knots: number, out: Float64Array): number {
  if (n === 2) {
    for (let k = 0; k < 14; k += 2) {
      const j = k >= 4 && k <= 8 ? 2 : 0;
      out[k] = coords[j];
      out[k + 1] = coords[j + 1];
    }
    return 14;
  }
  if (knots === UNIFORM) {
    forwardUniform(coords, n, out);
    backUniform(n, out);
    return 2 + 6 * n;
  }
  if (!forwardKnots(coords, n, knots, out, false)) {
    writeKnotIntervals(coords, 0, n, true, knots, out, 6, 6, true);
    forwardKnots(coords, n, knots, out, true);
  }
  backSubstitute(coords, n, true, out);
  return 2 + 6 * n;
}

const CLOSED_TABLE = settleTable(0.25);

/**
 * Rows below HEAD carry a border coefficient g_i or a leading coefficient lambda of row n-1;
 * both decay geometrically (by about 1/4 a row). Once one falls below TINY = 2^-400 (1e-120,
 * relative to its start at about 1) it is set to zero, and from HEAD on, where both are zero,
 * the rows are solved as an open spline's. What is dropped lies some hundred orders of
 * magnitude below the rounding error, and the products never reach the subnormal range, where
 * this CPU's arithmetic is a hundred times slower.
 */
const TINY = 2 ** -400;

let HEAD = 0;

/** Uniform knots: c_i from the table, a_i written into place, r_i and g_i kept in the z, w slots. */
function forwardUniform(coords: Float64Array, n: number, out: Float64Array): void {
  const table = CLOSED_TABLE;
  const T = table.length;
  const cs = table[T - 1];
  const L2 = 2 * (n - 1);
  // Row 0: d_{n-1} + 4 d_0 + d_1 = a_1 - a_{n-1}.
  let c = 0.25;
  let g = 0.25;
  let rx = (coords[2] - coords[L2]) * 0.25;
  let ry = (coords[3] - coords[L2 + 1]) * 0.25;
  out[0] = coords[0]; out[1] = coords[1];
  out[2] = rx; out[3] = ry; out[5] = g;
  // Row n-1 (d_0 + d_{n-2} + 4 d_{n-1} = a_0 - a_{n-2}), eliminated as we go.
  let mu = 4 - g;
  let rhox = coords[0] - coords[L2 - 2] - rx;
  let rhoy = coords[1] - coords[L2 - 1] - ry;
  let lam = -c;
  let i = 1;
  let j = 2;
  let k = 6;
  for (; i < n - 2 && (g !== 0 || lam !== 0); i++, j += 2, k += 6) {
    c = i < T ? table[i] : cs;
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    g = -g * c;
    if (g < TINY && g > -TINY) g = 0;
    out[k] = coords[j]; out[k + 1] = coords[j + 1];
    out[k + 2] = rx; out[k + 3] = ry; out[k + 5] = g;
    mu -= lam * g;
    rhox -= lam * rx;
    rhoy -= lam * ry;
    lam = -lam * c;
    if (lam < TINY && lam > -TINY) lam = 0;
  }
  HEAD = i;
  // The body: g = lam = 0, an open spline's rows (two at a time once c is constant).
  for (; i < n - 2 && i < T; i++, j += 2, k += 6) {
    c = table[i];
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    out[k] = coords[j]; out[k + 1] = coords[j + 1];
    out[k + 2] = rx; out[k + 3] = ry;
  }
  if (i >= T) c = cs;
  const c2 = c * c;
  for (; i + 1 < n - 2; i += 2, j += 4, k += 12) {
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
    out[k] = x1; out[k + 1] = y1; out[k + 2] = sx; out[k + 3] = sy;
    out[k + 6] = x2; out[k + 7] = y2; out[k + 8] = rx; out[k + 9] = ry;
  }
  for (; i < n - 2; i++, j += 2, k += 6) {
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    out[k] = coords[j]; out[k + 1] = coords[j + 1];
    out[k + 2] = rx; out[k + 3] = ry;
  }
  // Row n-2 carries the border coefficient 1; row n-1's d_{n-2} coefficient joins lambda.
  lam += 1;
  k = 6 * (n - 2);
  j = L2 - 2;
  const inv = 1 / (4 - c);
  rx = (coords[j + 2] - coords[j - 2] - rx) * inv;
  ry = (coords[j + 3] - coords[j - 1] - ry) * inv;
  g = (1 - g) * inv;
  out[k] = coords[j]; out[k + 1] = coords[j + 1];
  out[k + 2] = rx; out[k + 3] = ry; out[k + 5] = g;
  out[k + 6] = coords[L2]; out[k + 7] = coords[L2 + 1];
  mu -= lam * g;
  dLastX = (rhox - lam * rx) / mu;
  dLastY = (rhoy - lam * ry) / mu;
}

/** Back substitution for uniform knots: d_i = r_i - c_i d_{i+1} - g_i d_{n-1}; z_i = a_i + d_i, w_{i-1} = a_i - d_i. */
function backUniform(n: number, out: Float64Array): void {
  const table = CLOSED_TABLE;
  const T = table.length;
  const cs = table[T - 1];
  const cs2 = cs * cs;
  const dlx = dLastX;
  const dly = dLastY;
  const kL = 6 * (n - 1);
  const xl = out[kL];
  const yl = out[kL + 1];
  const x0 = out[0];
  const y0 = out[1];
  out[kL + 2] = xl + dlx;
  out[kL + 3] = yl + dly;
  let k = kL - 6;
  let dx = out[k + 2] - out[k + 5] * dlx;
  let dy = out[k + 3] - out[k + 5] * dly;
  out[kL - 2] = xl - dlx;
  out[kL - 1] = yl - dly;
  let i = n - 2;
  // Body rows (no border term, constant c), two at a time: d_{i-2} = r_{i-2} - c r_{i-1} + c^2 d_i.
  const low = Math.max(HEAD, T - 1);
  for (; i - 2 >= low; i -= 2, k -= 12) {
    const r1x = out[k - 4], r1y = out[k - 3];
    const r0x = out[k - 10], r0y = out[k - 9];
    const ax = out[k], ay = out[k + 1];
    const bx = out[k - 6], by = out[k - 5];
    const ux = r1x - cs * dx;
    const uy = r1y - cs * dy;
    out[k + 2] = ax + dx;
    out[k + 3] = ay + dy;
    out[k - 2] = ax - dx;
    out[k - 1] = ay - dy;
    out[k - 4] = bx + ux;
    out[k - 3] = by + uy;
    out[k - 8] = bx - ux;
    out[k - 7] = by - uy;
    dx = (r0x - cs * r1x) + cs2 * dx;
    dy = (r0y - cs * r1y) + cs2 * dy;
  }
  for (; i > 0; i--, k -= 6) {
    // d = d_i; read g_{i-1} before w_{i-1} overwrites it.
    const g = i - 1 < HEAD ? out[k - 1] : 0;
    const c = i - 1 < T ? table[i - 1] : cs;
    const x = out[k];
    const y = out[k + 1];
    out[k + 2] = x + dx;
    out[k + 3] = y + dy;
    out[k - 2] = x - dx;
    out[k - 1] = y - dy;
    dx = out[k - 4] - c * dx - g * dlx;
    dy = out[k - 3] - c * dy - g * dly;
  }
  out[2] = x0 + dx;
  out[3] = y0 + dy;
  out[kL + 4] = x0 - dx;
  out[kL + 5] = y0 - dy;
  out[kL + 6] = x0;
  out[kL + 7] = y0;
}

function forwardKnots(coords: Float64Array, n: number, knots: number, out: Float64Array, pre: boolean): boolean {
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
    hB = out[6 * n]; sB = hB * hB;
    h0 = out[6]; s0 = h0 * h0;
  } else {
    const qB = Dlx * Dlx + Dly * Dly;
    const q0 = D0x * D0x + D0y * D0y;
    if (centripetal) {
      sB = Math.sqrt(qB); hB = Math.sqrt(sB); s0 = Math.sqrt(q0); h0 = Math.sqrt(s0);
    } else {
      sB = qB; hB = Math.sqrt(qB); s0 = q0; h0 = Math.sqrt(q0);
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
  out[2] = rx; out[3] = ry; out[4] = c; out[5] = g;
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
  for (; i < n - 2 && (G !== 0 || lam !== 0); i++, j += 2, k += 6) {
    const dx = coords[j + 2] - coords[j];
    const dy = coords[j + 3] - coords[j + 1];
    let h: number;
    let s: number;
    if (pre) {
      h = out[k + 6]; s = h * h;
    } else {
      const q = dx * dx + dy * dy;
      if (centripetal) { s = Math.sqrt(q); h = Math.sqrt(s); } else { s = q; h = Math.sqrt(q); }
      out[k + 6] = h;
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
      Qm *= f; Rx *= f; Ry *= f; G *= f;
      Q = 1;
    }
    inv = 1 / Q;
    rx = Rx * inv;
    ry = Ry * inv;
    g = G * inv;
    if (g < TINY && g > -TINY) { g = 0; G = 0; }
    c = sup * Qm * inv;
    out[k + 2] = rx; out[k + 3] = ry; out[k + 4] = c; out[k + 5] = g;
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
  HEAD = i;
  // The body: the border terms are exactly zero, an open spline's rows.
  for (; i < n - 2; i++, j += 2, k += 6) {
    const dx = coords[j + 2] - coords[j];
    const dy = coords[j + 3] - coords[j + 1];
    let h: number;
    let s: number;
    if (pre) {
      h = out[k + 6]; s = h * h;
    } else {
      const q = dx * dx + dy * dy;
      if (centripetal) { s = Math.sqrt(q); h = Math.sqrt(s); } else { s = q; h = Math.sqrt(q); }
      out[k + 6] = h;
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
      Qm *= f; Rx *= f; Ry *= f;
      Q = 1;
    }
    inv = 1 / Q;
    rx = Rx * inv;
    ry = Ry * inv;
    c = sup * Qm * inv;
    out[k + 2] = rx; out[k + 3] = ry; out[k + 4] = c;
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
    const dx = coords[j + 2] - coords[j];
    const dy = coords[j + 3] - coords[j + 1];
    let h: number;
    let s: number;
    if (pre) {
      h = out[k + 6]; s = h * h;
    } else {
      const q = dx * dx + dy * dy;
      if (centripetal) { s = Math.sqrt(q); h = Math.sqrt(s); } else { s = q; h = Math.sqrt(q); }
      out[k + 6] = h;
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
    out[k + 2] = rx; out[k + 3] = ry; out[k + 5] = g;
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
  dLastX = (sB * dpx + sp * Dlx - supL * Px - l * rx) / mu;
  dLastY = (sB * dpy + sp * Dly - supL * Py - l * ry) / mu;
  return true;
}

/** d_i = r_i - c_i d_{i+1} - g_i d_{n-1}, writing a_i, z_i, w_{i-1} (reading each slot first). */
function backSubstitute(coords: Float64Array, n: number, hasKnots: boolean, out: Float64Array): void {
  const dlx = dLastX;
  const dly = dLastY;
  const kL = 6 * (n - 1);
  const hB = hasKnots ? out[6 * n] : 1; // h_{n-1}
  let h = hasKnots ? out[kL] : 1; // h_{n-2}
  let g = out[kL - 1];
  let c = 0;
  const xl = coords[2 * (n - 1)];
  const yl = coords[2 * (n - 1) + 1];
  out[kL] = xl;
  out[kL + 1] = yl;
  out[kL + 2] = xl + hB * dlx;
  out[kL + 3] = yl + hB * dly;
  let k = kL - 6;
  let dx = out[k + 2] - g * dlx;
  let dy = out[k + 3] - g * dly;
  out[kL - 2] = xl - h * dlx;
  out[kL - 1] = yl - h * dly;
  for (let j = 2 * (n - 2); k > 0; k -= 6, j -= 2) {
    // Here d = d_i for the point i = k/6; read c_{i-1}, g_{i-1}, h_{i-1} before overwriting.
    const hb = hasKnots ? out[k] : 1;
    c = out[k - 2];
    g = k - 6 < 6 * HEAD ? out[k - 1] : 0;
    const x = coords[j];
    const y = coords[j + 1];
    out[k] = x;
    out[k + 1] = y;
    out[k + 2] = x + h * dx;
    out[k + 3] = y + h * dy;
    out[k - 2] = x - hb * dx;
    out[k - 1] = y - hb * dy;
    h = hb;
    dx = out[k - 4] - c * dx - g * dlx;
    dy = out[k - 3] - c * dy - g * dly;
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
