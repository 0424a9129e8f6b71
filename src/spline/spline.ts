import type { BezierPath, SplineOptions, XYPoint } from './types.js';
import { splineDataLength } from './buffers.js';
import { solveCyclic } from './cyclic.js';
import { solveOpen } from './open.js';
import { readCoordinates, readSplineOptions, releaseCoordinates } from './validate.js';
import type { PointList } from './validate.js';

/**
 * The cubic spline through a point list, as Bezier segments.
 *
 * `coords` is `x1 y1 x2 y2 ...` (the order of a PSpicture point list), any array-like of
 * finite numbers (a Float64Array is used as it is, anything else is copied); the same points
 * may be given as `[x, y]` pairs or `{x, y}` objects (the other signatures). `kind`: `natural`
 * (default; `\spline`), `closed` (`\cspline`), `directed` (`\dspline`: the list is
 * a_0 a_1 ... a_n a_{n+1}, the first and last points only set the end tangents) or
 * `parabolic` (first and last segments are parabolas). `parameterization`: `uniform`
 * (default, the manual's and the TeX package's), `chordal` or `centripetal`. `out`: a buffer
 * of at least `splineDataLength(kind, pointCount)` numbers to write the path into, so that
 * nothing is allocated (then `data` is `out`, or a view of its first numbers).
 *
 * Bad input: a non-array-like `coords`, an element of another form than the first or a
 * non-number is a TypeError; an odd count of numbers, a NaN or infinity, a magnitude above
 * 1e150, too few points or more than 350 million is a RangeError; an unknown kind or
 * parameterization is a RangeError, a non-string one a TypeError; an `out` that is not a
 * Float64Array is a TypeError, one too short or overlapping `coords` a RangeError. Every
 * message names the argument. Natural, parabolic and closed need 2 points (2 points give the
 * straight segment; closed: the segment there and back); directed needs 4 (2 guides, 2
 * points). Coincident consecutive points are allowed: uniform splines make a small loop or
 * cusp there, chordal and centripetal ones pass the point with zero speed (a corner may
 * appear). All points equal give segments of length zero. The result never holds NaN.
 *
 * @example
 * spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0]).data
 * // Float64Array [0, 1, 1.2619, 1.00595, 2.5238, 1.0119, 3, 2, ...]: \spline{0 1 3 2 4 5 8 2 10 0}
 * spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed', parameterization: 'chordal' }).closed // true
 */
export function spline(coords: ArrayLike<number>, options?: SplineOptions): BezierPath;
/**
 * The cubic spline through `[x, y]` pairs: the same as `spline(coords)` with the pairs'
 * numbers in order (d3's point form).
 * @example spline([[0, 1], [3, 2], [4, 5], [8, 2], [10, 0]]) // the manual's \spline{0 1 3 2 4 5 8 2 10 0}
 */
export function spline(points: ArrayLike<readonly [number, number]>, options?: SplineOptions): BezierPath;
/**
 * The cubic spline through `{x, y}` points: the same as `spline(coords)` with each point's x
 * and y in order.
 * @example spline([{ x: 0, y: 0 }, { x: 1, y: 1 }, { x: 2, y: 0 }], { kind: 'closed' })
 */
export function spline(points: ArrayLike<XYPoint>, options?: SplineOptions): BezierPath;
/** The cubic spline through a point list of any of the three forms, told by its first element. */
export function spline(points: PointList, options?: SplineOptions): BezierPath;
export function spline(coords: PointList, options?: SplineOptions): BezierPath {
  const { kind, parameterization, out } = readSplineOptions(options);
  const points = readCoordinates(coords, kind, true);
  try {
    const n = points.length >> 1;
    const size = splineDataLength(kind, n);
    let data: Float64Array;
    if (out === undefined) data = new Float64Array(size);
    else {
      if (out.length < size) {
        throw new RangeError(
          `options.out must hold at least ${size} numbers (splineDataLength('${kind}', ${n})), got ${out.length}`,
        );
      }
      if (overlaps(out, points)) {
        throw new RangeError('options.out must not overlap coords: the solve would overwrite the points it reads');
      }
      data = out.length === size ? out : out.subarray(0, size);
    }
    if (kind === 'closed') solveCyclic(points, n, parameterization, data);
    else if (kind === 'directed') solveOpen(points, 2, n - 2, parameterization, 'directed', data);
    else solveOpen(points, 0, n, parameterization, kind, data);
    return { closed: kind === 'closed', data };
  } finally {
    releaseCoordinates(points);
  }
}

/** Whether two typed arrays share memory. */
function overlaps(a: Float64Array, b: Float64Array): boolean {
  return (
    a.buffer === b.buffer && a.byteOffset < b.byteOffset + b.byteLength && b.byteOffset < a.byteOffset + a.byteLength
  );
}
