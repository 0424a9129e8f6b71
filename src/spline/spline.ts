import type { BezierPath, Parameterization, SplineOptions } from './types.js';
import { splineBufferSizes } from './buffers.js';
import { solveClosed } from './closed.js';
import { solveDirected } from './directed.js';
import { solveNatural } from './natural.js';
import { solveParabolic } from './parabolic.js';
import { checkCoordinates, readSplineOptions } from './validate.js';

const SOLVERS = {
  natural: solveNatural,
  closed: solveClosed,
  directed: solveDirected,
  parabolic: solveParabolic,
} satisfies Record<string, (c: Float64Array, o: Float64Array, s: Float64Array, p: Parameterization) => number>;

/**
 * The cubic spline through a point list, as Bezier segments.
 *
 * `coords` is `x1 y1 x2 y2 ...` (the order of a PSpicture point list), any array-like of
 * finite numbers. `kind`: `natural` (default; `\spline`), `closed` (`\cspline`), `directed`
 * (`\dspline`: the list is a_0 a_1 ... a_n a_{n+1}, the first and last points only set the end
 * tangents) or `parabolic` (first and last segments are parabolas). `parameterization`:
 * `uniform` (default, the manual's and the TeX package's), `chordal` or `centripetal`.
 *
 * Input decisions: an odd count, a NaN or infinity, a magnitude above 1e150, or too few
 * points throw a RangeError naming `coords`; a non-array-like or a non-number element throws a
 * TypeError; a bad option throws a RangeError (unknown string) or TypeError (not a string).
 * Natural, parabolic and closed need 2 points (2 points give a straight segment, for closed
 * the doubled segment there and back); directed needs 4 (2 guides and 2 points). Repeated
 * consecutive points are allowed: uniform splines make a small loop or cusp there, chordal and
 * centripetal ones pass the point with zero speed. All points equal give a path of segments of
 * length zero. The result never holds NaN.
 *
 * @example
 * spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]).data
 * // [0, 1, 1.2619, 1.00595, 2.5238, 1.0119, 3, 2, ...]: \spline{0 1 3 2 4 5 8 2 10 0}
 * spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed', parameterization: 'chordal' }).closed // true
 */
export function spline(coords: ArrayLike<number>, options?: SplineOptions): BezierPath {
  const { kind, parameterization } = readSplineOptions(options);
  const points = checkCoordinates(coords, kind);
  const size = splineBufferSizes(kind, points.length / 2);
  const data = new Float64Array(size.output);
  const scratch = new Float64Array(size.scratch);
  SOLVERS[kind](points, data, scratch, parameterization);
  return { closed: kind === 'closed', data };
}
