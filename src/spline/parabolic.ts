import type { Parameterization } from './types.js';
import { checkSolverArguments } from './buffers.js';
import { solveOpen } from './open.js';

/**
 * The parabolic-end spline through the points `coords` (at least 2): the manual's "third
 * possibility", which the TeX package never implemented. The first and last segments have
 * constant second derivative (they are parabolas): the second derivative at a_1 equals that at
 * a_2, and the one at a_n equals that at a_{n-1}; for uniform knots z_1 + z_2 = (a_1 + 5a_2)/3
 * and z_{n-1} + z_n = (a_{n-1} + 5a_n)/3 in place of (**). A parabola sampled at equal
 * parameter steps comes back exactly. Two points give the straight segment (control points at
 * its thirds), as for `solveNatural`. Same buffer and return value as `solveNatural`.
 *
 * @example
 * const coords = new Float64Array([0, 0, 1, 1, 2, 4, 3, 9]); // on y = x^2
 * const out = new Float64Array(splineDataLength('parabolic', 4));
 * solveParabolic(coords, out); // the parabola itself: out = [0, 0, 1/3, 0, 2/3, 1/3, 1, 1, ...]
 */
export function solveParabolic(
  coords: Float64Array,
  out: Float64Array,
  parameterization: Parameterization = 'uniform',
): number {
  checkSolverArguments('parabolic', coords, out, parameterization);
  return solveOpen(coords, 0, coords.length >> 1, parameterization, 'parabolic', out);
}
