import type { Parameterization, PathContext, SplineKind } from './types.js';
import { splineDataLength } from './buffers.js';
import { solveCyclic } from './cyclic.js';
import { solveOpen } from './open.js';
import { readSplineOptions, SPLINE_COORDINATE_LIMIT } from './validate.js';

/** What a curve draws into: a `PathContext` that can also draw a straight line (d3-path's path, a canvas, a Path2D). */
export interface CurveContext extends PathContext {
  /** A straight line from the current point to (x, y). */
  lineTo(x: number, y: number): void;
}

/**
 * A d3 curve: what `d3.line()` and `d3.area()` call while they walk their data. `lineStart`,
 * `point` for each point, `lineEnd`; an area brackets its two lines with `areaStart` and
 * `areaEnd`.
 */
export interface SplineCurve {
  /** An area begins: its top line and its base line follow. */
  areaStart(): void;
  /** The area ends. */
  areaEnd(): void;
  /** A line begins: its points follow. */
  lineStart(): void;
  /** The line ends: the spline through its points is drawn into the context. */
  lineEnd(): void;
  /** The next point of the line. */
  point(x: number, y: number): void;
}

/** A d3 curve factory: `d3.line().curve(factory)`. */
export type SplineCurveFactory = (context: CurveContext) => SplineCurve;

/** Options of `curveSpline()`: those of `spline()` without `out` (a curve draws into its context). */
export interface CurveSplineOptions {
  /** Default `natural`. */
  kind?: SplineKind;
  /** Default `uniform`. */
  parameterization?: Parameterization;
}

/**
 * A d3 curve factory drawing this library's splines: `d3.line().curve(curveSpline())`, also in
 * `d3.area()`. The natural uniform curve (the default) is d3's `curveNatural`, to the last
 * printed digit; the others are what d3 lacks: `closed` (each line is closed on itself, as
 * d3's closed curves are, also in an area), `directed` (the first and last points of each line
 * are the guides, as in `\dspline`: the curve runs from the second point to the last but one,
 * leaving along the first guide's direction and arriving along the last's), `parabolic`, and
 * `chordal` or `centripetal` knots for any kind.
 *
 * As `curveNatural` does, a line of one point is `M x,y Z` and one of two points (or, for
 * `directed`, of fewer than four, which give no guided curve) is drawn as the natural spline
 * through them: a straight segment for two. A point that is not a finite number of magnitude
 * at most 1e150 is a RangeError (use the line's `defined()` to skip missing ones).
 *
 * @example
 * import { line, area } from 'd3-shape';
 * line().curve(curveSpline())([[0, 1], [1, 3], [2, 1]]); // 'M0,1C0.333,2,0.667,3,1,3C1.333,3,1.667,2,2,1'
 * line().curve(curveSpline({ kind: 'closed', parameterization: 'centripetal' }))(points);
 * area().curve(curveSpline({ parameterization: 'chordal' }))(points);
 */
export function curveSpline(options?: CurveSplineOptions): SplineCurveFactory {
  const { kind, parameterization, out } = readSplineOptions(options);
  if (out !== undefined) throw new TypeError('curveSpline: options.out is not an option of a curve');
  return (context) => new Curve(context, kind, parameterization);
}

class Curve implements SplineCurve {
  /** d3's state of an area's lines: NaN outside an area, 0 for its first line, 1 for its second. */
  private line = NaN;
  private coords = new Float64Array(64);
  private count = 0;
  private data = new Float64Array(0);

  constructor(
    private readonly context: CurveContext,
    private readonly kind: SplineKind,
    private readonly parameterization: Parameterization,
  ) {}

  areaStart(): void {
    if (this.kind !== 'closed') this.line = 0;
  }

  areaEnd(): void {
    this.line = NaN;
  }

  lineStart(): void {
    this.count = 0;
  }

  point(x: number, y: number): void {
    x = +x;
    y = +y;
    if (!(Math.abs(x) <= SPLINE_COORDINATE_LIMIT && Math.abs(y) <= SPLINE_COORDINATE_LIMIT)) {
      throw new RangeError(
        `curveSpline: point ${this.count >> 1} must be finite and at most ${SPLINE_COORDINATE_LIMIT} in magnitude, got (${x}, ${y})`,
      );
    }
    if (this.count + 2 > this.coords.length) {
      const grown = new Float64Array(2 * this.coords.length);
      grown.set(this.coords);
      this.coords = grown;
    }
    this.coords[this.count++] = x;
    this.coords[this.count++] = y;
  }

  lineEnd(): void {
    const n = this.count >> 1;
    const points = this.coords.subarray(0, this.count);
    const closed = this.kind === 'closed';
    const kind = this.kind === 'directed' && n < 4 ? 'natural' : this.kind;
    const ctx = this.context;
    if (n > 0) {
      const first = kind === 'directed' ? 2 : 0;
      if (this.line) ctx.lineTo(points[first], points[first + 1]);
      else ctx.moveTo(points[first], points[first + 1]);
      if (n === 2) ctx.lineTo(points[2], points[3]);
      else if (n > 2) this.trace(points, n, kind);
    }
    if (closed ? n > 0 : this.line || (this.line !== 0 && n === 1)) ctx.closePath();
    if (!closed) this.line = 1 - this.line;
  }

  /** Solves the spline through the n >= 3 points into the reused buffer and draws its segments. */
  private trace(points: Float64Array, n: number, kind: SplineKind): void {
    const size = splineDataLength(kind, n);
    if (this.data.length < size) this.data = new Float64Array(Math.max(size, 2 * this.data.length));
    const d = this.data;
    if (kind === 'closed') solveCyclic(points, n, this.parameterization, d);
    else if (kind === 'directed') solveOpen(points, 2, n - 2, this.parameterization, 'directed', d);
    else solveOpen(points, 0, n, this.parameterization, kind, d);
    const ctx = this.context;
    for (let k = 2; k < size; k += 6) ctx.bezierCurveTo(d[k], d[k + 1], d[k + 2], d[k + 3], d[k + 4], d[k + 5]);
  }
}
