/*
 * The closed spline: equations (C2) of open-system.ts at every knot, indices modulo n,
 *
 *     h_i d_{i-1} + 2(h_{i-1} + h_i) d_i + h_{i-1} d_{i+1} = h_i u_{i-1} + h_{i-1} u_i,
 *
 * a cyclic tridiagonal system (uniform: the manual's matrix with 4 on the diagonal and 1 in the
 * corners). It is solved exactly by bordering, which is what the manual's CSPLINE does (with
 * f_1 = 1/4; the printed 1/2 is wrong, see NOTES.md): rows 0 .. n-2 in the unknowns
 * d_0 .. d_{n-2} form a tridiagonal matrix T, and d_{n-1} enters them through the column
 * e = (h_0, 0, ..., 0, h_{n-3}) (for n = 2 the two corners fall together: e = (h_0 + h_1)).
 * With T y = rhs and T v = e, d_i = y_i - d_{n-1} v_i, and row n-1 gives
 *
 *     d_{n-1} = (rhs_{n-1} - h_{n-2} y_0 - h_{n-1} y_{n-2}) / (2(h_{n-2} + h_{n-1}) - h_{n-2} v_0 - h_{n-1} v_{n-2}).
 *
 * The matrix is strictly diagonally dominant, so are T and its Schur complement (the
 * denominator above is positive): no pivoting is needed.
 */

/**
 * Solves the cyclic system for n >= 2 points `coords[0 ..]` and writes the closed Bezier path
 * (2 + 6n numbers, ending at the first point) into `out`. `s` holds the knot intervals at
 * `s[0 .. n)` unless `uniform`, the elimination factors go to `s[n .. 2n)` and `v` to
 * `s[2n .. 3n)`; y is kept in the z slots of `out`.
 * @internal
 */
export function solveCyclicSystem(coords: Float64Array, n: number, uniform: boolean, out: Float64Array, s: Float64Array): number {
  const C = n;
  const V = 2 * n;
  const L = 2 * (n - 1);
  const x0 = coords[0];
  const y0 = coords[1];
  const xl = coords[L];
  const yl = coords[L + 1];
  // Row 0: h_0 d_{n-1} + 2(h_{n-1} + h_0) d_0 + h_{n-1} d_1 = h_0 u_{n-1} + h_{n-1} u_0.
  let hp = uniform ? 1 : s[n - 1];
  let hn = uniform ? 1 : s[0];
  let upx = (x0 - xl) / hp;
  let upy = (y0 - yl) / hp;
  let unx = (coords[2] - x0) / hn;
  let uny = (coords[3] - y0) / hn;
  let inv = 1 / (2 * (hp + hn));
  let c = hp * inv;
  let rx = (hn * upx + hp * unx) * inv;
  let ry = (hn * upy + hp * uny) * inv;
  let v = (n === 2 ? hn + hp : hn) * inv;
  s[C] = c;
  s[V] = v;
  out[2] = rx;
  out[3] = ry;
  for (let i = 1, j = 2; i < n - 1; i++, j += 2) {
    hp = hn;
    upx = unx;
    upy = uny;
    hn = uniform ? 1 : s[i];
    const k = j + 2 === 2 * n ? 0 : j + 2;
    unx = (coords[k] - coords[j]) / hn;
    uny = (coords[k + 1] - coords[j + 1]) / hn;
    inv = 1 / (2 * (hp + hn) - hn * c);
    rx = (hn * (upx - rx) + hp * unx) * inv;
    ry = (hn * (upy - ry) + hp * uny) * inv;
    // The border column e has h_{n-3} (= hp here) in row n-2 and nothing between.
    v = ((i === n - 2 ? hp : 0) - hn * v) * inv;
    c = hp * inv;
    s[C + i] = c;
    s[V + i] = v;
    out[6 * i + 2] = rx;
    out[6 * i + 3] = ry;
  }
  // Back substitution for y (in the z slots of out) and v; c_{n-2} multiplies the border, not y.
  let yx = rx;
  let yy = ry;
  let vv = v;
  const ylx = yx;
  const yly = yy;
  const vl = vv;
  for (let i = n - 3; i >= 0; i--) {
    const f = s[C + i];
    const k = 6 * i + 2;
    yx = out[k] - f * yx;
    yy = out[k + 1] - f * yy;
    vv = s[V + i] - f * vv;
    out[k] = yx;
    out[k + 1] = yy;
    s[V + i] = vv;
  }
  // Row n-1: h_{n-1} d_{n-2} + 2(h_{n-2} + h_{n-1}) d_{n-1} + h_{n-2} d_0 = h_{n-1} u_{n-2} + h_{n-2} u_{n-1}.
  // Here hn = h_{n-2}, un = u_{n-2} (for n = 2 these are h_0, u_0), and u_{n-1} = (a_0 - a_{n-1})/h_{n-1}.
  const hA = hn;
  const hB = uniform ? 1 : s[n - 1];
  const uBx = (x0 - xl) / hB;
  const uBy = (y0 - yl) / hB;
  const den = 2 * (hA + hB) - hA * s[V] - hB * vl;
  const dlx = (hB * unx + hA * uBx - hA * out[2] - hB * ylx) / den;
  const dly = (hB * uny + hA * uBy - hA * out[3] - hB * yly) / den;
  const d0x = out[2] - dlx * s[V];
  const d0y = out[3] - dly * s[V];

  // d_i = y_i - d_{n-1} v_i; write a_i, z_i = a_i + h_i d_i and w_{i-1} = a_i - h_{i-1} d_i.
  for (let i = 0, j = 0, k = 0; i < n - 1; i++, j += 2, k += 6) {
    const vi = s[V + i];
    const dx = out[k + 2] - dlx * vi;
    const dy = out[k + 3] - dly * vi;
    const x = coords[j];
    const y = coords[j + 1];
    const h = uniform ? 1 : s[i];
    out[k] = x;
    out[k + 1] = y;
    out[k + 2] = x + h * dx;
    out[k + 3] = y + h * dy;
    if (i > 0) {
      const hb = uniform ? 1 : s[i - 1];
      out[k - 2] = x - hb * dx;
      out[k - 1] = y - hb * dy;
    }
  }
  // a_{n-1}, then segment n-1 back to a_0, entered with w_{n-1} = a_0 - h_{n-1} d_0.
  const k = 6 * (n - 1);
  out[k] = xl;
  out[k + 1] = yl;
  out[k - 2] = xl - hA * dlx;
  out[k - 1] = yl - hA * dly;
  out[k + 2] = xl + hB * dlx;
  out[k + 3] = yl + hB * dly;
  out[k + 4] = x0 - hB * d0x;
  out[k + 5] = y0 - hB * d0y;
  out[k + 6] = x0;
  out[k + 7] = y0;
  return 2 + 6 * n;
}
