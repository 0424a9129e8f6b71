import type { Parameterization } from './types.js';
import { checkSolverArguments } from './buffers.js';
import { computeKnotIntervals } from './knots.js';
import { solveOpenSystem } from './open-system.js';

/**
 * The natural spline through the points `coords` (`x0 y0 x1 y1 ...`, at least 2 points): zero
 * second derivative at both ends, equations (*) and (**) of the manual (for unequal knots see
 * open-system.ts). Writes the Bezier path data (`x0 y0`, then `c1x c1y c2x c2y x y` per segment)
 * into `out` and returns how many numbers it wrote. Allocates nothing; `out` and `scratch` are
 * sized by `splineBufferSizes('natural', n)` and may be longer. Two points give the straight
 * segment with control points at its thirds. `coords` must be finite (`spline()` checks that).
 *
 * @example
 * const coords = new Float64Array([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]);
 * const { output, scratch } = splineBufferSizes('natural', 5);
 * const out = new Float64Array(output), work = new Float64Array(scratch);
 * solveNatural(coords, out, work); // out = [0, 1, 1.2619, 1.00595, 2.5238, 1.0119, 3, 2, ...]
 */
export function solveNatural(
  coords: Float64Array,
  out: Float64Array,
  scratch: Float64Array,
  parameterization: Parameterization = 'uniform',
): number {
  const n = checkSolverArguments('natural', coords, out, scratch, parameterization);
  return solveNaturalUnchecked(coords, n, out, scratch, parameterization);
}

/** @internal `solveNatural` without its checks (also the 2-point case of the parabolic spline). */
export function solveNaturalUnchecked(
  coords: Float64Array,
  n: number,
  out: Float64Array,
  scratch: Float64Array,
  parameterization: Parameterization,
): number {
  const uniform = parameterization === 'uniform';
  if (!uniform) computeKnotIntervals(coords, 0, n, false, parameterization, scratch);
  const h0 = uniform ? 1 : scratch[0];
  const hl = uniform ? 1 : scratch[n - 2];
  const e = 2 * (n - 1);
  // (**): 2d_0 + d_1 = u_0 and d_{n-2} + 2d_{n-1} = u_{n-2}.
  return solveOpenSystem(
    coords, 0, n, uniform,
    2, 1, (coords[2] - coords[0]) / h0, (coords[3] - coords[1]) / h0,
    1, 2, (coords[e] - coords[e - 2]) / hl, (coords[e + 1] - coords[e - 1]) / hl,
    out, scratch,
  );
}
