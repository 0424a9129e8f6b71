import type { BezierPath, SplineOptions } from './types.js';
import { splineDataLength } from './buffers.js';
import { solveCyclic } from './cyclic.js';
import { solveOpen } from './open.js';
import { checkCoordinates, readSplineOptions } from './validate.js';

/**
 * The cubic spline through a point list, as Bezier segments.
 *
 * `coords` is `x1 y1 x2 y2 ...` (the order of a PSpicture point list), any array-like of
 * finite numbers (a Float64Array is used as it is, anything else is copied). `kind`: `natural`
 * (default; `\spline`), `closed` (`\cspline`), `directed` (`\dspline`: the list is
 * a_0 a_1 ... a_n a_{n+1}, the first and last points only set the end tangents) or
 * `parabolic` (first and last segments are parabolas). `parameterization`: `uniform`
 * (default, the manual's and the TeX package's), `chordal` or `centripetal`.
 *
 * Bad input: a non-array-like `coords` or a non-number element is a TypeError; an odd count, a
 * NaN or infinity, a magnitude above 1e150, too few points or more than 350 million is a RangeError; an unknown
 * kind or parameterization is a RangeError, a non-string one a TypeError. Every message names
 * the argument. Natural, parabolic and closed need 2 points (2 points give the straight
 * segment; closed: the segment there and back); directed needs 4 (2 guides, 2 points).
 * Coincident consecutive points are allowed: uniform splines make a small loop or cusp there,
 * chordal and centripetal ones pass the point with zero speed (a corner may appear). All
 * points equal give segments of length zero. The result never holds NaN.
 *
 * @example
 * spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]).data
 * // Float64Array [0, 1, 1.2619, 1.00595, 2.5238, 1.0119, 3, 2, ...]: \spline{0 1 3 2 4 5 8 2 10 0}
 * spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed', parameterization: 'chordal' }).closed // true
 */
export function spline(coords: ArrayLike<number>, options?: SplineOptions): BezierPath {
  const { kind, parameterization } = readSplineOptions(options);
  const points = checkCoordinates(coords, kind);
  const n = points.length >> 1;
  const data = new Float64Array(splineDataLength(kind, n));
  if (kind === 'closed') solveCyclic(points, n, parameterization, data);
  else if (kind === 'directed') solveOpen(points, 2, n - 2, parameterization, 'directed', data);
  else solveOpen(points, 0, n, parameterization, kind, data);
  return { closed: kind === 'closed', data };
}
