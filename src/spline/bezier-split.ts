import type { BezierPath } from './types.js';
import { checkPath, checkSegment } from './path-check.js';

/**
 * Splits segment `segment` of a path at t (de Casteljau) and returns the two halves as
 * 8 numbers each (`x0 y0 c1x c1y c2x c2y x3 y3`): the first runs over [0, t], the second over
 * [t, 1], and they meet at the point at t.
 * @example
 * const [a, b] = splitSegment(spline([0, 0, 3, 0]), 0, 0.5);
 * // a = [0, 0, 0.5, 0, 1, 0, 1.5, 0], b = [1.5, 0, 2, 0, 2.5, 0, 3, 0]
 */
export function splitSegment(path: BezierPath, segment: number, t: number): [Float64Array, Float64Array] {
  checkSegment(checkPath(path), segment, t);
  const left = new Float64Array(8);
  const right = new Float64Array(8);
  const d = path.data;
  const k = 6 * segment;
  for (let c = 0; c < 2; c++) {
    const p0 = d[k + c];
    const p1 = d[k + 2 + c];
    const p2 = d[k + 4 + c];
    const p3 = d[k + 6 + c];
    const q0 = p0 + (p1 - p0) * t;
    const q1 = p1 + (p2 - p1) * t;
    const q2 = p2 + (p3 - p2) * t;
    const r0 = q0 + (q1 - q0) * t;
    const r1 = q1 + (q2 - q1) * t;
    const m = r0 + (r1 - r0) * t;
    left[c] = p0;
    left[2 + c] = q0;
    left[4 + c] = r0;
    left[6 + c] = m;
    right[c] = m;
    right[2 + c] = r1;
    right[4 + c] = q2;
    right[6 + c] = p3;
  }
  return [left, right];
}

/**
 * A copy of the path with segment `segment` split at t into two segments: the same curve, one
 * more node (at the point at t). With t = 0 or 1 the new segment has length zero.
 * @example splitPath(spline([0, 0, 1, 1, 2, 0]), 1, 0.5).data.length // 2 + 6 * 3
 */
export function splitPath(path: BezierPath, segment: number, t: number): BezierPath {
  const [left, right] = splitSegment(path, segment, t);
  const d = path.data;
  const k = 6 * segment;
  const data = new Float64Array(d.length + 6);
  for (let i = 0; i < k; i++) data[i] = d[i];
  for (let i = 0; i < 8; i++) data[k + i] = left[i];
  for (let i = 2; i < 8; i++) data[k + 6 + i] = right[i];
  for (let i = k + 8; i < d.length; i++) data[i + 6] = d[i];
  return { closed: path.closed, data };
}
