import type { Parameterization } from './types.js';
import { checkSolverArguments } from './buffers.js';
import { solveOpen } from './open.js';

/**
 * The directed spline, as `\dspline`: `coords` is a_0 a_1 ... a_n a_{n+1} (at least 4 points);
 * the curve goes through a_1 ... a_n, and the guides a_0 and a_{n+1} fix its first and last
 * control points, z_1 = 2a_1 - a_0 and w_{n-1} = 2a_n - a_{n+1}, for every parameterization
 * (equations (***)). Knot intervals are taken between a_1 ... a_n only. Four points give the
 * one cubic with those control points. Writes n - 1 segments into `out`; same buffer and
 * return value as `solveNatural`.
 *
 * @example
 * // Horizontal tangents at both ends of a hump through (0, 0), (1, 1), (2, 0).
 * const coords = new Float64Array([-1, 0, 0, 0, 1, 1, 2, 0, 3, 0]);
 * const out = new Float64Array(splineDataLength('directed', 5)); // 14 numbers, 2 segments
 * solveDirected(coords, out); // out = [0, 0, 1, 0, 1, 1, 1, 1, 1, 1, 1, 0, 2, 0]
 */
export function solveDirected(
  coords: Float64Array,
  out: Float64Array,
  parameterization: Parameterization = 'uniform',
): number {
  checkSolverArguments('directed', coords, out, parameterization);
  return solveOpen(coords, 2, (coords.length >> 1) - 2, parameterization, 'directed', out);
}
