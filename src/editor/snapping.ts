/**
 * Snapping to other items: a dragged or placed point lands exactly on a point of another item
 * (a curve's points and ends, a circle's or an arc's centre, an arc's ends, a label's reference
 * point) when it comes within a few screen pixels of one.
 *
 * The candidates are put in a bucket grid once, when a drag starts (cells as wide as the snap
 * radius, so a query reads the 3 x 3 cells around the pointer): a move costs the few points
 * near the pointer, not a scan of the figure. During a drag the index is kept for the whole
 * transaction (the items that move are left out of it, and the others do not change).
 */
import type { Figure, Item } from '../figure/types.js';
import { GUIDE0, GUIDE1, handlePos, handlesOf, itemOffset } from './items.js';
import { tidy } from './rounding.js';
import type { SnapTarget } from './state.js';

/** How near (screen pixels) a point must come to another item's point to snap to it. */
export const SNAP_PX = 8;

const TYPE_NAMES: Record<Item['type'], string> = {
  spline: 'spline',
  polyline: 'polyline',
  circle: 'circle',
  arc: 'arc',
  arrow: 'arrow',
  label: 'label',
  marks: 'marks',
  ps: 'PostScript',
  longpath: 'long path',
};

/** What handle `h` of an item is, for the marker: `end of spline 2`, `centre of circle 1`. */
export function describeHandle(item: Item, index: number, h: number): string {
  const of = `${item.type === 'polyline' && item.closed ? 'polygon' : TYPE_NAMES[item.type]} ${index + 1}`;
  switch (item.type) {
    case 'circle':
      return `${h === 0 ? 'centre' : 'rim point'} of ${of}`;
    case 'arc':
      return `${['centre', 'start', 'end'][h]} of ${of}`;
    case 'label':
      return `reference point of ${of}`;
    case 'longpath':
      return `start of ${of}`;
    case 'marks':
      return `mark ${h + 1} of ${of}`;
    default: {
      const n = 'points' in item ? item.points.length / 2 : 0;
      const closed = (item.type === 'spline' && item.kind === 'closed') || (item.type === 'polyline' && item.closed);
      if (!closed && h === 0) return `start of ${of}`;
      if (!closed && h === n - 1) return `end of ${of}`;
      return `point ${h + 1} of ${of}`;
    }
  }
}

/** The candidates in a bucket grid: coordinates and owners in flat arrays, cells by a number key. */
class SnapIndex {
  readonly xs: number[] = [];
  readonly ys: number[] = [];
  readonly items: number[] = [];
  readonly handles: number[] = [];
  private cells = new Map<number, number[]>();

  constructor(
    readonly figure: Figure,
    readonly exclude: ReadonlySet<number>,
    readonly cell: number,
  ) {
    figure.items.forEach((item, i) => {
      if (exclude.has(i)) return;
      const [ox, oy] = itemOffset(figure, item);
      for (const h of handlesOf(item)) {
        // a directed spline's guides steer its ends; they are not drawn points
        if (h === GUIDE0 || h === GUIDE1) continue;
        const [x, y] = handlePos(item, h);
        this.add(tidy(x - ox), tidy(y - oy), i, h);
      }
    });
  }

  /** The cells' key: the two cell numbers in one float (exact for cells below 2^26 either way). */
  private key(cx: number, cy: number): number {
    return cx * 134217728 + cy;
  }

  private add(x: number, y: number, item: number, h: number): void {
    const k = this.xs.length;
    this.xs.push(x);
    this.ys.push(y);
    this.items.push(item);
    this.handles.push(h);
    const key = this.key(Math.floor(x / this.cell), Math.floor(y / this.cell));
    const list = this.cells.get(key);
    if (list) list.push(k);
    else this.cells.set(key, [k]);
  }

  /** The nearest candidate within `radius` (at most the cell size) of (x, y), or -1. */
  nearest(x: number, y: number, radius: number): number {
    const cx = Math.floor(x / this.cell),
      cy = Math.floor(y / this.cell);
    let best = -1,
      bestD = radius * radius;
    for (let i = cx - 1; i <= cx + 1; i++)
      for (let j = cy - 1; j <= cy + 1; j++) {
        const list = this.cells.get(this.key(i, j));
        if (!list) continue;
        for (const k of list) {
          const d = (this.xs[k] - x) ** 2 + (this.ys[k] - y) ** 2;
          if (d <= bestD && (d < bestD || best < 0 || k < best)) {
            best = k;
            bestD = d;
          }
        }
      }
    return best;
  }
}

/**
 * The snapping of one editor: `find` answers from an index it builds when the figure, the
 * items left out or the radius change, or once per transaction (a drag); `reset` drops it (the
 * editor calls it when a transaction starts and ends).
 */
export class ObjectSnap {
  private index: SnapIndex | null = null;
  private locked = false;
  /** How many indexes were built (the tests check a drag builds one). */
  builds = 0;

  reset(): void {
    this.index = null;
    this.locked = false;
  }

  /**
   * The point of an item not in `exclude` nearest to (x, y) within `radius` (figure units), or
   * null. With `hold` (a transaction is open) the index of the first call is kept until `reset`.
   */
  find(
    figure: Figure,
    exclude: ReadonlySet<number>,
    x: number,
    y: number,
    radius: number,
    hold: boolean,
  ): SnapTarget | null {
    if (!(radius > 0)) return null;
    let ix = this.index;
    const fresh = ix && ix.cell === radius && (this.locked || (ix.figure === figure && sameSet(ix.exclude, exclude)));
    if (!ix || !fresh) {
      ix = this.index = new SnapIndex(figure, exclude, radius);
      this.builds++;
    }
    this.locked = hold;
    const k = ix.nearest(x, y, radius);
    if (k < 0) return null;
    const i = ix.items[k];
    return { x: ix.xs[k], y: ix.ys[k], what: describeHandle(ix.figure.items[i], i, ix.handles[k]) };
  }
}

function sameSet(a: ReadonlySet<number>, b: ReadonlySet<number>): boolean {
  if (a.size !== b.size) return false;
  for (const v of a) if (!b.has(v)) return false;
  return true;
}
