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
 * - Index arithmetic in the hot loops is written (k + 2) | 0, so that V8 adds 32-bit integers
 *   without an overflow check and deoptimisation exit per access (hence MAX_POINTS), and the
 *   two-row loops carry the last points read into the next step instead of loading them again.
 *   Measured: open uniform solve 6.9 -> 5.6 ns/pt, chordal 11.2 -> 10.65. Tried and dropped:
 *   rows divided by h_{i-1} h_i (sub = 1/h_{i-1}, sup = 1/h_i: a third fewer multiplications
 *   but a reciprocal per row; the divider then limits, forward pass 7.8 -> 8.4 ns/pt); the
 *   chordal back pass two rows a step (no change: it is not latency-bound); normalising the
 *   continuants every step instead of the range test (puts the division on the chain: 7.9 -> 10.9).
 * - No scratch memory: the forward pass writes the points a_i into place and keeps r_i, c_i
 *   and h_i in the slots of z_i and w_i; the backward pass reads each slot just before it
 *   overwrites it with the final control point.
 */
import { writeKnotIntervals } from './knots.js';
import { CHORDAL, UNIFORM } from './solver-constants.js';
import { backUniform, forwardUniform } from './open-uniform.js';
import { backKnots, forwardChordal, forwardKnots } from './open-knots.js';

export {
  END_NATURAL,
  END_PARABOLIC,
  END_DIRECTED,
  UNIFORM,
  CHORDAL,
  CENTRIPETAL,
  settleTable,
} from './solver-constants.js';

// Slots in out for point i while solving: a_i at 6i, 6i+1 (final); r_i at 6i+2, 6i+3;
// c_i at 6i+4 (knots only); h_i at 6i+5.

/**
 * Solves the open system for the n >= 2 points `coords[off ..]` (for END_DIRECTED the guides
 * are `coords[off - 2 ..]` and `coords[off + 2n ..]`) and writes the Bezier path (2 + 6(n - 1)
 * numbers) into `out`. Returns the count written.
 * @internal
 */
export function solveOpenSystem(
  coords: Float64Array,
  off: number,
  n: number,
  knots: number,
  end: number,
  out: Float64Array,
): number {
  if (knots === UNIFORM) {
    forwardUniform(coords, off, n, end, out);
    backUniform(coords, off, n, end, out);
  } else {
    const fast =
      knots === CHORDAL
        ? forwardChordal(coords, off, n, end, out)
        : forwardKnots(coords, off, n, knots, end, out, false);
    if (!fast) {
      writeKnotIntervals(coords, off, n, false, knots, out, 5, 6, true);
      forwardKnots(coords, off, n, knots, end, out, true);
    }
    backKnots(coords, off, n, end, out);
  }
  return 2 + 6 * (n - 1);
}
