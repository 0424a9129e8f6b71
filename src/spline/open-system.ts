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
 */

/**
 * Solves the open system for n >= 2 points `coords[off ..]` and writes the Bezier path
 * (2 + 6(n - 1) numbers) into `out`. First row `b0 d_0 + c0 d_1 = (r0x, r0y)`, last row
 * `aL d_{n-2} + bL d_{n-1} = (rLx, rLy)`, inner rows (C2). `s` holds the knot intervals at
 * `s[0 .. n-1)` unless `uniform`, and receives the elimination factors at `s[n .. 2n)`.
 * The forward-eliminated right-hand sides are kept in the z slots of `out`.
 * @internal
 */
export function solveOpenSystem(
  coords: Float64Array,
  off: number,
  n: number,
  uniform: boolean,
  b0: number,
  c0: number,
  r0x: number,
  r0y: number,
  aL: number,
  bL: number,
  rLx: number,
  rLy: number,
  out: Float64Array,
  s: Float64Array,
): number {
  const C = n;
  let inv = 1 / b0;
  let c = c0 * inv;
  let rx = r0x * inv;
  let ry = r0y * inv;
  s[C] = c;
  out[2] = rx;
  out[3] = ry;
  if (uniform) {
    // c_i = 1/(4 - c_{i-1}) reaches its floating-point fixed point (2 - sqrt 3) within about
    // 20 rows; from there on every c_i is that same double, so the division can stop.
    let settled = false;
    for (let i = 1, j = off + 2; i < n - 1; i++, j += 2) {
      if (!settled) {
        const next = 1 / (4 - c);
        settled = next === c;
        c = next;
      }
      rx = (coords[j + 2] - coords[j - 2] - rx) * c;
      ry = (coords[j + 3] - coords[j - 1] - ry) * c;
      s[C + i] = c;
      out[6 * i + 2] = rx;
      out[6 * i + 3] = ry;
    }
  } else {
    let hp = s[0];
    let upx = (coords[off + 2] - coords[off]) / hp;
    let upy = (coords[off + 3] - coords[off + 1]) / hp;
    for (let i = 1, j = off + 2; i < n - 1; i++, j += 2) {
      const hn = s[i];
      const ih = 1 / hn;
      const unx = (coords[j + 2] - coords[j]) * ih;
      const uny = (coords[j + 3] - coords[j + 1]) * ih;
      inv = 1 / (2 * (hp + hn) - hn * c);
      rx = (hn * (upx - rx) + hp * unx) * inv;
      ry = (hn * (upy - ry) + hp * uny) * inv;
      c = hp * inv;
      s[C + i] = c;
      out[6 * i + 2] = rx;
      out[6 * i + 3] = ry;
      hp = hn;
      upx = unx;
      upy = uny;
    }
  }
  inv = 1 / (bL - aL * c);
  let dx = (rLx - aL * rx) * inv;
  let dy = (rLy - aL * ry) * inv;

  // Back substitution, writing a_i, z_i and w_{i-1} = a_i - h_{i-1} d_i as each d_i is known.
  const last = n - 1;
  let j = off + 2 * last;
  let x = coords[j];
  let y = coords[j + 1];
  let k = 6 * last;
  out[k] = x;
  out[k + 1] = y;
  let h = uniform ? 1 : s[last - 1];
  out[k - 2] = x - h * dx;
  out[k - 1] = y - h * dy;
  for (let i = last - 1; i >= 0; i--) {
    j -= 2;
    k -= 6;
    x = coords[j];
    y = coords[j + 1];
    const f = s[C + i];
    dx = out[k + 2] - f * dx;
    dy = out[k + 3] - f * dy;
    out[k] = x;
    out[k + 1] = y;
    out[k + 2] = x + h * dx;
    out[k + 3] = y + h * dy;
    if (i > 0) {
      h = uniform ? 1 : s[i - 1];
      out[k - 2] = x - h * dx;
      out[k - 1] = y - h * dy;
    }
  }
  return 2 + 6 * last;
}
