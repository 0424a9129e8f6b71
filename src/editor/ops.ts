/**
 * Document commands as pure functions of (figure, selection): delete, nudge, kind, style,
 * insert a point, duplicate. The editor wraps each into one undo step.
 */
import type { Figure, Item, Parameterization, SplineItem, SplineKind, Style } from '../figure/types.js';
import { nearestPoint } from '../spline/index.js';
import { splinePath } from './lib.js';
import {
  GUIDE0,
  GUIDE1,
  hasPointList,
  insertPoint,
  itemOffset,
  removeHandles,
  setHandle,
  handlePos,
  translateItem,
} from './items.js';
import { segmentDistance2 } from './hit.js';
import { placed, tidy } from './rounding.js';
import type { HandleRef, Selection } from './state.js';
import { EMPTY_SELECTION } from './state.js';

/** A document change with the selection that goes with it. */
export interface Edit {
  figure: Figure;
  selection: Selection;
}

/** Items touched by a selection: selected items plus the owners of selected handles. */
export function selectedItems(sel: Selection): number[] {
  const s = new Set(sel.items);
  for (const h of sel.handles) s.add(h.item);
  return [...s].sort((a, b) => a - b);
}

/** Delete the selected points, or (with no points selected) the selected items. */
export function deleteSelection(fig: Figure, sel: Selection): Edit {
  if (sel.handles.length) {
    const byItem = new Map<number, number[]>();
    for (const { item, h } of sel.handles) byItem.set(item, [...(byItem.get(item) ?? []), h]);
    const items: (Item | null)[] = fig.items.slice();
    for (const [i, hs] of byItem) items[i] = removeHandles(fig.items[i], hs);
    const kept = items.filter((x): x is Item => x !== null);
    const survivors = [...byItem.keys()]
      .filter((i) => items[i] !== null)
      .map((i) => items.slice(0, i).filter((x) => x !== null).length);
    return { figure: { ...fig, items: kept }, selection: { items: survivors, handles: [] } };
  }
  if (!sel.items.length) return { figure: fig, selection: sel };
  const drop = new Set(sel.items);
  return { figure: { ...fig, items: fig.items.filter((_, i) => !drop.has(i)) }, selection: EMPTY_SELECTION };
}

/** Move the selected points (or, with none, the selected items) by (dx, dy). */
export function moveSelection(fig: Figure, sel: Selection, dx: number, dy: number): Figure {
  if (sel.handles.length) return moveHandles(fig, sel.handles, dx, dy);
  const items = fig.items.slice();
  for (const i of sel.items) if (items[i]) items[i] = translateItem(items[i], dx, dy, fig);
  return { ...fig, items };
}

/**
 * `start` with the handles moved by (dx, dy) from where they are in `start` (a drag recomputes
 * from its start figure). The end point of a directed spline carries its guide along, so the
 * end tangent keeps its direction.
 */
export function moveHandles(start: Figure, handles: readonly HandleRef[], dx: number, dy: number): Figure {
  const items = start.items.slice();
  const moving = new Map<number, Set<number>>();
  for (const { item, h } of handles) {
    if (!moving.has(item)) moving.set(item, new Set());
    moving.get(item)!.add(h);
  }
  for (const [i, hs] of moving) {
    const orig = start.items[i];
    if (!orig) continue;
    const all = new Set(hs);
    if (orig.type === 'spline' && orig.kind === 'directed' && orig.guides) {
      const last = orig.points.length / 2 - 1;
      if (hs.has(0)) all.add(GUIDE0);
      if (hs.has(last)) all.add(GUIDE1);
    }
    let item: Item = orig;
    for (const h of all) {
      const [x, y] = handlePos(orig, h);
      item = setHandle(item, h, tidy(x + dx), tidy(y + dy));
    }
    // An arrow's ends may not meet (the arrowhead would have no direction): it stays as it was.
    const p = item.type === 'arrow' ? item.points : null;
    if (!p || p[0] !== p[2] || p[1] !== p[3]) items[i] = item;
  }
  return { ...start, items };
}

/**
 * The guide points a_0, a_{n+1} that make a directed spline start and end with the tangents of
 * the item's current curve: g0 = 2 a_1 - z_1, g1 = 2 a_n - w_{n-1} (equations (***)).
 */
export function tangentGuides(item: SplineItem): [number, number, number, number] {
  const p = item.points;
  const n = p.length / 2;
  const d = splinePath(item).data;
  const segs = (d.length - 2) / 6;
  // Closed curves have one more segment (a_n -> a_1); the end tangent at a_n is segment n-1's.
  const lastSeg = item.kind === 'closed' ? Math.min(n - 2, segs - 1) : segs - 1;
  const z1x = d[2],
    z1y = d[3];
  const w = 2 + 6 * lastSeg;
  const wx = d[w + 2],
    wy = d[w + 3];
  return [2 * p[0] - z1x, 2 * p[1] - z1y, 2 * p[2 * n - 2] - wx, 2 * p[2 * n - 1] - wy];
}

/** Set the kind of the selected splines; switching to directed keeps the curve where it is. */
export function setKind(fig: Figure, items: readonly number[], kind: SplineKind): Figure {
  let changed = false;
  const out = fig.items.map((it, i) => {
    if (!items.includes(i) || it.type !== 'spline' || it.kind === kind) return it;
    changed = true;
    const next: SplineItem = { ...it, kind };
    if (kind === 'directed') next.guides = tangentGuides(it);
    return next;
  });
  return changed ? { ...fig, items: out } : fig;
}

/** Set the parameterization of the selected splines. */
export function setParameterization(fig: Figure, items: readonly number[], p: Parameterization): Figure {
  let changed = false;
  const out = fig.items.map((it, i) => {
    if (!items.includes(i) || it.type !== 'spline' || it.parameterization === p) return it;
    changed = true;
    return { ...it, parameterization: p };
  });
  return changed ? { ...fig, items: out } : fig;
}

/** Apply a style change to the given items. */
export function setStyle(fig: Figure, items: readonly number[], patch: Partial<Style>): Figure {
  if (!items.length) return fig;
  return {
    ...fig,
    items: fig.items.map((it, i) => (items.includes(i) ? { ...it, style: { ...it.style, ...patch } } : it)),
  };
}

/** Change an item by a function. */
export function updateItem(fig: Figure, i: number, fn: (it: Item) => Item): Figure {
  const items = fig.items.slice();
  items[i] = fn(items[i]);
  return { ...fig, items };
}

/**
 * Insert a point into a spline or polyline at the point of its path nearest to (px, py)
 * (figure coordinates). Returns the edit and the new point's handle, or null if not a curve.
 */
export function insertPointNear(
  fig: Figure,
  i: number,
  px: number,
  py: number,
): { figure: Figure; handle: HandleRef } | null {
  const item = fig.items[i];
  if (!item || !hasPointList(item) || item.type === 'arrow' || item.type === 'marks') return null;
  const [ox, oy] = itemOffset(fig, item);
  const x = px + ox,
    y = py + oy;
  let seg = 0,
    qx = x,
    qy = y;
  if (item.type === 'spline') {
    const near = nearestPoint(splinePath(item), x, y);
    seg = near.segment;
    qx = near.x;
    qy = near.y;
  } else {
    const p = item.points,
      n = p.length / 2;
    const m = item.closed ? n : n - 1;
    let best = Infinity;
    for (let s = 0; s < m; s++) {
      const a = s,
        b = (s + 1) % n;
      const [d2, t] = segmentDistance2(x, y, p[2 * a], p[2 * a + 1], p[2 * b], p[2 * b + 1]);
      if (d2 < best) {
        best = d2;
        seg = s;
        qx = p[2 * a] + t * (p[2 * b] - p[2 * a]);
        qy = p[2 * a + 1] + t * (p[2 * b + 1] - p[2 * a + 1]);
      }
    }
  }
  const next = insertPoint(item, seg + 1, placed(qx), placed(qy));
  const items = fig.items.slice();
  items[i] = next;
  return { figure: { ...fig, items }, handle: { item: i, h: seg + 1 } };
}

/** Copies of the selected items, appended and offset by (dx, dy); the copies become the selection. */
export function duplicate(fig: Figure, sel: Selection, dx: number, dy: number): Edit {
  const src = selectedItems(sel);
  if (!src.length) return { figure: fig, selection: sel };
  const copies = src.map((i) => translateItem(fig.items[i], dx, dy, fig));
  const n = fig.items.length;
  return {
    figure: { ...fig, items: [...fig.items, ...copies] },
    selection: { items: copies.map((_, k) => n + k), handles: [] },
  };
}
