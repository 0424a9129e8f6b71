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
import { UNIFORM, CENTRIPETAL } from './open-system.js';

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
  } else if (!forwardKnots(coords, n, knots, out, false)) {
    writeKnotIntervals(coords, 0, n, true, knots, out, 6, 6, true);
    forwardKnots(coords, n, knots, out, true);
  }
  backSubstitute(coords, n, knots !== UNIFORM, out);
  return 2 + 6 * n;
}

function forwardUniform(coords: Float64Array, n: number, out: Float64Array): void {
  const L2 = 2 * (n - 1);
  // Row 0: d_{n-1} + 4 d_0 + d_1 = a_1 - a_{n-1}.
  let c = 0.25;
  let g = 0.25;
  let rx = (coords[2] - coords[L2]) * 0.25;
  let ry = (coords[3] - coords[L2 + 1]) * 0.25;
  out[2] = rx; out[3] = ry; out[4] = c; out[5] = g;
  // Row n-1 (d_0 + d_{n-2} + 4 d_{n-1} = a_0 - a_{n-2}), eliminated as we go.
  let lam = 1;
  let mu = 4 - g;
  let rhox = coords[0] - coords[L2 - 2] - rx;
  let rhoy = coords[1] - coords[L2 - 1] - ry;
  lam = -c;
  let settled = false;
  for (let i = 1, j = 2, k = 6; i < n - 2; i++, j += 2, k += 6) {
    if (!settled) {
      const next = 1 / (4 - c);
      settled = next === c;
      c = next;
    }
    rx = (coords[j + 2] - coords[j - 2] - rx) * c;
    ry = (coords[j + 3] - coords[j - 1] - ry) * c;
    g = -g * c;
    out[k + 2] = rx; out[k + 3] = ry; out[k + 4] = c; out[k + 5] = g;
    mu -= lam * g;
    rhox -= lam * rx;
    rhoy -= lam * ry;
    lam = -lam * c;
  }
  // Row n-2 carries the border coefficient 1; row n-1's d_{n-2} coefficient joins lambda.
  lam += 1;
  const k = 6 * (n - 2);
  const j = L2 - 2;
  const inv = 1 / (4 - c);
  rx = (coords[j + 2] - coords[j - 2] - rx) * inv;
  ry = (coords[j + 3] - coords[j - 1] - ry) * inv;
  g = (1 - g) * inv;
  out[k + 2] = rx; out[k + 3] = ry; out[k + 5] = g;
  mu -= lam * g;
  dLastX = (rhox - lam * rx) / mu;
  dLastY = (rhoy - lam * ry) / mu;
}

function forwardKnots(coords: Float64Array, n: number, knots: number, out: Float64Array, pre: boolean): boolean {
  const centripetal = knots === CENTRIPETAL;
  const L2 = 2 * (n - 1);
  let sum = 0;
  let min = Infinity;
  // h_{n-1}, from a_{n-1} back to a_0.
  const Dlx = coords[0] - coords[L2];
  const Dly = coords[1] - coords[L2 + 1];
  let hB: number;
  let sB: number;
  if (pre) {
    hB = out[6 * n]; sB = hB * hB;
  } else {
    const q = Dlx * Dlx + Dly * Dly;
    if (centripetal) { sB = Math.sqrt(q); hB = Math.sqrt(sB); } else { sB = q; hB = Math.sqrt(q); }
    if (!(hB > H_LO && hB < H_HI)) return false;
    out[6 * n] = hB;
    sum += hB;
    min = hB;
  }
  let hp = hB;
  let sp = sB;
  let dpx = Dlx;
  let dpy = Dly;
  let Q = 1;
  let Qm = 1;
  let Rx = 0;
  let Ry = 0;
  let G = 0;
  let supPrev = 0;
  // Row n-1's elimination for a unit leading coefficient: lam, and the sums M and P.
  let lam = 1;
  let M = 0;
  let Px = 0;
  let Py = 0;
  let rx = 0;
  let ry = 0;
  let g = 0;
  for (let i = 0, j = 0, k = 0; i < n - 1; i++, j += 2, k += 6) {
    const dx = coords[j + 2] - coords[j];
    const dy = coords[j + 3] - coords[j + 1];
    let h: number;
    let s: number;
    if (pre) {
      h = out[k + 6]; s = h * h;
    } else {
      const q = dx * dx + dy * dy;
      if (centripetal) { s = Math.sqrt(q); h = Math.sqrt(s); } else { s = q; h = Math.sqrt(q); }
      if (!(h > H_LO && h < H_HI)) return false;
      out[k + 6] = h;
      sum += h;
      if (h < min) min = h;
    }
    // Row i times h_{i-1} h_i (see open-system.ts).
    const sub = s * hp;
    const sup = sp * h;
    const diag = 2 * (hp + h) * hp * h;
    const rhsx = s * dpx + sp * dx;
    const rhsy = s * dpy + sp * dy;
    if (i === 0) {
      Q = diag; Rx = rhsx; Ry = rhsy; G = sub;
    } else {
      const Qn = diag * Q - sub * supPrev * Qm;
      Rx = rhsx * Q - sub * Rx;
      Ry = rhsy * Q - sub * Ry;
      G = (i === n - 2 ? sup * Q : 0) - sub * G;
      Qm = Q;
      Q = Qn;
      if (!(Q > Q_LO && Q < Q_HI)) {
        const f = 1 / Q;
        Qm *= f; Rx *= f; Ry *= f; G *= f;
        Q = 1;
      }
    }
    const inv = 1 / Q;
    rx = Rx * inv;
    ry = Ry * inv;
    g = G * inv;
    const c = sup * Qm * inv;
    out[k + 2] = rx; out[k + 3] = ry; out[k + 4] = c; out[k + 5] = g;
    if (i < n - 2) {
      M += lam * g;
      Px += lam * rx;
      Py += lam * ry;
      lam = -lam * c;
    }
    supPrev = sup;
    hp = h;
    sp = s;
    dpx = dx;
    dpy = dy;
  }
  if (!pre && min < (1e-12 * sum) / n) return false;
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
    g = out[k - 1];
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
