import type { Parameterization } from './types.js';
import { checkSolverArguments } from './buffers.js';
import { computeKnotIntervals } from './knots.js';
import { solveOpenSystem } from './open-system.js';

/**
 * The directed spline, as `\dspline`: `coords` is a_0 a_1 ... a_n a_{n+1} (at least 4 points);
 * the curve goes through a_1 ... a_n, and the guides a_0 and a_{n+1} fix its first and last
 * control points, z_1 = 2a_1 - a_0 and w_{n-1} = 2a_n - a_{n+1}, for every parameterization
 * (equations (***)). Knot intervals are taken between a_1 ... a_n only. Four points give the one
 * cubic with those control points. Writes n - 1 segments into `out`; same buffers and return
 * value as `solveNatural`; allocates nothing.
 *
 * @example
 * // Horizontal tangents at both ends of a hump.
 * const coords = new Float64Array([-1, 0, 0, 0, 1, 1, 2, 0, 3, 0]);
 * const out = new Float64Array(14), work = new Float64Array(9);
 * solveDirected(coords, out, work); // out = [0, 0, 1, 0, ..., 1, 1, ..., 1, 0, 2, 0]
 */
export function solveDirected(
  coords: Float64Array,
  out: Float64Array,
  scratch: Float64Array,
  parameterization: Parameterization = 'uniform',
): number {
  const n = checkSolverArguments('directed', coords, out, scratch, parameterization) - 2;
  const uniform = parameterization === 'uniform';
  if (!uniform) computeKnotIntervals(coords, 2, n, false, parameterization, scratch);
  const h0 = uniform ? 1 : scratch[0];
  const hl = uniform ? 1 : scratch[n - 2];
  const e = 2 * n;
  // d_1 = (a_1 - a_0)/h_1 and d_n = (a_{n+1} - a_n)/h_{n-1} (1-based, as the manual).
  return solveOpenSystem(
    coords, 2, n, uniform,
    1, 0, (coords[2] - coords[0]) / h0, (coords[3] - coords[1]) / h0,
    0, 1, (coords[e + 2] - coords[e]) / hl, (coords[e + 3] - coords[e + 1]) / hl,
    out, scratch,
  );
}
