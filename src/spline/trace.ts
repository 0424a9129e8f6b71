import type { BezierPath, PathContext } from './types.js';
import { checkPath } from './path-check.js';
import { describe } from './buffers.js';

/**
 * Traces a path into a Canvas-like context: `moveTo` the start, one `bezierCurveTo` per
 * segment, and `closePath` for a closed path. Returns the context. Works with a
 * `CanvasRenderingContext2D`, a `Path2D`, d3-path's `path()` (which then gives SVG path data),
 * or any object with those three methods; the digits belong to the context, not to the math.
 * @example
 * const ctx = canvas.getContext('2d');
 * ctx.beginPath();
 * tracePath(spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed' }), ctx);
 * ctx.stroke();
 */
export function tracePath<C extends PathContext>(path: BezierPath, context: C): C {
  const m = checkPath(path);
  if (
    context === null ||
    typeof context !== 'object' ||
    typeof context.moveTo !== 'function' ||
    typeof context.bezierCurveTo !== 'function' ||
    typeof context.closePath !== 'function'
  ) {
    throw new TypeError(`context must have moveTo, bezierCurveTo and closePath methods, got ${describe(context)}`);
  }
  const d = path.data;
  context.moveTo(d[0], d[1]);
  for (let s = 0, k = 2; s < m; s++, k += 6) {
    context.bezierCurveTo(d[k], d[k + 1], d[k + 2], d[k + 3], d[k + 4], d[k + 5]);
  }
  if (path.closed) context.closePath();
  return context;
}
