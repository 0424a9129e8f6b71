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
