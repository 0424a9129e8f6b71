/**
 * The kind badge: a small label by a selected curve saying what it is (Natural, Closed,
 * Directed, Parabolic, and the parameterization when it is not uniform). The page draws it
 * (ui/canvas-chrome.ts); this decides whether it shows, what it says and where it goes, so it is
 * tested without a browser.
 */
import type { SplineKind } from '../figure/types.js';
import { KINDS } from './actions/edit.js';
import type { Editor } from './editor.js';
import { selectedItems } from './ops.js';

/** What the badge shows, and the screen box (CSS pixels of the canvas) of the curve it labels. */
export interface CurveBadge {
  item: number;
  kind: SplineKind;
  /** What the badge reads: "Closed", "Natural · chordal". */
  text: string;
  /** The kind a click on the badge switches the curve to (the next in the toolbar's order). */
  next: SplineKind;
  nextLabel: string;
  /** The curve's bounding box on screen (its Bezier control points' hull, which holds the curve). */
  box: { left: number; top: number; right: number; bottom: number };
}

/** The badge for the editor's selection: one spline selected (by itself or by its points), else null. */
export function curveBadge(ed: Pick<Editor, 'figure' | 'scene' | 'ui' | 'docToScreen'>): CurveBadge | null {
  const items = selectedItems(ed.ui.selection);
  if (items.length !== 1) return null;
  const item = items[0];
  const it = ed.figure.items[item];
  if (it?.type !== 'spline') return null;
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  for (const e of ed.scene.elements) {
    if (e.type !== 'path' || e.item !== item) continue;
    const c = e.coords;
    for (let i = 0; i < c.length; i += 2) {
      if (c[i] < x0) x0 = c[i];
      if (c[i] > x1) x1 = c[i];
      if (c[i + 1] < y0) y0 = c[i + 1];
      if (c[i + 1] > y1) y1 = c[i + 1];
    }
  }
  // a spline the scene could not draw (too few points) has no box to stand by
  if (!(x0 <= x1)) return null;
  const a = ed.docToScreen(x0, y1),
    b = ed.docToScreen(x1, y0);
  const k = KINDS.findIndex(([kind]) => kind === it.kind);
  const [next, nextLabel] = KINDS[(k + 1) % KINDS.length];
  const name = KINDS[k][1];
  return {
    item,
    kind: it.kind,
    text: it.parameterization === 'uniform' ? name : `${name} \u00b7 ${it.parameterization}`,
    next,
    nextLabel,
    box: { left: a.x, top: a.y, right: b.x, bottom: b.y },
  };
}
