/**
 * The editor's window onto the library (spline/, figure/, tex/, export/): the few functions it
 * calls, in the shapes it calls them. Thin adapters only; the work is done by the library.
 */
import { spline, nearestPoint, tracePath, pointAt, derivativeAt, secondDerivativeAt } from '../spline/index.js';

export { tracePath, pointAt, derivativeAt, secondDerivativeAt };
import type { BezierPath } from '../spline/types.js';
import {
  createFigure,
  defaultStyle as figureDefaultStyle,
  dimenToBp,
  figureFromJSON,
  figureToJSON,
} from '../figure/index.js';
import { resolve } from '../figure/resolve.js';
import type { Dimen, Figure, SplineItem, Style } from '../figure/types.js';
import type { Scene } from '../figure/scene.js';

export { figureFromJSON, figureToJSON };

/** A fresh empty figure: 10 x 6 units of 1 cm, the size the editor opens a new figure with. */
export function newFigure(): Figure {
  return createFigure({
    width: { value: 10, unit: 'PSunit' },
    height: { value: 6, unit: 'PSunit' },
    unit: { value: 1, unit: 'truecm' },
  });
}

/** The manual's default drawing state. */
export function defaultStyle(): Style {
  return figureDefaultStyle();
}

/** `\PSunit` in big points. */
export function unitInBp(unit: Dimen): number {
  return dimenToBp(unit);
}

/** The Bezier path of a spline item (guides included for a directed one), in item coordinates. */
export function splinePath(item: SplineItem): BezierPath {
  const coords =
    item.kind === 'directed' && item.guides
      ? [item.guides[0], item.guides[1], ...item.points, item.guides[2], item.guides[3]]
      : item.points;
  const kind = item.kind === 'directed' && !item.guides ? 'natural' : item.kind;
  return spline(coords, { kind, parameterization: item.parameterization });
}

/** The Scene of a figure (what the canvas paints). */
export function resolveFigure(f: Figure): Scene {
  return resolve(f);
}

/** The point of a Bezier path nearest to (x, y): its segment index, parameter and position. */
export function nearestOnPath(
  path: BezierPath,
  x: number,
  y: number,
): { segment: number; t: number; x: number; y: number } {
  return nearestPoint(path, x, y);
}

/** The natural spline through a draft's points (the spline tool's preview). */
export function draftPath(coords: number[], closed = false): BezierPath {
  return spline(coords, { kind: closed ? 'closed' : 'natural' });
}
