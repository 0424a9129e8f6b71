import type { BezierPath, PathPoint } from './types.js';
import { checkPath, checkSegment } from './path-check.js';

/*
 * Segment k of a path is the cubic B(t) = (1-t)^3 p0 + 3(1-t)^2 t p1 + 3(1-t) t^2 p2 + t^3 p3,
 * 0 <= t <= 1, with p0 .. p3 at data[6k .. 6k+7]. Derivatives are with respect to that t:
 * B'(t) = 3[(1-t)^2 (p1 - p0) + 2(1-t)t (p2 - p1) + t^2 (p3 - p2)],
 * B''(t) = 6[(1-t)(p2 - 2p1 + p0) + t(p3 - 2p2 + p1)].
 */

/**
 * The point at parameter t (0 <= t <= 1) of segment `segment` of a path.
 * @example pointAt(spline([0, 0, 1, 1]), 0, 0.5) // { x: 0.5, y: 0.5 }
 */
export function pointAt(path: BezierPath, segment: number, t: number): PathPoint {
  checkSegment(checkPath(path), segment, t);
  const d = path.data;
  const k = 6 * segment;
  const s = 1 - t;
  const b0 = s * s * s;
  const b1 = 3 * s * s * t;
  const b2 = 3 * s * t * t;
  const b3 = t * t * t;
  return {
    x: b0 * d[k] + b1 * d[k + 2] + b2 * d[k + 4] + b3 * d[k + 6],
    y: b0 * d[k + 1] + b1 * d[k + 3] + b2 * d[k + 5] + b3 * d[k + 7],
  };
}

/**
 * The first derivative dB/dt at parameter t of segment `segment` (with respect to the
 * segment's own t, not the knot parameter).
 * @example derivativeAt(spline([0, 0, 3, 0]), 0, 0.2) // { x: 3, y: 0 }
 */
export function derivativeAt(path: BezierPath, segment: number, t: number): PathPoint {
  checkSegment(checkPath(path), segment, t);
  const d = path.data;
  const k = 6 * segment;
  const s = 1 - t;
  const a = 3 * s * s;
  const b = 6 * s * t;
  const c = 3 * t * t;
  return {
    x: a * (d[k + 2] - d[k]) + b * (d[k + 4] - d[k + 2]) + c * (d[k + 6] - d[k + 4]),
    y: a * (d[k + 3] - d[k + 1]) + b * (d[k + 5] - d[k + 3]) + c * (d[k + 7] - d[k + 5]),
  };
}

/**
 * The second derivative d2B/dt2 at parameter t of segment `segment`.
 * @example secondDerivativeAt(spline([0, 0, 1, 1, 2, 0]), 0, 0) // { x: 0, y: 0 }: natural end
 */
export function secondDerivativeAt(path: BezierPath, segment: number, t: number): PathPoint {
  checkSegment(checkPath(path), segment, t);
  const d = path.data;
  const k = 6 * segment;
  const s = 6 * (1 - t);
  const u = 6 * t;
  return {
    x: s * (d[k + 4] - 2 * d[k + 2] + d[k]) + u * (d[k + 6] - 2 * d[k + 4] + d[k + 2]),
    y: s * (d[k + 5] - 2 * d[k + 3] + d[k + 1]) + u * (d[k + 7] - 2 * d[k + 5] + d[k + 3]),
  };
}
