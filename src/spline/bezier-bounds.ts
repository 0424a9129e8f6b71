import type { BezierPath, PathBounds } from './types.js';
import { checkPath, checkSegment } from './path-check.js';

/** Extends [lo, hi] (in b[0], b[1]) by the range of one coordinate of a cubic over [0, 1]. */
function extendAxis(p0: number, p1: number, p2: number, p3: number, b: Float64Array): void {
  if (p3 < b[0]) b[0] = p3;
  if (p3 > b[1]) b[1] = p3;
  if (p0 < b[0]) b[0] = p0;
  if (p0 > b[1]) b[1] = p0;
  // The control points inside the hull of the ends cannot push the curve out: skip the roots.
  const lo = p0 < p3 ? p0 : p3;
  const hi = p0 < p3 ? p3 : p0;
  if (p1 >= lo && p1 <= hi && p2 >= lo && p2 <= hi) return;
  // B'(t)/3 = a t^2 + b t + c.
  const a = -p0 + 3 * (p1 - p2) + p3;
  const bb = 2 * (p0 - 2 * p1 + p2);
  const c = p1 - p0;
  const scale = Math.abs(p0) + Math.abs(p1) + Math.abs(p2) + Math.abs(p3);
  if (Math.abs(a) <= 1e-14 * scale) {
    if (bb !== 0) at(-c / bb);
    return;
  }
  const disc = bb * bb - 4 * a * c;
  if (disc < 0) return;
  const q = -0.5 * (bb + (bb < 0 ? -1 : 1) * Math.sqrt(disc));
  at(q / a);
  if (q !== 0) at(c / q);

  function at(t: number): void {
    if (!(t > 0 && t < 1)) return;
    const s = 1 - t;
    const v = s * s * s * p0 + 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t * p3;
    if (v < b[0]) b[0] = v;
    if (v > b[1]) b[1] = v;
  }
}

function boundsOf(d: ArrayLike<number>, from: number, to: number): PathBounds {
  const bx = new Float64Array([d[6 * from], d[6 * from]]);
  const by = new Float64Array([d[6 * from + 1], d[6 * from + 1]]);
  for (let s = from, k = 6 * from; s < to; s++, k += 6) {
    extendAxis(d[k], d[k + 2], d[k + 4], d[k + 6], bx);
    extendAxis(d[k + 1], d[k + 3], d[k + 5], d[k + 7], by);
  }
  return { minX: bx[0], minY: by[0], maxX: bx[1], maxY: by[1] };
}

/**
 * The exact bounding box of a path: its end points and the extrema of each segment, found at
 * the roots of the derivative (not the hull of the control points). A path of no segments is
 * its start point.
 * @example pathBounds(spline([0, 0, 1, 1, 2, 0])) // { minX: 0, minY: 0, maxX: 2, maxY: 1 }
 */
export function pathBounds(path: BezierPath): PathBounds {
  const m = checkPath(path);
  return boundsOf(path.data, 0, m);
}

/**
 * The exact bounding box of one segment of a path.
 * @example segmentBounds({ closed: false, data: new Float64Array([0, 0, 0, 1, 1, 1, 1, 0]) }, 0) // maxY 0.75
 */
export function segmentBounds(path: BezierPath, segment: number): PathBounds {
  checkSegment(checkPath(path), segment, 0);
  return boundsOf(path.data, segment, segment + 1);
}
