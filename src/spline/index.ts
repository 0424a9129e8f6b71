/**
 * pspictures/spline: exact cubic splines through points (natural, closed, directed, parabolic;
 * uniform, chordal or centripetal knots) as Bezier paths, and Bezier path utilities.
 * Imports nothing outside this folder. The equations are derived in open.ts and cyclic.ts.
 * This file is the public surface of pspictures/spline (tests/package/api.test.ts pins it).
 * @packageDocumentation
 * @module pspictures/spline
 */
export type { BezierPath, Parameterization, SplineKind, SplineOptions, XYPoint } from './types.js';
export type { PointList } from './validate.js';
export { spline } from './spline.js';
export { solveNatural } from './natural.js';
export { solveClosed } from './closed.js';
export { solveDirected } from './directed.js';
export { solveParabolic } from './parabolic.js';
export { splineDataLength, MIN_POINTS } from './buffers.js';
export { KNOT_FLOOR } from './knots.js';
export { checkCoordinates, SPLINE_COORDINATE_LIMIT } from './validate.js';
export type { NearestPoint, PathBounds, PathContext, PathPoint } from './types.js';
export { segmentCount } from './path-check.js';
export { pointAt, derivativeAt, secondDerivativeAt } from './bezier-point.js';
export { splitSegment, splitPath } from './bezier-split.js';
export { pathBounds, segmentBounds } from './bezier-bounds.js';
export { nearestPoint } from './bezier-nearest.js';
export { tracePath } from './trace.js';
export { pathData } from './path-data.js';
export type { PathDataOptions } from './path-data.js';
export { curveSpline } from './curve.js';
export type { CurveContext, CurveSplineOptions, SplineCurve, SplineCurveFactory } from './curve.js';
