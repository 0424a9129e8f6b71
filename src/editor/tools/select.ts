/**
 * The select tool: idle -> pointing (handle | item | empty) -> dragging (handles | items) or
 * marquee -> idle. A drag recomputes the figure from the drag's start figure and the total
 * pointer offset (never summing deltas), inside one store transaction: one undo step on
 * release, rolled back by Escape.
 */
import type { Figure } from '../../figure/types.js';
import type { DocPoint, ScreenPoint } from '../coords.js';
import type { Editor } from '../editor.js';
import { handlePos, itemOffset, handlesOf } from '../items.js';
import { moveHandles, moveSelection, insertPointNear } from '../ops.js';
import { handlesInRect } from '../hit.js';
import type { HandleRef, Selection } from '../state.js';
import { dragged } from './tool.js';
import type { Tool, ToolEvent, ToolOverlay } from './tool.js';

type State =
  'idle' | 'pointingHandle' | 'pointingItem' | 'pointingEmpty' | 'draggingHandles' | 'draggingItems' | 'marquee';

const sameHandle = (a: HandleRef, b: HandleRef) => a.item === b.item && a.h === b.h;

/** The select tool (the default). */
export class SelectTool implements Tool {
  readonly name = 'select' as const;
  readonly cursor = 'default';
  readonly hint =
    'Click a point or a curve; drag to move; double-click a curve to add a point; Shift adds to the selection';
  state: State = 'idle';
  private startScreen: ScreenPoint | null = null;
  private startDoc: DocPoint | null = null;
  private startFigure: Figure | null = null;
  private grabbed: HandleRef | null = null;
  private grabbedItem = -1;
  private anchor: [number, number] = [0, 0];
  private shift = false;
  private marqueeRect: [number, number, number, number] | null = null;
  private marqueeBase: Selection | null = null;

  down(ed: Editor, e: ToolEvent): void {
    this.startScreen = e.screen;
    this.startDoc = e.doc;
    this.startFigure = ed.figure;
    this.shift = !!e.shiftKey;
    const handle = ed.hitHandle(e.screen, e);
    const sel = ed.ui.selection;
    if (handle) {
      this.grabbed = handle;
      const item = ed.figure.items[handle.item];
      const [ox, oy] = itemOffset(ed.figure, item);
      const [hx, hy] = handlePos(item, handle.h);
      this.anchor = [hx - ox, hy - oy];
      if (this.shift) {
        const has = sel.handles.some((h) => sameHandle(h, handle));
        const handles = has ? sel.handles.filter((h) => !sameHandle(h, handle)) : [...sel.handles, handle];
        ed.select({ items: [...new Set([...sel.items, ...handles.map((h) => h.item)])], handles });
      } else if (!sel.handles.some((h) => sameHandle(h, handle))) {
        ed.select({ items: [handle.item], handles: [handle] });
      }
      this.state = 'pointingHandle';
      return;
    }
    const hit = ed.hitItem(e.screen, e);
    if (hit >= 0) {
      this.grabbedItem = hit;
      const item = ed.figure.items[hit];
      const hs = handlesOf(item);
      if (hs.length) {
        const [ox, oy] = itemOffset(ed.figure, item);
        const [hx, hy] = handlePos(item, hs[0]);
        this.anchor = [hx - ox, hy - oy];
      } else this.anchor = [e.doc.x, e.doc.y];
      if (this.shift) {
        const has = sel.items.includes(hit);
        ed.select({
          items: has ? sel.items.filter((i) => i !== hit) : [...sel.items, hit],
          handles: sel.handles.filter((h) => h.item !== hit),
        });
      } else if (!sel.items.includes(hit) || sel.handles.length) {
        ed.select({ items: [hit], handles: [] });
      }
      this.state = 'pointingItem';
      return;
    }
    this.marqueeBase = this.shift ? sel : { items: [], handles: [] };
    if (!this.shift) ed.select({ items: [], handles: [] });
    this.state = 'pointingEmpty';
  }

  move(ed: Editor, e: ToolEvent): void {
    if (this.state === 'idle' || !this.startScreen || !this.startDoc || !this.startFigure) {
      ed.hover(e);
      return;
    }
    if (this.state.startsWith('pointing') && !dragged(this.startScreen, e.screen)) return;
    if (this.state === 'pointingHandle') {
      this.state = 'draggingHandles';
      ed.mark();
    } else if (this.state === 'pointingItem') {
      this.state = 'draggingItems';
      ed.mark();
    } else if (this.state === 'pointingEmpty') this.state = 'marquee';

    const rawDx = e.doc.x - this.startDoc.x,
      rawDy = e.doc.y - this.startDoc.y;
    if (this.state === 'marquee') {
      this.marqueeRect = [this.startDoc.x, this.startDoc.y, e.doc.x, e.doc.y];
      const inRect = handlesInRect(ed.figure, ...this.marqueeRect);
      const base = this.marqueeBase ?? { items: [], handles: [] };
      const handles = [...base.handles, ...inRect.filter((h) => !base.handles.some((b) => sameHandle(b, h)))];
      ed.select({ items: [...new Set([...base.items, ...handles.map((h) => h.item)])], handles }, true);
      return;
    }
    // The grabbed point (a handle, or an item's first handle) lands on the grid.
    const target = ed.snapXY(this.anchor[0] + rawDx, this.anchor[1] + rawDy, e);
    const dx = target[0] - this.anchor[0],
      dy = target[1] - this.anchor[1];
    const sel = ed.ui.selection;
    if (this.state === 'draggingHandles') {
      ed.setFigure(moveHandles(this.startFigure, sel.handles, dx, dy));
      ed.setMessage(`Point ${fmt(target[0])}, ${fmt(target[1])}`);
    } else {
      ed.setFigure(moveSelection(this.startFigure, { items: sel.items, handles: [] }, dx, dy));
      ed.setMessage(`Moved by ${fmt(dx)}, ${fmt(dy)}`);
    }
  }

  up(ed: Editor, _e: ToolEvent): void {
    if (this.state === 'draggingHandles' || this.state === 'draggingItems') ed.commit();
    else if (this.state === 'pointingHandle' && !this.shift && this.grabbed) {
      ed.select({ items: [this.grabbed.item], handles: [this.grabbed] });
    } else if (this.state === 'pointingItem' && !this.shift && this.grabbedItem >= 0) {
      ed.select({ items: [this.grabbedItem], handles: [] });
    }
    this.reset(ed);
  }

  doubleClick(ed: Editor, e: ToolEvent): void {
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

  cancel(ed: Editor): boolean {
    const was = this.state;
    if (was === 'draggingHandles' || was === 'draggingItems') {
      ed.cancelTransaction();
      ed.setMessage('Drag cancelled');
    }
    this.reset(ed);
    return was !== 'idle';
  }

  exit(ed: Editor): void {
    this.cancel(ed);
  }

  overlay(): ToolOverlay | null {
    return this.marqueeRect ? { marquee: this.marqueeRect } : null;
  }

  private reset(ed: Editor): void {
    const hadMarquee = this.marqueeRect !== null;
    this.state = 'idle';
    this.startScreen = this.startDoc = this.startFigure = null;
    this.grabbed = null;
    this.grabbedItem = -1;
    this.marqueeRect = null;
    this.marqueeBase = null;
    if (hadMarquee) ed.invalidate({ overlay: true });
  }
}

const fmt = (v: number) => String(Number(v.toFixed(4)) + 0);
