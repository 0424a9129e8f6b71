import type { Parameterization } from './types.js';

/**
 * Relative floor of a knot interval: a chordal or centripetal interval shorter than
 * `KNOT_FLOOR` times the mean interval (a repeated point gives 0) is raised to it, so that no
 * division by zero happens. See `computeKnotIntervals`.
 */
export const KNOT_FLOOR = 1e-12;

/**
 * Writes the knot intervals h_0 .. h_{m-1} of the points `coords[offset ..]` (n points) into
 * `h[0 .. m)`, where m = n - 1 for an open curve and m = n for a closed one (h_{n-1} is the
 * interval from the last point back to the first).
 *
 * - `uniform`: every h_i = 1.
 * - `chordal`: h_i = |a_{i+1} - a_i|;  `centripetal`: h_i = |a_{i+1} - a_i|^(1/2).
 * - Zero intervals (coincident consecutive points): an interval below `KNOT_FLOOR` times the
 *   mean interval is raised to that floor. The spline then passes the repeated point with
 *   (almost) zero speed, as a doubled knot does: it may turn a corner there, and never makes NaN.
 * - If every interval is zero (all points equal) the intervals are uniform.
 *
 * The spline does not depend on the scale of the intervals, so they are not normalised.
 *
 * @example
 * const h = new Float64Array(2);
 * computeKnotIntervals(new Float64Array([0, 0, 3, 4, 3, 5]), 0, 3, false, 'chordal', h); // h = [5, 1]
 */
export function computeKnotIntervals(
  coords: Float64Array,
  offset: number,
  n: number,
  closed: boolean,
  parameterization: Parameterization,
  h: Float64Array,
): void {
  const m = closed ? n : n - 1;
  if (parameterization === 'uniform') {
    h.fill(1, 0, m);
    return;
  }
  const centripetal = parameterization === 'centripetal';
  const last = offset + 2 * (n - 1);
  let sum = 0;
  let min = Infinity;
  for (let i = 0, j = offset; i < m; i++, j += 2) {
    const k = j === last ? offset : j + 2;
    const dx = coords[k] - coords[j];
    const dy = coords[k + 1] - coords[j + 1];
    let c = Math.sqrt(dx * dx + dy * dy);
    // Below 1e-150 the squares may have underflowed: hypot is exact there (and rarely needed).
    if (c < 1e-150 && (dx !== 0 || dy !== 0)) c = Math.hypot(dx, dy);
    const v = centripetal ? Math.sqrt(c) : c;
    h[i] = v;
    sum += v;
    if (v < min) min = v;
  }
  if (!(sum > 0)) {
    h.fill(1, 0, m);
    return;
  }
  const floor = (KNOT_FLOOR * sum) / m;
  if (min < floor) {
    for (let i = 0; i < m; i++) if (h[i] < floor) h[i] = floor;
  }
}
