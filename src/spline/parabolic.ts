import type { Parameterization } from './types.js';
import { checkSolverArguments } from './buffers.js';
import { computeKnotIntervals } from './knots.js';
import { solveNaturalUnchecked } from './natural.js';
import { solveOpenSystem } from './open-system.js';

/**
 * The parabolic-end spline through the points `coords` (at least 2): the manual's "third
 * possibility", which the TeX package never implemented. The first and last segments have
 * constant second derivative (they are parabolas), i.e. the second derivative at a_1 equals
 * that at a_2 and the one at a_n equals that at a_{n-1}: z_1 + z_2 = (a_1 + 5a_2)/3 and
 * z_{n-1} + z_n = (a_{n-1} + 5a_n)/3 for uniform knots, in place of (**). Two points give the
 * straight segment (control points at its thirds), as for `solveNatural`. Same buffers and
 * return value as `solveNatural`; allocates nothing.
 *
 * @example
 * const coords = new Float64Array([0, 0, 1, 1, 2, 4, 3, 9]); // on y = x^2
 * const out = new Float64Array(20), work = new Float64Array(12);
 * solveParabolic(coords, out, work); // the parabola itself: every segment has constant y''
 */
export function solveParabolic(
  coords: Float64Array,
  out: Float64Array,
  scratch: Float64Array,
  parameterization: Parameterization = 'uniform',
): number {
  const n = checkSolverArguments('parabolic', coords, out, scratch, parameterization);
  // With 2 points the two end conditions coincide and leave the system singular.
  if (n === 2) return solveNaturalUnchecked(coords, n, out, scratch, parameterization);
  const uniform = parameterization === 'uniform';
  if (!uniform) computeKnotIntervals(coords, 0, n, false, parameterization, scratch);
  const h0 = uniform ? 1 : scratch[0];
  const hl = uniform ? 1 : scratch[n - 2];
  const e = 2 * (n - 1);
  const f0 = 2 / (3 * h0);
  const fl = 2 / (3 * hl);
  // d_0 + d_1 = 2u_0/3 and d_{n-2} + d_{n-1} = 2u_{n-2}/3.
  return solveOpenSystem(
    coords, 0, n, uniform,
    1, 1, (coords[2] - coords[0]) * f0, (coords[3] - coords[1]) * f0,
    1, 1, (coords[e] - coords[e - 2]) * fl, (coords[e + 1] - coords[e - 1]) * fl,
    out, scratch,
  );
}
