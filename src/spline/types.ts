/** The kinds of spline: the manual's natural, closed and directed, and the parabolic "third possibility". */
export type SplineKind = 'natural' | 'closed' | 'directed' | 'parabolic';

/**
 * How the knot intervals are chosen: `uniform` (all 1, the manual's and the TeX package's),
 * `chordal` (|a_{i+1} - a_i|) or `centripetal` (|a_{i+1} - a_i|^(1/2)).
 */
export type Parameterization = 'uniform' | 'chordal' | 'centripetal';

/**
 * A path of cubic Bezier segments.
 *
 * `data` is `x0 y0`, then `c1x c1y c2x c2y x y` for each segment; a closed path's last
 * segment ends where the first began. So a path of `m` segments has `2 + 6m` numbers.
 */
export interface BezierPath {
  closed: boolean;
  data: Float64Array;
}

/** Options of `spline()`. */
export interface SplineOptions {
  /** Default `natural`. */
  kind?: SplineKind;
  /** Default `uniform`. */
  parameterization?: Parameterization;
}

/** A point of the plane, as the Bezier utilities return it. */
export interface PathPoint {
  x: number;
  y: number;
}

/** An axis-aligned box: the exact bounds of a path. */
export interface PathBounds {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

/** The point of a path nearest to a given point: segment index, parameter, point and distance. */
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
 */
export interface PathContext {
  moveTo(x: number, y: number): void;
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void;
  closePath(): void;
}
