/**
 * Editing operations on single Figure items, as pure functions returning new items.
 *
 * Every item exposes numbered handles (the points a user can drag): a curve's points, a
 * directed spline's two guide points (GUIDE0, GUIDE1), a circle's centre and rim, an arc's
 * centre, start and end. Coordinates here are the item's own (see `itemOffset`).
 */
import type { Figure, Item, SplineItem } from '../figure/types.js';
import { roundTo, tidy } from './rounding.js';

/** Handle number of a directed spline's guide a_0. */
export const GUIDE0 = -1;
/** Handle number of a directed spline's guide a_{n+1}. */
export const GUIDE1 = -2;

/** The items whose points are a list the user can extend, insert into and edit in the table. */
export type PointListItem = Extract<Item, { points: number[] }>;

/** Whether an item's geometry is a point list (spline, polyline, marks, arrow). */
export function hasPointList(item: Item): item is PointListItem {
  return item.type === 'spline' || item.type === 'polyline' || item.type === 'marks' || item.type === 'arrow';
}

/** Fewest points an item of this kind keeps; deleting more removes the item. */
export function minPoints(item: Item): number {
  switch (item.type) {
    case 'spline':
      return 3;
    case 'polyline':
      return 2;
    case 'arrow':
      return 2;
    case 'marks':
      return 1;
    default:
      return 1;
  }
}

/**
 * Offset from figure coordinates to the item's: item = figure + offset. An item drawn under
 * another `\llcoords` names the box's lower-left corner `item.origin` instead of `figure.origin`.
 */
export function itemOffset(figure: Figure, item: Item): [number, number] {
  if (!item.origin) return [0, 0];
  return [item.origin[0] - figure.origin[0], item.origin[1] - figure.origin[1]];
}

/** The handle numbers of an item, in drawing order. */
export function handlesOf(item: Item): number[] {
  const out: number[] = [];
  switch (item.type) {
    case 'spline':
      if (item.kind === 'directed' && item.guides) out.push(GUIDE0);
      for (let i = 0; i < item.points.length / 2; i++) out.push(i);
      if (item.kind === 'directed' && item.guides) out.push(GUIDE1);
      return out;
    case 'polyline':
    case 'marks':
    case 'arrow':
      for (let i = 0; i < item.points.length / 2; i++) out.push(i);
      return out;
    case 'circle':
      return [0, 1];
    case 'arc':
      return [0, 1, 2];
    case 'label':
    case 'longpath':
      return [0];
    case 'ps':
      return [];
  }
}

/** How many handles an item has: `handlesOf(item).length` without building the list (per frame). */
export function handleCount(item: Item): number {
  switch (item.type) {
    case 'spline':
      return Math.ceil(item.points.length / 2) + (item.kind === 'directed' && item.guides ? 2 : 0);
    case 'polyline':
    case 'marks':
    case 'arrow':
      return Math.ceil(item.points.length / 2);
    case 'circle':
      return 2;
    case 'arc':
      return 3;
    case 'label':
    case 'longpath':
      return 1;
    case 'ps':
      return 0;
  }
}

/** Where a handle is, in item coordinates. */
export function handlePos(item: Item, h: number): [number, number] {
  switch (item.type) {
    case 'spline':
      if (h === GUIDE0 && item.guides) return [item.guides[0], item.guides[1]];
      if (h === GUIDE1 && item.guides) return [item.guides[2], item.guides[3]];
      return [item.points[2 * h], item.points[2 * h + 1]];
    case 'polyline':
    case 'marks':
    case 'arrow':
      return [item.points[2 * h], item.points[2 * h + 1]];
    case 'circle':
      return h === 0 ? [item.x, item.y] : [item.x + item.r, item.y];
    case 'arc': {
      if (h === 0) return [item.x, item.y];
      const a = ((h === 1 ? item.start : item.end) * Math.PI) / 180;
      return [item.x + item.r * Math.cos(a), item.y + item.r * Math.sin(a)];
    }
    case 'label':
    case 'longpath':
      return [item.x, item.y];
    case 'ps':
      return [0, 0];
  }
}

function withPoint(points: number[], h: number, x: number, y: number): number[] {
  const p = points.slice();
  p[2 * h] = x;
  p[2 * h + 1] = y;
  return p;
}

/** An angle made by dragging an arc's handle, in degrees, to 6 decimals. */
const deg = (rad: number) => roundTo((rad * 180) / Math.PI, 6);

/** The item with one handle moved to (x, y). */
export function setHandle(item: Item, h: number, x: number, y: number): Item {
  switch (item.type) {
    case 'spline': {
      if ((h === GUIDE0 || h === GUIDE1) && item.guides) {
        const g = item.guides.slice() as [number, number, number, number];
        const k = h === GUIDE0 ? 0 : 2;
        g[k] = x;
        g[k + 1] = y;
        return { ...item, guides: g };
      }
      return { ...item, points: withPoint(item.points, h, x, y) };
    }
    case 'polyline':
    case 'marks':
      return { ...item, points: withPoint(item.points, h, x, y) };
    case 'arrow':
      return { ...item, points: withPoint(item.points, h, x, y) as [number, number, number, number] };
    case 'circle':
      if (h === 0) return { ...item, x, y };
      return { ...item, r: Math.max(Math.hypot(x - item.x, y - item.y), 1e-6) };
    case 'arc': {
      if (h === 0) return { ...item, x, y };
      const r = Math.max(Math.hypot(x - item.x, y - item.y), 1e-6);
      const a = deg(Math.atan2(y - item.y, x - item.x));
      if (h === 1) {
        // The start handle changes only the start angle; end stays after it (counter-clockwise).
        let end = item.end;
        while (end <= a) end += 360;
        while (end - a > 360) end -= 360;
        return { ...item, r, start: a, end };
      }
      let end = a;
      while (end <= item.start) end += 360;
      while (end - item.start > 360) end -= 360;
      return { ...item, r, end };
    }
    case 'label':
    case 'longpath':
      return { ...item, x, y };
    case 'ps':
      return item;
  }
}

/** The item moved by (dx, dy). Raw PostScript moves through its `\llcoords`. */
export function translateItem(item: Item, dx: number, dy: number, figure: Figure): Item {
  const shift = (p: readonly number[]) => p.map((v, i) => tidy(v + (i % 2 === 0 ? dx : dy)));
  switch (item.type) {
    case 'spline': {
      const out: SplineItem = { ...item, points: shift(item.points) };
      if (item.guides) out.guides = shift(item.guides) as [number, number, number, number];
      return out;
    }
    case 'polyline':
    case 'marks':
      return { ...item, points: shift(item.points) };
    case 'arrow':
      return { ...item, points: shift(item.points) as [number, number, number, number] };
    case 'circle':
    case 'arc':
    case 'label':
    case 'longpath':
      return { ...item, x: tidy(item.x + dx), y: tidy(item.y + dy) };
    case 'ps': {
      const o = item.origin ?? figure.origin;
      return { ...item, origin: [tidy(o[0] - dx), tidy(o[1] - dy)] };
    }
  }
}

/** The item with a point inserted before point `index` (0 ... count). */
export function insertPoint(item: PointListItem, index: number, x: number, y: number): Item {
  if (item.type === 'arrow') return item;
  const p = item.points.slice();
  p.splice(2 * index, 0, x, y);
  return { ...item, points: p };
}

/** The item without the given handles, or null when too few points would remain. */
export function removeHandles(item: Item, hs: readonly number[]): Item | null {
  if (item.type === 'spline' && (hs.includes(GUIDE0) || hs.includes(GUIDE1))) {
    // A guide cannot go alone: removing one makes the spline natural again.
    const rest = hs.filter((h) => h >= 0);
    const natural: SplineItem = { ...item, kind: 'natural' };
    return rest.length ? removeHandles(natural, rest) : natural;
  }
  if (!hasPointList(item)) return null;
  const drop = new Set(hs);
  const p: number[] = [];
  for (let i = 0; i < item.points.length / 2; i++) {
    if (!drop.has(i)) p.push(item.points[2 * i], item.points[2 * i + 1]);
  }
  if (p.length / 2 < minPoints(item)) return null;
  if (item.type === 'arrow') return item;
  return { ...item, points: p };
}

/** The item's handles as a flat coordinate list in figure coordinates (for hit tests, bounds). */
export function handleCoords(figure: Figure, item: Item): { hs: number[]; xy: number[] } {
  const [ox, oy] = itemOffset(figure, item);
  const hs = handlesOf(item);
  const xy: number[] = [];
  for (const h of hs) {
    const [x, y] = handlePos(item, h);
    xy.push(x - ox, y - oy);
  }
  return { hs, xy };
}

/** Replace item `i` (or remove it with null). */
export function withItem(figure: Figure, i: number, item: Item | null): Figure {
  const items = figure.items.slice();
  if (item === null) items.splice(i, 1);
  else items[i] = item;
  return { ...figure, items };
}
