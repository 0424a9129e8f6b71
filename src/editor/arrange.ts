/**
 * Arranging items as pure functions of (figure, selection): the stacking order (the order of
 * `figure.items` is the drawing order, and the order the TeX is written in), and the loading of
 * align and distribute (align.ts), which measure items by the bounds of what they draw: that
 * measure is a chunk of its own, shared with the SVG and PostScript back ends, loaded after the
 * page's first paint like them.
 */
import type { Figure } from '../figure/types.js';
import { selectedItems } from './ops.js';
import type { Edit } from './ops.js';
import type { HandleRef, Selection } from './state.js';
import type * as Align from './align.js';

/** A move in the stacking order: one place up or down, or all the way. */
export type OrderMove = 'forward' | 'backward' | 'front' | 'back';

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

/** Which edges or centres to line up. */
export type AlignEdge = 'left' | 'center' | 'right' | 'top' | 'middle' | 'bottom';

/** The axis to spread items along. */
export type Axis = 'horizontal' | 'vertical';

/** What an arrangement did: the new figure, or why nothing was done. */
export type Arranged = { figure: Figure; moved: number } | { problem: string };

let align: typeof Align | null = null;
let loading: Promise<void> | null = null;

/** Loads align and distribute (once; later calls share the first load). */
export function loadAlign(): Promise<void> {
  loading ??= import('./align.js').then(
    (m) => {
      align = m;
    },
    (e: unknown) => {
      loading = null; // a failed fetch (offline) may be tried again
      throw e;
    },
  );
  return loading;
}

/** Align and distribute, or null while they load (`loadAlign` starts it). */
export function aligner(): typeof Align | null {
  if (!align) void loadAlign().catch(() => {});
  return align;
}
