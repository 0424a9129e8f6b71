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
 * SPLINE: a forward pass leaves each row as d_i + c_i d_{i+1} = r_i, the last row gives
 * d_{n-1}, and a backward pass d_i = r_i - c_i d_{i+1} gives the rest. The inner rows are
 * strictly diagonally dominant (2(h_{i-1} + h_i) > h_i + h_{i-1}), so are the natural and
 * directed end rows. The parabolic end rows (1 1) are not, but after eliminating the first one
 * the next pivot is 2h_0 + h_1 > h_0, and every later pivot p_i exceeds h_{i-1}, so the last
 * pivot 1 - h_{n-3}/p_{n-2} is above 1/2: the elimination is stable. The passes are in
 * uniform.ts (tabled factors) and knot-rows.ts (chordal and centripetal); they keep r_i, c_i
 * and h_i in the slots of z_i and w_i, so the solve needs no memory beyond its output.
 */
import type { Parameterization } from './types.js';
import { backUniform, forwardUniform, UNIFORM_TABLES } from './uniform.js';
import { backKnots, eliminateKnots } from './knot-rows.js';

/** How an open spline's ends are fixed. */
export type OpenEnd = 'natural' | 'parabolic' | 'directed';

/**
 * Solves the open system for the n >= 2 points `coords[off ..]` (for `directed` the guides
 * are `coords[off - 2 ..]` and `coords[off + 2n ..]`) and writes the Bezier path (2 + 6(n - 1)
 * numbers) into `out`. Returns the count written. Two points with parabolic ends are solved as
 * natural: the two end conditions would coincide and leave the system singular.
 * @internal
 */
export function solveOpen(
  coords: Float64Array,
  off: number,
  n: number,
  parameterization: Parameterization,
  end: OpenEnd,
  out: Float64Array,
): number {
  if (end === 'parabolic' && n === 2) end = 'natural';
  const kL = 6 * (n - 1);
  const table = UNIFORM_TABLES[end];
  let h = 1;
  let c: number;
  if (parameterization === 'uniform') {
    const dx = coords[off + 2] - coords[off];
    const dy = coords[off + 3] - coords[off + 1];
    if (end === 'natural') forwardUniform(coords, off, n, table, dx * 0.5, dy * 0.5, out);
    else if (end === 'parabolic') forwardUniform(coords, off, n, table, (2 / 3) * dx, (2 / 3) * dy, out);
    else forwardUniform(coords, off, n, table, coords[off] - coords[off - 2], coords[off + 1] - coords[off - 1], out);
    c = table[Math.min(n - 2, table.length - 1)];
  } else {
    eliminateKnots(coords, off, n, end, parameterization, out);
    h = out[kL - 1];
    c = out[kL - 2];
  }
  // The last row, times h_{n-2}, gives d_{n-1}.
  const jL = off + 2 * (n - 1);
  const x = coords[jL];
  const y = coords[jL + 1];
  const ex = x - coords[jL - 2];
  const ey = y - coords[jL - 1];
  const rx = out[kL - 4];
  const ry = out[kL - 3];
  let dx: number;
  let dy: number;
  if (end === 'natural') {
    const inv = 1 / (h * (2 - c));
    dx = (ex - h * rx) * inv;
    dy = (ey - h * ry) * inv;
  } else if (end === 'parabolic') {
    const inv = 1 / (h * (1 - c));
    dx = ((2 / 3) * ex - h * rx) * inv;
    dy = ((2 / 3) * ey - h * ry) * inv;
  } else {
    dx = (coords[jL + 2] - x) / h;
    dy = (coords[jL + 3] - y) / h;
  }
  if (parameterization === 'uniform') backUniform(n, table, dx, dy, out);
  else backKnots(n, dx, dy, out);
  out[0] = coords[off];
  out[1] = coords[off + 1];
  return 2 + kL;
}
