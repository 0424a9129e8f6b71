/**
 * The editor's splines: the Bezier path of a spline item as the overlay and the point insertion
 * see it, the draft's preview curve, and the figure a new document starts with.
 */
import { spline } from '../spline/index.js';
import type { BezierPath } from '../spline/index.js';
import { createFigure } from '../figure/style.js';
import type { Figure, SplineItem } from '../figure/types.js';

/** A fresh empty figure: 10 x 6 units of 1 cm, the size the editor opens a new figure with. */
export function newFigure(): Figure {
  return createFigure({
    width: { value: 10, unit: 'PSunit' },
    height: { value: 6, unit: 'PSunit' },
    unit: { value: 1, unit: 'truecm' },
  });
}

/**
 * The Bezier path of a spline item (guides included for a directed one), in item coordinates;
 * a directed spline still without its guides is drawn natural.
 */
export function splinePath(item: SplineItem): BezierPath {
  const coords =
    item.kind === 'directed' && item.guides
      ? [item.guides[0], item.guides[1], ...item.points, item.guides[2], item.guides[3]]
      : item.points;
  const kind = item.kind === 'directed' && !item.guides ? 'natural' : item.kind;
  return spline(coords, { kind, parameterization: item.parameterization });
}

/** The natural spline through a draft's points (the spline tool's preview), closed for a closed spline. */
export function draftPath(coords: number[], closed = false): BezierPath {
  return spline(coords, { kind: closed ? 'closed' : 'natural' });
}
