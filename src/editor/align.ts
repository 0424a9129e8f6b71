/**
 * Aligning and distributing several items by the bounds of what they draw (drawn-bounds.ts:
 * curves by their exact extrema, strokes by half their width, labels by their extent), each
 * item translated as a whole.
 */
import type { Figure, Item } from '../figure/types.js';
import type { Scene } from '../figure/scene.js';
import { drawnBounds } from '../figure/drawn-bounds.js';
import type { Bounds } from '../figure/drawn-bounds.js';
import type { AlignEdge, Arranged, Axis } from './arrange.js';
import { translateItem } from './items.js';
import { selectedItems } from './ops.js';
import { tidy } from './rounding.js';
import type { Selection } from './state.js';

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
