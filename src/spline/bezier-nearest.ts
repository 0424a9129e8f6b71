import type { BezierPath, NearestPoint } from './types.js';
import { checkPath } from './path-check.js';
import { describe } from './buffers.js';

/** Samples per segment for the coarse search; refined minima are exact to rounding. */
const SAMPLES = 16;

/**
 * The point of a path nearest to (x, y): segment index, parameter t in [0, 1], the point and
 * its distance. For "insert a point where the user clicks": the editor turns (segment, t)
 * into a new spline point between points `segment` and `segment + 1`.
 *
 * Method: each segment is sampled at 17 parameters; around every sampled local minimum of the
 * distance, the root of f(t) = (B(t) - P) . B'(t) is found by Newton's method safeguarded by
 * bisection inside the bracketing samples, and the segment ends are candidates too. Minima
 * closer together than 1/16 in t on one segment (only near a cusp) may be merged.
 *
 * @example
 * nearestPoint(spline([0, 0, 3, 0]), 1, 2) // { segment: 0, t: 1/3, x: 1, y: 0, distance: 2 }
 */
export function nearestPoint(path: BezierPath, x: number, y: number): NearestPoint {
  const m = checkPath(path);
  if (typeof x !== 'number' || !Number.isFinite(x))
    throw new RangeError(`x must be a finite number, got ${describe(x)}`);
  if (typeof y !== 'number' || !Number.isFinite(y))
    throw new RangeError(`y must be a finite number, got ${describe(y)}`);
  const d = path.data;
  const best: NearestPoint = { segment: 0, t: 0, x: d[0], y: d[1], distance: Math.hypot(d[0] - x, d[1] - y) };
  const dist = new Float64Array(SAMPLES + 1);
  for (let s = 0; s < m; s++) {
    const k = 6 * s;
    // Coefficients of B(t) - P = A t^3 + B t^2 + C t + D, per axis.
    const ax = -d[k] + 3 * d[k + 2] - 3 * d[k + 4] + d[k + 6];
    const bx = 3 * d[k] - 6 * d[k + 2] + 3 * d[k + 4];
    const cx = 3 * (d[k + 2] - d[k]);
    const dx = d[k] - x;
    const ay = -d[k + 1] + 3 * d[k + 3] - 3 * d[k + 5] + d[k + 7];
    const by = 3 * d[k + 1] - 6 * d[k + 3] + 3 * d[k + 5];
    const cy = 3 * (d[k + 3] - d[k + 1]);
    const dy = d[k + 1] - y;
    const ex = (t: number) => ((ax * t + bx) * t + cx) * t + dx;
    const ey = (t: number) => ((ay * t + by) * t + cy) * t + dy;
    // f(t) = (B - P) . B' and f'(t) = B' . B' + (B - P) . B''.
    const f = (t: number) => ex(t) * ((3 * ax * t + 2 * bx) * t + cx) + ey(t) * ((3 * ay * t + 2 * by) * t + cy);
    const fp = (t: number) => {
      const vx = (3 * ax * t + 2 * bx) * t + cx;
      const vy = (3 * ay * t + 2 * by) * t + cy;
      return vx * vx + vy * vy + ex(t) * (6 * ax * t + 2 * bx) + ey(t) * (6 * ay * t + 2 * by);
    };
    const consider = (t: number) => {
      const px = ex(t);
      const py = ey(t);
      const dd = Math.hypot(px, py);
      if (dd < best.distance) {
        best.segment = s;
        best.t = t;
        best.x = px + x;
        best.y = py + y;
        best.distance = dd;
      }
    };
    for (let i = 0; i <= SAMPLES; i++) {
      const t = i / SAMPLES;
      dist[i] = Math.hypot(ex(t), ey(t));
    }
    consider(0);
    consider(1);
    for (let i = 0; i <= SAMPLES; i++) {
      const left = i === 0 ? Infinity : dist[i - 1];
      const right = i === SAMPLES ? Infinity : dist[i + 1];
      if (!(dist[i] <= left && dist[i] <= right)) continue;
      let lo = i === 0 ? 0 : (i - 1) / SAMPLES;
      let hi = i === SAMPLES ? 1 : (i + 1) / SAMPLES;
      let flo = f(lo);
      const fhi = f(hi);
      if (!(flo < 0 && fhi > 0)) continue; // no interior minimum here: the ends were considered
      let t = i / SAMPLES;
      for (let iter = 0; iter < 60; iter++) {
        const ft = f(t);
        if (ft === 0) break;
        if (ft < 0 === flo < 0) {
          lo = t;
          flo = ft;
        } else hi = t;
        const dfd = fp(t);
        let next = dfd > 0 ? t - ft / dfd : NaN;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (Math.abs(next - t) <= 1e-15) {
          t = next;
          break;
        }
        t = next;
      }
      consider(t);
    }
  }
  return best;
}
