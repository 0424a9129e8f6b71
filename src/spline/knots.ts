import type { Parameterization } from './types.js';

/**
 * Relative floor of a knot interval: a chordal or centripetal interval shorter than
 * `KNOT_FLOOR` times the mean interval (a repeated point gives 0) is raised to it, so that no
 * division by zero happens. See `computeKnotIntervals`.
 * @example spline([0, 0, 1, 1, 1, 1, 2, 0], { parameterization: 'chordal' }) // the repeated point gets 1e-12 x the mean interval
 */
export const KNOT_FLOOR = 1e-12;

/**
 * Writes the knot intervals h_0 .. h_{m-1} of the n points `coords[offset ..]` into
 * `h[0 .. m)`, where m = n - 1 for an open curve and m = n for a closed one (h_{n-1} is the
 * interval from the last point back to the first). These are the intervals the solvers use,
 * up to a common factor (the curve does not depend on their scale):
 *
 * - `uniform`: every h_i = 1.
 * - `chordal`: h_i = |a_{i+1} - a_i|;  `centripetal`: h_i = |a_{i+1} - a_i|^(1/2); here
 *   divided by their mean.
 * - Zero intervals (coincident consecutive points): an interval below `KNOT_FLOOR` times the
 *   mean is raised to that floor. The spline then passes the repeated point with (almost)
 *   zero speed, as at a doubled knot: it may turn a corner there, and never makes NaN.
 * - If every interval is zero (all points equal) the intervals are uniform.
 *
 * @example
 * const h = new Float64Array(2);
 * computeKnotIntervals(new Float64Array([0, 0, 3, 4, 3, 5]), 0, 3, false, 'chordal', h); // h = [5/3, 1/3]
 */
export function computeKnotIntervals(
  coords: Float64Array,
  offset: number,
  n: number,
  closed: boolean,
  parameterization: Parameterization,
  h: Float64Array,
): void {
  writeKnotIntervals(coords, h, { offset, count: n, closed, parameterization, start: 0, stride: 1 });
}

/**
 * Which intervals `writeKnotIntervals` computes, and where it puts them: those of the `count`
 * points `coords[offset ..]` (closed: back to the first too), interval i at
 * `h[start + stride * i]`. @internal
 */
export interface IntervalLayout {
  offset: number;
  count: number;
  closed: boolean;
  parameterization: Parameterization;
  start: number;
  stride: number;
}

/** 2^600, by which subnormal intervals are raised (exactly) before they are divided by their mean. */
const RAISE = 2 ** 600;

/** `computeKnotIntervals` with the layout of the result as an option. @internal */
export function writeKnotIntervals(coords: Float64Array, h: Float64Array, layout: IntervalLayout): void {
  const { offset, count: n, closed, parameterization, start, stride } = layout;
  const m = closed ? n : n - 1;
  const end = start + stride * m;
  if (parameterization === 'uniform') {
    for (let p = start; p < end; p += stride) h[p] = 1;
    return;
  }
  const last = offset + 2 * (n - 1);
  let sum = 0;
  for (let p = start, j = offset; p < end; p += stride, j += 2) {
    const k = j === last ? offset : j + 2;
    const dx = coords[k] - coords[j];
    const dy = coords[k + 1] - coords[j + 1];
    let c = Math.sqrt(dx * dx + dy * dy);
    // Below 1e-150 the squares may have underflowed, above 1e150 overflowed: hypot is exact.
    if (!(c > 1e-150 && c < 1e150) && (dx !== 0 || dy !== 0)) c = Math.hypot(dx, dy);
    const v = parameterization === 'centripetal' ? Math.sqrt(c) : c;
    h[p] = v;
    sum += v;
  }
  if (!(sum > 0)) {
    for (let p = start; p < end; p += stride) h[p] = 1;
    return;
  }
  let mean = sum / m;
  // Subnormal chords (spacing about 1e-310): 1 / mean would overflow to an infinity.
  if (mean < 1 / RAISE) {
    for (let p = start; p < end; p += stride) h[p] *= RAISE;
    mean *= RAISE;
  }
  const scale = 1 / mean;
  for (let p = start; p < end; p += stride) {
    const v = h[p] * scale;
    h[p] = v < KNOT_FLOOR ? KNOT_FLOOR : v;
  }
}
