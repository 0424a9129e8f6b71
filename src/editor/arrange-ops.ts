/**
 * Arranging items as pure functions of (figure, selection): the stacking order (the order of
 * `figure.items` is the drawing order, and the order the TeX is written in), and aligning and
 * distributing several items by the bounds of what they draw (drawn-bounds.ts: curves by their
 * exact extrema, strokes by half their width, labels by their extent), each item translated as
 * a whole. A chunk of its own, loaded after the page's first paint (arrange.ts).
 */
import type { Figure, Item } from '../figure/types.js';
import type { Scene } from '../figure/scene.js';
import { drawnBounds } from '../figure/drawn-bounds.js';
import type { Bounds } from '../figure/drawn-bounds.js';
import type { AlignEdge, ArrangeName, Arranged, Axis, OrderMove } from './arrange-types.js';
import type { ActionContext } from './actions/action.js';
import { translateItem } from './items.js';
import { selectedItems } from './ops.js';
import type { Edit } from './ops.js';
import { tidy } from './rounding.js';
import type { HandleRef, Selection } from './state.js';

/**
 * The figure with the selection's items moved in the stacking order; several items keep their
 * relative order, and the selection follows them (handles too). `forward` lifts each selected
 * item above the next unselected one (as Figma and Inkscape do), `front` puts them all last.
 * The figure is returned as it was when nothing can move.
 *
 * @example reorder(fig, { items: [0], handles: [] }, 'front')  // item 0 drawn last
 */
export function reorder(fig: Figure, sel: Selection, move: OrderMove): Edit {
  const n = fig.items.length;
  const chosen = new Set(selectedItems(sel).filter((i) => i < n));
  if (!chosen.size) return { figure: fig, selection: sel };
  // order[k] is the old index of the item that ends at place k
  let order = fig.items.map((_, i) => i);
  if (move === 'front' || move === 'back') {
    const mine = order.filter((i) => chosen.has(i)),
      rest = order.filter((i) => !chosen.has(i));
    order = move === 'front' ? [...rest, ...mine] : [...mine, ...rest];
  } else if (move === 'forward') {
    for (let k = n - 2; k >= 0; k--)
      if (chosen.has(order[k]) && !chosen.has(order[k + 1])) [order[k], order[k + 1]] = [order[k + 1], order[k]];
  } else {
    for (let k = 1; k < n; k++)
      if (chosen.has(order[k]) && !chosen.has(order[k - 1])) [order[k], order[k - 1]] = [order[k - 1], order[k]];
  }
  if (order.every((old, k) => old === k)) return { figure: fig, selection: sel };
  const place = new Array<number>(n);
  order.forEach((old, k) => (place[old] = k));
  const selection: Selection = {
    items: sel.items.filter((i) => i < n).map((i) => place[i]),
    handles: sel.handles.filter((r) => r.item < n).map((r): HandleRef => ({ item: place[r.item], h: r.h })),
  };
  return { figure: { ...fig, items: order.map((old) => fig.items[old]) }, selection };
}

/** Whether `reorder` would move anything (for the buttons' and the menu's enabled state). */
export function canReorder(fig: Figure, sel: Selection, move: OrderMove): boolean {
  return reorder(fig, sel, move).figure !== fig;
}

/** The bounds of what each listed item draws (null for one that draws nothing measurable: raw PostScript). */
export function itemBounds(scene: Scene, items: readonly number[]): (Bounds | null)[] {
  const want = new Set(items);
  const byItem = new Map<number, Scene['elements']>();
  for (const e of scene.elements) {
    if (!want.has(e.item)) continue;
    let list = byItem.get(e.item);
    if (!list) byItem.set(e.item, (list = []));
    list.push(e);
  }
  return items.map((i) => {
    const elements = byItem.get(i);
    return elements ? drawnBounds({ ...scene, elements }) : null;
  });
}

/** The selected items with measurable bounds, or a problem when fewer than `min` remain. */
function measured(scene: Scene, sel: Selection, min: number): { items: number[]; boxes: Bounds[] } | string {
  const chosen = selectedItems(sel);
  const all = itemBounds(scene, chosen);
  const items: number[] = [],
    boxes: Bounds[] = [];
  chosen.forEach((i, k) => {
    const b = all[k];
    if (b) {
      items.push(i);
      boxes.push(b);
    }
  });
  if (items.length >= min) return { items, boxes };
  const skipped = chosen.length - items.length;
  return `select ${min} or more items${skipped ? ` (raw PostScript has no bounds to ${min > 2 ? 'space' : 'line up'})` : ''}`;
}

/** The figure with each listed item moved by its own offset. */
function shifted(fig: Figure, items: readonly number[], offsets: readonly [number, number][]): Arranged {
  const out: Item[] = fig.items.slice();
  let moved = 0;
  items.forEach((i, k) => {
    const [dx, dy] = offsets[k].map(tidy);
    if (dx === 0 && dy === 0) return;
    out[i] = translateItem(out[i], dx, dy, fig);
    moved++;
  });
  return { figure: moved ? { ...fig, items: out } : fig, moved };
}

/**
 * Line up two or more selected items by their drawn bounds: their left edges on the leftmost,
 * their horizontal centres on the centre of the bounds of them all, and so on.
 *
 * @example alignItems(fig, resolve(fig), { items: [0, 1], handles: [] }, 'left')
 */
export function alignItems(fig: Figure, scene: Scene, sel: Selection, edge: AlignEdge): Arranged {
  const m = measured(scene, sel, 2);
  if (typeof m === 'string') return { problem: m };
  const { items, boxes } = m;
  const x0 = Math.min(...boxes.map((b) => b.x0)),
    x1 = Math.max(...boxes.map((b) => b.x1));
  const y0 = Math.min(...boxes.map((b) => b.y0)),
    y1 = Math.max(...boxes.map((b) => b.y1));
  const offset = (b: Bounds): [number, number] => {
    switch (edge) {
      case 'left':
        return [x0 - b.x0, 0];
      case 'right':
        return [x1 - b.x1, 0];
      case 'center':
        return [(x0 + x1) / 2 - (b.x0 + b.x1) / 2, 0];
      case 'bottom':
        return [0, y0 - b.y0];
      case 'top':
        return [0, y1 - b.y1];
      case 'middle':
        return [0, (y0 + y1) / 2 - (b.y0 + b.y1) / 2];
    }
  };
  return shifted(fig, items, boxes.map(offset));
}

/**
 * Spread three or more selected items along an axis with equal gaps between their drawn
 * bounds: the outermost two stay, the others are placed in the order of their centres, each the
 * same gap after the one before (a negative gap, when the items are wider than the span, makes
 * them overlap evenly).
 */
export function distributeItems(fig: Figure, scene: Scene, sel: Selection, axis: Axis): Arranged {
  const m = measured(scene, sel, 3);
  if (typeof m === 'string') return { problem: m };
  const lo = (b: Bounds) => (axis === 'horizontal' ? b.x0 : b.y0);
  const hi = (b: Bounds) => (axis === 'horizontal' ? b.x1 : b.y1);
  const k = m.items.map((_, j) => j).sort((a, b) => lo(m.boxes[a]) + hi(m.boxes[a]) - lo(m.boxes[b]) - hi(m.boxes[b]));
  const boxes = k.map((j) => m.boxes[j]);
  const start = Math.min(...boxes.map(lo)),
    end = Math.max(...boxes.map(hi));
  const sizes = boxes.reduce((s, b) => s + hi(b) - lo(b), 0);
  const gap = (end - start - sizes) / (boxes.length - 1);
  let at = start;
  const offsets = boxes.map((b): [number, number] => {
    const d = at - lo(b);
    at += hi(b) - lo(b) + gap;
    return axis === 'horizontal' ? [d, 0] : [0, d];
  });
  return shifted(
    fig,
    k.map((j) => m.items[j]),
    offsets,
  );
}

const count = (n: number) => `${n} item${n === 1 ? '' : 's'}`;

/** What an arranging command does to the figure and the selection now. */
function compute(
  ed: ActionContext,
  name: ArrangeName,
): { figure: Figure; selection?: Selection; moved: number } | { problem: string } {
  const [verb, how] = name.split('.') as ['order' | 'align' | 'distribute', string];
  const { figure, scene } = ed,
    sel = ed.ui.selection;
  if (verb === 'order') {
    const r = reorder(figure, sel, how as OrderMove);
    return { ...r, moved: r.figure === figure ? 0 : selectedItems(r.selection).length };
  }
  return verb === 'align'
    ? alignItems(figure, scene, sel, how as AlignEdge)
    : distributeItems(figure, scene, sel, how as Axis);
}

/** Whether an arranging command can run: a stacking move that would move something, align with two items, distribute with three. */
export function canArrange(ed: ActionContext, name: ArrangeName): boolean {
  if (name.startsWith('order.')) return canReorder(ed.figure, ed.ui.selection, name.slice(6) as OrderMove);
  return selectedItems(ed.ui.selection).length >= (name.startsWith('align.') ? 2 : 3);
}

/** Run an arranging command as one undo step (the selection follows a stacking move), and say what it did or why not. */
export function arrange(ed: ActionContext, name: ArrangeName, label: string): void {
  const r = compute(ed, name);
  if ('problem' in r) return ed.setMessage(`${label}: ${r.problem}`);
  if (!r.moved) return ed.setMessage(`${label}: ${name.startsWith('order.') ? 'nothing to move' : 'already so'}`);
  ed.setFigure(r.figure);
  if (r.selection) {
    ed.select(r.selection);
    const top = Math.max(...r.selection.items) + 1;
    return ed.setMessage(`${label}: ${count(r.selection.items.length)}, now drawn ${top} of ${r.figure.items.length}`);
  }
  ed.setMessage(`${label}: moved ${count(r.moved)}`);
}
