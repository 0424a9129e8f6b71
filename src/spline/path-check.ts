import type { BezierPath } from './types.js';
import { describe } from './buffers.js';

/** Checks a BezierPath argument (2 + 6m numbers, m >= 0); returns its segment count. @internal */
export function checkPath(path: BezierPath, name = 'path'): number {
  if (path === null || typeof path !== 'object')
    throw new TypeError(`${name} must be a BezierPath, got ${describe(path)}`);
  const data = path.data;
  if (data === null || typeof data !== 'object' || typeof data.length !== 'number') {
    throw new TypeError(`${name}.data must be an array-like of numbers, got ${describe(data)}`);
  }
  if (data.length < 2 || (data.length - 2) % 6 !== 0) {
    throw new RangeError(`${name}.data must hold 2 + 6m numbers (m segments), got ${data.length}`);
  }
  return (data.length - 2) / 6;
}

/** Checks a segment index and a parameter t in [0, 1]. @internal */
export function checkSegment(segments: number, segment: number, t: number): void {
  if (!Number.isInteger(segment) || segment < 0 || segment >= segments) {
    throw new RangeError(`segment must be an integer in [0, ${segments - 1}], got ${describe(segment)}`);
  }
  if (typeof t !== 'number' || !(t >= 0 && t <= 1))
    throw new RangeError(`t must be a number in [0, 1], got ${describe(t)}`);
}

/** The number of Bezier segments of a path. @example segmentCount(spline([0, 0, 1, 1, 2, 0])) // 2 */
export function segmentCount(path: BezierPath): number {
  return checkPath(path);
}
