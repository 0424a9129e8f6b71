/**
 * The select tool: idle -> pointing (handle | item | empty) -> dragging (handles | items) or
 * marquee -> idle. A drag recomputes the figure from the drag's start figure and the total
 * pointer offset (never summing deltas), inside one store transaction: one undo step on
 * release, rolled back by Escape.
 */
import type { Figure } from '../../figure/types.js';
import type { DocPoint, ScreenPoint } from '../coords.js';
import { handleCoords, handlePos, itemOffset } from '../items.js';
import { moveHandles, moveSelection, insertPointNear } from '../ops.js';
import { handlesInRect } from '../hit.js';
import { EMPTY_SELECTION } from '../state.js';
import type { HandleRef, Selection } from '../state.js';
import { showNumber } from '../rounding.js';
import { dragged } from './tool.js';
import type { Tool, ToolContext, ToolEvent, ToolOverlay } from './tool.js';

/** Where a press began: the pointer on screen and in the document, the figure then, and Shift. */
interface Press {
  screen: ScreenPoint;
  doc: DocPoint;
  figure: Figure;
  shift: boolean;
}

/**
 * The tool's state. `anchor` is the grabbed point (the handle, or the item's first handle) in
 * figure coordinates: a drag puts it on the grid and moves everything else by as much.
 */
type State =
  | { name: 'idle' }
  | { name: 'pointingHandle'; press: Press; handle: HandleRef; anchor: [number, number] }
  | { name: 'pointingItem'; press: Press; item: number; anchor: [number, number] }
  | { name: 'pointingEmpty'; press: Press; base: Selection }
  | { name: 'draggingHandles' | 'draggingItems'; press: Press; anchor: [number, number] }
  | { name: 'marquee'; press: Press; base: Selection; rect: [number, number, number, number] };

const IDLE: State = { name: 'idle' };
const sameHandle = (a: HandleRef, b: HandleRef) => a.item === b.item && a.h === b.h;

/** The select tool (the default). */
export class SelectTool implements Tool {
  readonly name = 'select' as const;
  readonly cursor = 'default';
  readonly hint =
    'Click a point or a curve; drag to move (snaps to other items\u2019 points, Alt: no snapping); double-click a curve to add a point; Shift adds to the selection';
  private s: State = IDLE;

  get state(): State['name'] {
    return this.s.name;
  }

  down(ed: ToolContext, e: ToolEvent): void {
    const press: Press = { screen: e.screen, doc: e.doc, figure: ed.figure, shift: !!e.shiftKey };
    const handle = ed.hitHandle(e.screen, e);
    const sel = ed.ui.selection;
    if (handle) {
      if (press.shift) {
        const has = sel.handles.some((h) => sameHandle(h, handle));
        const handles = has ? sel.handles.filter((h) => !sameHandle(h, handle)) : [...sel.handles, handle];
        ed.select({ items: [...new Set([...sel.items, ...handles.map((h) => h.item)])], handles });
      } else if (!sel.handles.some((h) => sameHandle(h, handle))) {
        ed.select({ items: [handle.item], handles: [handle] });
      }
      this.s = { name: 'pointingHandle', press, handle, anchor: figurePos(ed.figure, handle.item, handle.h) };
      return;
    }
    const hit = ed.hitItem(e.screen, e);
    if (hit >= 0) {
      const anchor = nearestHandle(ed.figure, hit, e.doc) ?? [e.doc.x, e.doc.y];
      if (press.shift) {
        const has = sel.items.includes(hit);
        ed.select({
          items: has ? sel.items.filter((i) => i !== hit) : [...sel.items, hit],
          handles: sel.handles.filter((h) => h.item !== hit),
        });
      } else if (!sel.items.includes(hit) || sel.handles.length) {
        ed.select({ items: [hit], handles: [] });
      }
      this.s = { name: 'pointingItem', press, item: hit, anchor };
      return;
    }
    if (!press.shift) ed.select(EMPTY_SELECTION);
    this.s = { name: 'pointingEmpty', press, base: press.shift ? sel : EMPTY_SELECTION };
  }

  move(ed: ToolContext, e: ToolEvent): void {
    let s = this.s;
    if (s.name === 'idle') {
      ed.hover(e);
      return;
    }
    const { press } = s;
    if (s.name === 'pointingHandle' || s.name === 'pointingItem' || s.name === 'pointingEmpty') {
      if (!dragged(press.screen, e.screen)) return;
      if (s.name === 'pointingEmpty') s = { name: 'marquee', press, base: s.base, rect: [0, 0, 0, 0] };
      else {
        s = { name: s.name === 'pointingHandle' ? 'draggingHandles' : 'draggingItems', press, anchor: s.anchor };
        ed.mark();
      }
      this.s = s;
    }
    if (s.name === 'marquee') {
      s.rect = [press.doc.x, press.doc.y, e.doc.x, e.doc.y];
      const inRect = handlesInRect(ed.figure, ...s.rect);
      const base = s.base;
      const handles = [...base.handles, ...inRect.filter((h) => !base.handles.some((b) => sameHandle(b, h)))];
      ed.select({ items: [...new Set([...base.items, ...handles.map((h) => h.item)])], handles });
      return;
    }
    if (s.name !== 'draggingHandles' && s.name !== 'draggingItems') return;
    // The grabbed point lands on the grid.
    const [ax, ay] = s.anchor;
    const target = ed.snapXY(ax + e.doc.x - press.doc.x, ay + e.doc.y - press.doc.y, e);
    const dx = target[0] - ax,
      dy = target[1] - ay;
    const sel = ed.ui.selection;
    if (s.name === 'draggingHandles') {
      ed.setFigure(moveHandles(press.figure, sel.handles, dx, dy));
      ed.setMessage(`Point ${showNumber(target[0], 4)}, ${showNumber(target[1], 4)}`);
    } else {
      ed.setFigure(moveSelection(press.figure, { items: sel.items, handles: [] }, dx, dy));
      ed.setMessage(`Moved by ${showNumber(dx, 4)}, ${showNumber(dy, 4)}`);
    }
  }

  up(ed: ToolContext): void {
    const s = this.s;
    if (s.name === 'draggingHandles' || s.name === 'draggingItems') ed.commit();
    else if (s.name === 'pointingHandle' && !s.press.shift) {
      ed.select({ items: [s.handle.item], handles: [s.handle] });
    } else if (s.name === 'pointingItem' && !s.press.shift) {
      ed.select({ items: [s.item], handles: [] });
    }
    this.reset(ed);
  }

  doubleClick(ed: ToolContext, e: ToolEvent): void {
    if (ed.hitHandle(e.screen, e)) return;
    const hit = ed.hitItem(e.screen, e);
    if (hit < 0) return;
    const item = ed.figure.items[hit];
    if (item.type === 'label') {
      ed.host.editLabel(hit);
      return;
    }
    const r = insertPointNear(ed.figure, hit, e.doc.x, e.doc.y);
    if (!r) return;
    ed.setFigure(r.figure);
    ed.select({ items: [hit], handles: [r.handle] });
    ed.setMessage('Point inserted');
  }

  cancel(ed: ToolContext): boolean {
    const was = this.s.name;
    if (was === 'draggingHandles' || was === 'draggingItems') {
      ed.cancelTransaction();
      ed.setMessage('Drag cancelled');
    }
    this.reset(ed);
    return was !== 'idle';
  }

  exit(ed: ToolContext): void {
    this.cancel(ed);
  }

  overlay(): ToolOverlay | null {
    return this.s.name === 'marquee' ? { marquee: this.s.rect } : null;
  }

  private reset(ed: ToolContext): void {
    const hadMarquee = this.s.name === 'marquee';
    this.s = IDLE;
    if (hadMarquee) ed.overlayChanged();
  }
}

/**
 * The handle of item `i` nearest to a point, in figure coordinates: an item drag carries it, so
 * the point by the pointer is the one that lands on the grid or on another item's point.
 */
function nearestHandle(figure: Figure, i: number, p: DocPoint): [number, number] | null {
  const { xy } = handleCoords(figure, figure.items[i]);
  let best: [number, number] | null = null,
    bestD = Infinity;
  for (let k = 0; k < xy.length; k += 2) {
    const d = (xy[k] - p.x) ** 2 + (xy[k + 1] - p.y) ** 2;
    if (d < bestD) {
      bestD = d;
      best = [xy[k], xy[k + 1]];
    }
  }
  return best;
}

/** Where handle `h` of item `i` is, in figure coordinates. */
function figurePos(figure: Figure, i: number, h: number): [number, number] {
  const item = figure.items[i];
  const [ox, oy] = itemOffset(figure, item);
  const [x, y] = handlePos(item, h);
  return [x - ox, y - oy];
}
