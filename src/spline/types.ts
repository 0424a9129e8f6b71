/**
 * The kinds of spline: the manual's natural, closed and directed, and the parabolic "third possibility".
 * @example const kind: SplineKind = 'closed'; spline([1, 0, 0, 1, -1, 0], { kind }).closed // true
 */
export type SplineKind = 'natural' | 'closed' | 'directed' | 'parabolic';

/**
 * How the knot intervals are chosen: `uniform` (all 1, the manual's and the TeX package's),
 * `chordal` (|a_{i+1} - a_i|) or `centripetal` (|a_{i+1} - a_i|^(1/2)).
 * @example const parameterization: Parameterization = 'centripetal'; spline([0, 0, 1, 0, 1.1, 3, 4, 3], { parameterization })
 */
export type Parameterization = 'uniform' | 'chordal' | 'centripetal';

/**
 * A path of cubic Bezier segments.
 *
 * `data` is `x0 y0`, then `c1x c1y c2x c2y x y` for each segment; a closed path's last
 * segment ends where the first began. So a path of `m` segments has `2 + 6m` numbers. The
 * fields are read-only: `spline()` hands the path to its caller and keeps nothing of it, and
 * the Bezier utilities only read the paths they are given.
 * @example
 * const path: BezierPath = spline([0, 0, 1, 1, 2, 0]); // { closed: false, data: Float64Array(14) }
 * path.data.subarray(2, 8) // the first segment: c1x c1y c2x c2y x y, ending at the point (1, 1)
 */
export interface BezierPath {
  readonly closed: boolean;
  readonly data: Float64Array;
}

/**
 * Options of `spline()`.
 * @example const options: SplineOptions = { kind: 'natural', parameterization: 'chordal' }; spline([0, 0, 1, 1, 5, 0], options)
 */
export interface SplineOptions {
  /** Default `natural`. */
  kind?: SplineKind;
  /** Default `uniform`. */
  parameterization?: Parameterization;
  /**
   * A buffer to write the path into instead of allocating one: at least
   * `splineDataLength(kind, pointCount)` numbers, not overlapping the coordinates. The result's
   * `data` is then `out` itself, or a view of its first numbers when it is longer.
   */
  out?: Float64Array;
}

/**
 * A point of a point list given as an object, as d3 and most drawing code hold points.
 * @example spline([{ x: 0, y: 0 }, { x: 1, y: 1 }, { x: 2, y: 0 }])
 */
export interface XYPoint {
  readonly x: number;
  readonly y: number;
}

/**
 * A point of the plane, as the Bezier utilities return it.
 * @example const p: PathPoint = pointAt(spline([0, 0, 1, 1, 2, 0]), 0, 0.5); // { x: 0.5, y: 0.6875 }
 */
export interface PathPoint {
  x: number;
  y: number;
}

/**
 * An axis-aligned box: the exact bounds of a path.
 * @example const b: PathBounds = pathBounds(spline([0, 0, 1, 1, 2, 0])); // { minX: 0, minY: 0, maxX: 2, maxY: 1 }
 */
export interface PathBounds {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

/**
 * The point of a path nearest to a given point: segment index, parameter, point and distance.
 * @example const hit: NearestPoint = nearestPoint(spline([0, 0, 1, 1, 2, 0]), 1, 0); // segment 0, t 0.344, distance 0.822
 */
export interface NearestPoint {
  segment: number;
  t: number;
  x: number;
  y: number;
  distance: number;
}

/**
 * The part of the Canvas API a path is traced into: a `CanvasRenderingContext2D`, a `Path2D`,
 * d3-path's `path()`, or any object with these methods.
 * @example
 * const ctx = canvas.getContext('2d')!; // a CanvasRenderingContext2D is a PathContext, so is a Path2D
 * tracePath(spline([0, 0, 1, 1, 2, 0]), ctx);
 * ctx.stroke();
 */
export interface PathContext {
  /** Starts a subpath at (x, y). */
  moveTo(x: number, y: number): void;
  /** A cubic Bezier segment from the current point, with control points c1 and c2, to (x, y). */
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void;
  /** Closes the subpath with a line back to its start. */
  closePath(): void;
}
