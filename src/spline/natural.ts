import type { Parameterization } from './types.js';
import { checkSolverArguments } from './buffers.js';
import { solveOpen } from './open.js';

/**
 * The natural spline through the points `coords` (`x0 y0 x1 y1 ...`, at least 2 points): zero
 * second derivative at both ends, equations (*) and (**) of the manual (for unequal knots see
 * open-system.ts). Writes the Bezier path data (`x0 y0`, then `c1x c1y c2x c2y x y` per segment)
 * into `out` and returns how many numbers it wrote (`out` may be longer). Allocates nothing and
 * needs no scratch memory: size `out` with `splineDataLength('natural', n)` and reuse it. Two
 * points give the straight segment with control points at its thirds. The coordinates must be
 * finite (this low-level function does not look at them; `spline()` checks them).
 *
 * @example
 * const coords = new Float64Array([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]);
 * const out = new Float64Array(splineDataLength('natural', 5));
 * solveNatural(coords, out); // 26; out = [0, 1, 1.2619, 1.00595, 2.5238, 1.0119, 3, 2, ...]
 * solveNatural(coords, out, 'chordal'); // the same buffer again, chordal knots
 */
export function solveNatural(
  coords: Float64Array,
  out: Float64Array,
  parameterization: Parameterization = 'uniform',
): number {
  checkSolverArguments('natural', coords, out, parameterization);
  return solveOpen(coords, 0, coords.length >> 1, parameterization, 'natural', out);
}
