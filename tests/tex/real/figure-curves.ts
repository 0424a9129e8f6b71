/**
 * What a figure read from TeX must draw, for comparing with TeX's own drawing: the Bezier data
 * of each uniform spline, as the solver computes it (TeX's fixed-point result lies within
 * `texTolerance` of it).
 */
import { spline } from '../../../src/spline/index.js';
import type { Figure } from '../../../src/figure/types.js';

/** The control points the figure's splines must have, in drawing order (`x0 y0 c1x c1y c2x c2y x y ...`). */
export function expectedCurves(f: Figure): number[][] {
  const out: number[][] = [];
  for (const it of f.items) {
    if (it.type !== 'spline') continue;
    const coords = it.guides ? [it.guides[0], it.guides[1], ...it.points, it.guides[2], it.guides[3]] : it.points;
    out.push(Array.from(spline(coords, { kind: it.kind, parameterization: it.parameterization }).data));
  }
  return out;
}
