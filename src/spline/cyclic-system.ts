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
 * and its own sub-diagonal entry joins it at column n-2), which leaves mu d_{n-1} = rho; then
 * one back substitution d_i = r_i - c_i d_{i+1} - g_i d_{n-1} gives every d_i. Two passes, as
 * for an open spline. g_i and lambda decay by about 1/4 a row; once below 2^-200 they are set
 * to zero (cyclic-state.ts), some forty decimal orders of magnitude below the rounding error, and
 * the remaining rows are an open spline's. No padding, no approximation that shows in a double.
 * The matrix is strictly diagonally dominant, so no pivoting is needed. As in open-system.ts,
 * rows are multiplied by h_{i-1} h_i for unequal knots and the pivots are carried as continuant
 * ratios; row n-1's coefficients involve h_{n-2}, which is known only at the end, so its
 * elimination is accumulated for a unit leading coefficient and scaled at the end (it is linear).
 * Two points: both tangents are zero (the right-hand sides cancel), the path runs straight
 * there and back with its control points on the points.
 */
import { writeKnotIntervals } from './knots.js';
import { UNIFORM } from './solver-constants.js';
import { backUniform, forwardUniform } from './cyclic-uniform.js';
import { backSubstitute, forwardKnots } from './cyclic-knots.js';

/**
 * Solves the cyclic system for n >= 2 points `coords[0 ..]` and writes the closed Bezier path
 * (2 + 6n numbers, ending at the first point) into `out`. Returns the count written.
 * Slots for point i while solving: r_i at 6i+2, 6i+3, c_i at 6i+4, g_i at 6i+5, and with knots
 * h_i at 6i+6 (the points a_i are then written by the backward pass; uniform: by the forward one).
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
